// Rendering frames: the scene is prepared once (BVH, lights, environment) and
// each frame is rendered from a FrameCamera into a linear FrameBuffer.
// Pixels depend only on (seed, frame, pixel, sample), never on thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "camanim/camera/camera_motion.hpp"
#include "camanim/camera/frame_camera.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/render/environment.hpp"
#include "camanim/render/lights.hpp"
#include "camanim/render/ray_tracer.hpp"
#include "camanim/render/render_settings.hpp"
#include "camanim/render/scene_geometry.hpp"
#include "camanim/scene/scene_animation.hpp"

namespace camanim {

// Everything built once per run and shared by all frames (read-only while rendering).
class RenderScene {
 public:
  // Throws InternalError when the BVH cannot be built.
  RenderScene(const Scene& scene, const LightingSettings& lighting, FloatImage environment_map = {});
  RenderScene(const RenderScene&) = delete;
  RenderScene& operator=(const RenderScene&) = delete;

  const Scene& scene() const { return *scene_; }
  const render::SceneGeometry& geometry() const { return geometry_; }
  const render::RayTracer& tracer() const { return tracer_; }
  const render::LightSet& lights() const { return lights_; }
  const render::Environment& environment() const { return environment_; }

  // Poses the animated instances over a frame's exposure: ray time w in [0, 1]
  // sees `animator` at scene time start + w * (end - start) (one time step when
  // `instant`, at `start`). Only instance transforms and the top-level BVH
  // change; a pose equal to the current one costs nothing. Never while a frame
  // renders. Returns what the update cost (zeros when nothing moved).
  render::MotionUpdateStats pose(const SceneAnimator& animator, double start, double end, bool instant);
  bool animatable() const { return geometry_.has_movable_instances(); }

  float diagonal() const { return diagonal_; }  // of the scene's bounding box, world units

 private:
  const Scene* scene_;
  render::SceneGeometry geometry_;
  render::RayTracer tracer_;
  render::LightSet lights_;
  render::Environment environment_;
  float diagonal_ = 1.0f;
  struct PoseKey {
    std::vector<int> clips;
    double start = 0.0, end = 0.0;
    bool instant = true;
    bool operator==(const PoseKey&) const = default;
  };
  std::optional<PoseKey> pose_;  // none: the rest pose
  std::vector<std::pair<glm::vec3, glm::vec3>> mesh_bounds_;  // object space, filled by the first pose
};

struct FrameStats {
  double seconds = 0.0;
  std::uint64_t rays = 0;             // all rays traced: camera, shadow and bounce
  std::uint64_t nonfinite_samples = 0;  // NaN or infinite samples, zeroed
  double motion_seconds = 0.0;  // posing the animated instances before the frame (ShotSession)
  std::size_t moved_instances = 0;
};

// Told as tiles finish: tiles done so far and the frame's total. Called from
// the worker threads, so it must be thread-safe and cheap; never changes pixels.
using TileProgress = std::function<void(int done, int total)>;

// Renders one frame at the camera's resolution; `frame` feeds the random streams.
// `motion`, when given, is the camera over the frame's shutter window (motion
// blur): each camera sample takes its own time in it; `camera` is the frame's
// own camera at the frame's time (AOV depth and normals are taken through it).
FrameBuffer render_frame(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings,
                         int frame, FrameStats* stats = nullptr, const CameraMotion* motion = nullptr,
                         const TileProgress& progress = {});
// The same into `buffer`, reusing its memory: a sequence that renders into the
// same buffers allocates nothing and faults no pages in per frame. Every pixel of
// rgba and of each AOV the settings ask for is overwritten, the others are cleared.
void render_frame(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings, int frame,
                  FrameBuffer& buffer, FrameStats* stats = nullptr, const CameraMotion* motion = nullptr,
                  const TileProgress& progress = {});

// The depth along the view axis of the first surface on the ray through the
// image centre, from the pinhole (focus "auto": one ray per frame, so the same
// whatever the threads); nullopt when the ray escapes.
std::optional<double> centre_depth(const RenderScene& scene, const FrameCamera& camera);

// Re-renders a single pixel exactly as render_frame() computes it (for debugging).
glm::vec4 render_pixel(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings,
                       int frame, int x, int y, const CameraMotion* motion = nullptr);

// Limits the worker threads of everything camanim runs in parallel while alive (0 = all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace camanim
