// A validated, baked camera track: timed keys of position, orientation and field
// of view, with their Bezier segments. Evaluating it is cheap and allocation-free.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/anim/catmull_rom.hpp"
#include "camanim/anim/quat_spline.hpp"

namespace camanim {

// One keyframe. rotation is camera-to-world (the camera looks down its local -Z,
// +Y up); vfov is the vertical field of view in degrees.
struct CameraKey {
  double time = 0.0;  // seconds
  glm::dvec3 position{0.0};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
  double vfov_degrees = 45.0;
};

struct TrackOptions {
  EndCondition ends = EndCondition::clamp;
  RotationTangents rotation_tangents = RotationTangents::secant;
  double period = 0.0;  // loop only: seconds from the first key round to it again
};

struct CameraPose {
  glm::dvec3 position{0.0};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
  double vfov_degrees = 45.0;
};

class CameraTrack {
 public:
  // Requires validated keys: at least min_key_count(ends), strictly increasing
  // times, unit rotations, and for loop a period longer than the keys span.
  // Throws std::invalid_argument otherwise (a programming error: files are
  // validated by load_path_file first).
  CameraTrack(std::span<const CameraKey> keys, const TrackOptions& options);

  // The span of global time the shot covers: keys 0..n-1, 1..n-2 for phantom,
  // or [t_0, t_0 + period] for loop.
  double begin_time() const { return positions_.front().t_begin; }
  double end_time() const { return positions_.back().t_end; }
  bool closed() const { return options_.ends == EndCondition::loop; }

  // t is clamped to [begin_time(), end_time()].
  CameraPose pose_at(double t) const;
  glm::dvec3 velocity_at(double t) const;          // units per second
  glm::dvec3 angular_velocity_at(double t) const;  // radians per second, world frame

  std::span<const CameraKey> keys() const { return keys_; }
  const TrackOptions& options() const { return options_; }
  const std::vector<CubicSegment<glm::dvec3>>& position_segments() const { return positions_; }
  const std::vector<CubicSegment<Quat>>& rotation_segments() const { return rotations_; }
  const std::vector<CubicSegment<double>>& vfov_segments() const { return vfovs_; }

 private:
  std::vector<CameraKey> keys_;
  TrackOptions options_;
  std::vector<CubicSegment<glm::dvec3>> positions_;
  std::vector<CubicSegment<Quat>> rotations_;
  std::vector<CubicSegment<double>> vfovs_;
};

}  // namespace camanim
