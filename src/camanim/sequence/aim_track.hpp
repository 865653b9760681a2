// Exact look-at tracking ("track": "exact"): between look-at keys the
// camera aims at a target that moves along its own Catmull-Rom spline through the
// keys' targets, as a Cinemachine or Blender "Track To" camera does, instead of
// turning along the quaternion spline through the keys' rotations (which passes
// through the key rotations but drifts off the targets between them).
#pragma once

#include <vector>

#include "camanim/anim/catmull_rom.hpp"
#include "camanim/anim/quat_math.hpp"
#include "camanim/path/path_file.hpp"

namespace camanim {

class AimTrack {
 public:
  // Requires every key of `path` to use look_at.
  explicit AimTrack(const CameraPath& path);

  // The rotation at track time `t` for a camera at `position`. Where the target
  // comes within reach of the camera or the up vector lines up with the view,
  // `spline_rotation` (the quaternion spline's) is kept; the result lies in the
  // same hemisphere as `spline_rotation`, so exports see no sign flips.
  Quat rotation_at(double t, const glm::dvec3& position, const Quat& spline_rotation) const;

  glm::dvec3 target_at(double t) const;

 private:
  std::vector<CubicSegment<glm::dvec3>> targets_;
  std::vector<CubicSegment<glm::dvec3>> ups_;
  std::vector<CubicSegment<double>> rolls_;
};

// True when every key uses look_at and the path asks for exact aiming, or leaves
// it automatic and every key looks at the same point.
bool aims_exactly(const CameraPath& path);

}  // namespace camanim
