// One shot, loaded and ready: the plan's path and frames, the scene and its
// BVH built once, and for each frame its exact camera, settings, fingerprint
// and header. Every command that renders (render, preview, regress) renders
// through a session and hands the frames to sinks (frame_sink.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/image/frame_buffer.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/pipeline/scene_library.hpp"
#include "camanim/pipeline/shot_plan.hpp"
#include "camanim/render/renderer.hpp"

namespace camanim {

struct RenderedFrame {
  int frame = 0;
  PathSample sample;
  FrameCamera camera;                // what generated the rays
  FrameBuffer image;                 // linear; the mean of `batches` when rendered in batches
  std::vector<FrameBuffer> batches;  // the independent renders, when the spec asks for batches > 1
  std::uint64_t seed = 0;            // base seed the frame was rendered with
  FrameStats stats;
};

class ShotSession {
 public:
  // Takes the scene from `library` (loading and building it if needed) while
  // the spec's thread limit is in force; the limit stays for the session's
  // lifetime. Throws InputError for unreadable scenes or environment maps.
  ShotSession(ShotPlan plan, SceneLibrary& library, std::ostream& log);
  ShotSession(const ShotSession&) = delete;
  ShotSession& operator=(const ShotSession&) = delete;

  const ShotPlan& plan() const { return plan_; }
  const LoadedScene& scene() const { return scene_; }
  const RenderScene& render_scene() const { return *scene_.render_scene; }
  // The spec's settings, with transparent_background following the output's alpha.
  const RenderSettings& render_settings() const { return settings_; }

  // Renders `frame` with the spec's seed, or another base seed.
  RenderedFrame render(int frame) const { return render(frame, settings_.seed); }
  RenderedFrame render(int frame, std::uint64_t seed) const;
  // The same into `into`, reusing its buffers (render_sequence's recycled frames).
  // `progress` hears of the tiles as they finish (of all batches together).
  void render(int frame, RenderedFrame& into, const TileProgress& progress = {}) const {
    render(frame, settings_.seed, into, progress);
  }
  void render(int frame, std::uint64_t seed, RenderedFrame& into, const TileProgress& progress = {}) const;
  // Renders another view (overviews, thumbnails) with the shot's settings; `frame` feeds the random
  // streams and, in an animated scene, sets the scene's time (the frame's instant).
  FrameBuffer render_view(const FrameCamera& camera, int frame) const;
  // One pixel of `frame`, exactly as render() computes it (batches = 1).
  glm::vec4 render_pixel(int frame, int x, int y) const;
  // Poses the animated instances as they stand at a shot time (the keyframes'
  // time; no exposure), for checks that cast rays between frames (scene lint).
  void pose_at_shot_time(double shot_time) const;

  // The settings as one line of text: the camanim:settings header entry.
  // `extra` adds what a sink changes about the written file (e.g. "overlay=path").
  std::string settings_text(std::string_view extra = {}) const;
  // Changes exactly when the pixels of `frame` would: the scene and
  // environment map contents, the settings and the frame's own camera, so
  // editing a path changes only the frames whose camera moved.
  std::string fingerprint(int frame, std::string_view extra = {}) const;
  // The header of a rendered frame (docs/output.md, "Metadata").
  FrameMetadata metadata(const RenderedFrame& frame, std::string_view extra = {}) const;

 private:
  // The focus "auto" finds for a frame's camera, by one ray through the image
  // centre; nullopt for other focus modes and on a miss (the keyed focus stays).
  std::optional<double> auto_focus(const FrameCamera& camera) const;

  // Poses the scene's animated instances over `frame`'s exposure (no-op without animation).
  void pose_scene(int frame, FrameStats* stats = nullptr) const;

  ShotPlan plan_;
  ThreadLimit thread_limit_;
  LoadedScene scene_;
  RenderSettings settings_;
  std::unique_ptr<SceneAnimator> animator_;  // the clips --animation chose
};

// Seed of batch k of a frame rendered with `seed` (a SplitMix64 mix, so batches
// of neighbouring seeds never share streams).
std::uint64_t batch_seed(std::uint64_t seed, int batch);

}  // namespace camanim
