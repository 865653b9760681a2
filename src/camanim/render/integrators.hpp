// Radiance estimators for one camera ray: path and ao (preview shades 4 x 4
// blocks: preview_blocks.hpp). Each takes its random numbers from the sample's
// own stream and counts the rays it traces.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "camanim/render/ray_footprint.hpp"
#include "camanim/render/sampling.hpp"

namespace camanim {
class RenderScene;
struct RenderSettings;
}  // namespace camanim

namespace camanim::render {

struct CameraRay {
  glm::vec3 origin;
  glm::vec3 direction;  // unit
  float time = 0.0f;    // in [0, 1] over the frame's exposure (the shutter window); 0 without one
};

struct RadianceResult {
  glm::vec3 radiance{0.0f};
  // The part of `radiance` reflected by the GGX (specular) lobes at the camera
  // ray's first hit, with settings.aov_specular (path only; 0 otherwise). Every
  // hit is non-delta (GGX alpha >= 1e-3), so the split is at the first hit: light
  // sampled there (lights, sky) is split by the ratio of the two lobes' values
  // towards it, and everything the BSDF-sampled continuation gathers by their
  // ratio in the sampled direction. Emission seen directly and the sky behind a
  // missed ray count as diffuse. The diffuse part is radiance - specular.
  glm::vec3 specular{0.0f};
  bool hit = false;  // the camera ray hit geometry (alpha coverage)
};

// `footprint` is the camera ray's, for texture filtering (ray_footprint.hpp).
RadianceResult radiance_path(const RenderScene& scene, const RenderSettings& settings, const CameraRay& ray,
                             const CameraFootprint& footprint, SampleStream& rng, std::uint64_t& rays);
RadianceResult radiance_ao(const RenderScene& scene, const RenderSettings& settings, const CameraRay& ray,
                           const CameraFootprint& footprint, SampleStream& rng, std::uint64_t& rays);

// Offsets a ray origin off a surface along its geometric normal, scaled to the coordinates' magnitude.
glm::vec3 offset_origin(const glm::vec3& point, const glm::vec3& normal);

// How far ambient-occlusion rays reach: --ao-distance, or 10% of the scene's diagonal.
float occlusion_reach(const RenderScene& scene, const RenderSettings& settings);

}  // namespace camanim::render
