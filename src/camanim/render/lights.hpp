// The scene's lights in world space: KHR_lights_punctual (plus a default sun
// when the scene has no light at all) and emissive triangles. The path
// integrator picks one light per vertex: with the light tree (light_tree.hpp) in
// one choice among the tree (emissive triangles, and point and spot lights when
// there are many) and the lights kept apart, weighed by their exact contribution.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/render/light_tree.hpp"
#include "camanim/render/render_settings.hpp"
#include "camanim/render/scene_geometry.hpp"

namespace camanim::render {

// Light arriving at a point from one light: `radiance` already includes the
// falloff (irradiance-like for delta lights). pdf 0 marks a delta light.
struct LightSample {
  glm::vec3 direction{0.0f};  // unit, from the point towards the light
  float distance = 0.0f;      // to the light (infinity for directional)
  glm::vec3 contribution{0.0f};  // delta: intensity * falloff; area: emitted radiance / pdf
  float pdf = 0.0f;              // solid-angle density (area lights), 0 for delta lights
  bool delta = false;            // a punctual light: no multiple importance sampling
};

struct EmissiveTriangle {
  glm::vec3 p0, p1, p2;      // world space
  glm::vec3 normal;          // unit, front side
  glm::vec3 emission;        // emissive_factor * strength (texture evaluated at hits only)
  float area = 0.0f;
  bool double_sided = false;
  HitTarget target;            // where it lives, for its emissive texture
  std::uint32_t triangle = 0;
};

class LightSet {
 public:
  LightSet(const SceneGeometry& geometry, const LightingSettings& lighting);

  const SceneGeometry& geometry() const { return *geometry_; }
  const std::vector<PunctualLight>& punctual() const { return punctual_; }
  bool has_emissive() const { return !emissive_.empty(); }
  // Lights the path integrator samples apart from sample_light(): with a light
  // tree the directional ones and a handful of point and spot lights, without one
  // every punctual light.
  const std::vector<PunctualLight>& sampled_apart() const { return apart_; }
  // Whether sample_light() has anything to choose from.
  bool has_sampled_lights() const { return use_tree_ ? !tree_.empty() : has_emissive(); }
  bool uses_tree() const { return use_tree_; }
  const LightTree& tree() const { return tree_; }

  // One light for a receiver at `point` facing `normal`: from the light tree (an
  // emissive triangle, point or spot light, by importance), or without one an
  // emissive triangle by power. Contributions are divided by the choice's probability.
  LightSample sample_light(const glm::vec3& point, const glm::vec3& normal, float u_select, glm::vec2 u_point) const;

  // Light from a punctual light at `point` (no visibility test).
  LightSample sample_punctual(const PunctualLight& light, const glm::vec3& point) const;
  // One emissive triangle chosen by power, a uniform point on it.
  LightSample sample_emissive(const glm::vec3& point, float u_select, glm::vec2 u_point) const;
  // One emissive triangle for receivers in a box (the preview's 4 x 4 pixel
  // blocks): an emitter (a primitive's emissive triangles) chosen by its power
  // over its squared distance, bounding box to bounding box, then one of its
  // triangles by power, a uniform point on it. Unbiased, and a nearby small
  // emitter is no longer a rare, huge sample (the preview's fireflies). The
  // emitters' weights are computed once per box (near_emitters) and shared by its
  // receivers. With more than kMaxNearEmitters emitters it is sample_emissive().
  static constexpr std::size_t kMaxNearEmitters = 64;
  struct NearEmitters {
    std::array<float, kMaxNearEmitters> weights{};
    float total = 0.0f;
  };
  NearEmitters near_emitters(const glm::vec3& lower, const glm::vec3& upper) const;
  // `point` lies in the box `near` was computed for.
  LightSample sample_emissive_near(const NearEmitters& near, const glm::vec3& point, float u_select, glm::vec2 u_point) const;
  // Solid-angle density of sample_light() at a receiver (point, normal) for the
  // direction to a hit on triangle `triangle` of (instance, primitive); 0 when it is not an emitter.
  float emissive_pdf(const HitTarget& target, std::uint32_t triangle, const glm::vec3& point, const glm::vec3& normal,
                     const glm::vec3& light_point, const glm::vec3& light_normal) const;

 private:
  const SceneGeometry* geometry_;
  std::vector<PunctualLight> punctual_;
  std::vector<EmissiveTriangle> emissive_;
  std::vector<float> emissive_cdf_;  // size + 1, normalised
  struct Emitter {
    glm::vec3 lower{0.0f}, upper{0.0f};  // bounding box
    float radius2 = 0.0f;  // half its diagonal, squared
    float power = 0.0f;    // share of all emissive power
    std::uint32_t begin = 0, end = 0;  // its triangles in emissive_
  };
  std::vector<Emitter> emitters_;
  std::unordered_map<std::uint64_t, std::uint32_t> emissive_index_;  // (instance, primitive, triangle) -> index
  bool use_tree_ = true;
  LightTree tree_;                             // lights 0..E-1 emissive triangles, then tree_punctual_
  std::vector<std::uint32_t> tree_punctual_;   // tree light E + k -> index into punctual_
  std::vector<PunctualLight> apart_;

  void build_tree();
  LightSample sample_on(const EmissiveTriangle& triangle, float pmf, const glm::vec3& point, glm::vec2 u_point) const;

  static std::uint64_t key(const HitTarget& target, std::uint32_t triangle);
  glm::vec3 emission_at(const EmissiveTriangle& triangle, glm::vec2 barycentric) const;
};

}  // namespace camanim::render
