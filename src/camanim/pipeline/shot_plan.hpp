// A shot ready to render but not yet loaded: the path read and validated, the
// frames chosen, the frame size fixed. Cheap, so that every input problem is
// found before the scene is loaded and before anything is written.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "camanim/camera/camera_motion.hpp"
#include "camanim/camera/frame_camera.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/pipeline/shot_spec.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

// Largest frame accepted: beyond it one frame buffer alone needs more than 4 GiB.
inline constexpr long long kMaxFramePixels = 1LL << 28;

class ShotPlan {
 public:
  // Reads the path file and checks the frame list and the frame size. Throws
  // InputError naming the file (or the option) and the item.
  explicit ShotPlan(ShotSpec spec);

  const ShotSpec& spec() const { return spec_; }
  const CameraPath& path() const { return *path_; }
  const Shot& shot() const { return *shot_; }
  const std::vector<int>& frames() const { return frames_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // The camera of `frame` exactly as it renders: the sampled pose with the
  // path's thin lens, at the shot's size or at another one (thumbnails).
  FrameCamera camera(int frame) const { return camera(frame, width_, height_); }
  FrameCamera camera(int frame, int width, int height) const;
  // The camera of `frame` over its shutter window, from the path's splines at
  // every instant (camera/camera_motion.hpp); nullopt without a shutter. The
  // motion refers to this plan, which must outlive it.
  // `focus` replaces the lens's focus distance at every instant (focus "auto").
  std::optional<CameraMotion> motion(int frame, std::optional<double> focus = std::nullopt) const;
  // The scene times a frame's exposure covers: ray time w in [0, 1] sees the
  // scene at start + w * (end - start); without a shutter the frame's instant
  // (start = end = path time + the spec's scene_time_offset).
  struct SceneWindow {
    double start = 0.0, end = 0.0;
    bool instant = true;
  };
  SceneWindow scene_window(int frame) const;

 private:
  ShotSpec spec_;
  std::unique_ptr<CameraPath> path_;
  std::unique_ptr<Shot> shot_;
  std::vector<int> frames_;
  int width_ = 0, height_ = 0;
};

// The camera of a sampled pose of `path` at width x height, thin lens included.
FrameCamera shot_camera(const CameraPath& path, const PathSample& sample, int width, int height);

}  // namespace camanim
