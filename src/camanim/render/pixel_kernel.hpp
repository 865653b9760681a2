// The samples of one pixel: camera rays (pinhole in float, thin lens and
// orthographic in double), the integrator, and running sums that fixed and
// adaptive sampling both read. Internal to the render module.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "camanim/camera/camera_motion.hpp"
#include "camanim/camera/frame_camera.hpp"
#include "camanim/render/camera_coverage.hpp"
#include "camanim/render/integrators.hpp"
#include "camanim/render/ray_footprint.hpp"
#include "camanim/render/render_settings.hpp"
#include "camanim/render/sampling.hpp"

namespace camanim {
class RenderScene;
}

namespace camanim::render {

// Pinhole camera rays in float: the same formula as generate_ray() without
// doubles, for the hot loops (lens and orthographic cameras take the slow path).
struct FastPinhole {
  glm::vec3 origin, right, up, forward;
  float scale_x, scale_y;  // film extent per pixel
  float tan_half, aspect;
  explicit FastPinhole(const FrameCamera& camera);
  glm::vec3 direction(float px, float py) const {
    const float film_x = px * scale_x - tan_half * aspect;
    const float film_y = tan_half - py * scale_y;
    return glm::normalize(film_x * right + film_y * up + forward);
  }
};

// Sums over a range of a pixel's samples.
struct SampleSums {
  glm::vec3 radiance{0.0f};  // linear RGB, non-finite samples zeroed
  glm::vec3 specular{0.0f};  // its specular part (settings.aov_specular)
  int covered = 0;           // samples whose camera ray hit geometry (alpha)
  int count = 0;
  std::uint64_t rays = 0;
  std::uint64_t nonfinite = 0;

  glm::vec4 mean() const {
    const float n = count > 0 ? static_cast<float>(count) : 1.0f;
    return {radiance / n, static_cast<float>(covered) / n};
  }
};

// Everything a pixel's samples share in one frame.
class PixelKernel {
 public:
  // `motion`, when given, moves the camera over the shutter window: each camera
  // sample takes its own time (SampleStream::time) and its camera there;
  // `camera` stays the frame's own (AOV depth and normals, the preview's
  // tolerances). Without it every sample uses `camera`, as always.
  PixelKernel(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings, int frame,
              const CameraMotion* motion = nullptr);

  // Adds samples [first, end) of pixel (x, y) to `sums` for the integrators that
  // trace one camera ray at a time (path, ao). Sample s is the same
  // whichever range it is rendered in, so a pixel's estimate never depends on
  // how its samples were split into rounds. Path samples of pixels whose camera
  // rays cannot hit anything (coverage()) are resolved as misses without tracing.
  void add_samples(int x, int y, int first, int end, SampleSums& sums) const;

  const RenderScene& scene() const { return *scene_; }
  const FrameCamera& camera() const { return *camera_; }
  const CameraMotion* motion() const { return motion_; }
  // The ray of camera sample `rng` through continuous pixel coordinates, at the
  // sample's time in the shutter when there is motion, with its footprint (in
  // double precision: still pinhole cameras keep the callers' float fast path).
  CameraRay sample_ray(glm::dvec2 pixel, const SampleStream& rng, RayFootprint& footprint) const;
  const RenderSettings& settings() const { return *settings_; }
  // The ray time of the frame's own instant: 0 without motion, else its place in the shutter window.
  float frame_time() const { return frame_time_; }
  int frame() const { return frame_; }
  const FastPinhole& pinhole() const { return pinhole_; }
  const FilterSampler& filter() const { return filter_; }
  // The footprint of a camera sample's ray, scaled by footprint_scale(spp).
  RayFootprint footprint(const glm::vec3& direction) const { return spread_.footprint(direction); }
  // The pixels the path integrator traces: all but those no camera ray of which
  // can hit geometry, for a still pinhole camera in a scene where nothing moves.
  const CameraCoverage& coverage() const { return coverage_; }

 private:
  const RenderScene* scene_;
  const FrameCamera* camera_;
  const RenderSettings* settings_;
  int frame_;
  FastPinhole pinhole_;
  FilterSampler filter_;
  bool simple_pinhole_;
  CameraSpread spread_;
  const CameraMotion* motion_;
  float frame_time_ = 0.0f;
  CameraCoverage coverage_;

  void add_sky_samples(int x, int y, int first, int end, SampleSums& sums) const;
  void add_result(RadianceResult result, SampleSums& sums) const;
};

// The camera ray through continuous pixel coordinates, through the thin lens
// when the camera has one (lens position from the sample's lens dimensions).
CameraRay lens_camera_ray(const FrameCamera& camera, glm::dvec2 pixel, const SampleStream& rng);

}  // namespace camanim::render
