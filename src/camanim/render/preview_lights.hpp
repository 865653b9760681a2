// The preview's punctual lights at one surface group: every light is ranked by a
// cheap bound of the light it brings (no BSDF evaluation), the strong ones get a
// shadow ray each and the weak rest share one, evaluated exactly.
// Internal to the render module.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/render/bsdf.hpp"
#include "camanim/render/lights.hpp"
#include "camanim/render/preview_parts.hpp"
#include "camanim/render/sampling.hpp"

namespace camanim::render {

using MemberBsdf = std::pair<Frame, ShadingBsdf>;

// What the punctual lights need of one group (its mean material, lit at its first hit).
struct LitGroup {
  const GltfBsdf* material = nullptr;  // the group's mean material
  const ShadingBsdf* bsdf = nullptr;   // it, seen along the group's mean view `wo`
  const Frame* frame = nullptr;        // its mean shading normal's frame
  glm::vec3 wo{0.0f};                  // the view, in that frame
  glm::vec3 position{0.0f}, geometric_normal{0.0f};
  glm::vec3 origin{0.0f};              // shadow rays start here (offset off the surface)
  std::span<const MemberBsdf> member_bsdfs;  // glossy groups of several samples: each member's own BSDF, else empty
  float members = 1.0f;
  int lane = 0;
  float time = 0.0f;
  bool filter_light = false;  // the weak light goes to the filtered term, divided by `demodulate`
  bool trace_light = true;    // the weak lights' ray is traced here (filtered light: on the checkerboard only)
  glm::vec3 demodulate{1.0f};
};

// A punctual light as the ranking reads it.
struct RankedLight {
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f};  // directional lights: towards the light
  float luminance = 0.0f;     // of color * intensity
  bool directional = false;
};

// Reused between groups.
struct PunctualScratch {
  std::vector<RankedLight> ranked;  // rank_punctual_lights()
  std::vector<float> bounds;
};

// Fills scratch.ranked from the scene's punctual lights (once per block).
void rank_punctual_lights(const LightSet& lights, PunctualScratch& scratch);

// Queues the group's punctual-light shadow rays on `shadow` (Target::fixed, or
// Target::principal_sampled for the filtered weak light). `own` is the group's
// head sample's stream (Slot::light_select picks the weak light).
void queue_punctual_lights(const LightSet& lights, const LitGroup& group, SampleStream& own, PunctualScratch& scratch,
                           std::vector<PendingRay>& shadow);

}  // namespace camanim::render
