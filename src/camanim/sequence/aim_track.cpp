#include "camanim/sequence/aim_track.hpp"

#include <cassert>
#include <algorithm>
#include <cmath>

#include "camanim/camera/look_at.hpp"

namespace camanim {

namespace {

// Degrees between up and the line of sight below which the spline rotation is kept.
constexpr double kMinUpViewDegrees = 1.0;

template <class T, class Member>
std::vector<CubicSegment<T>> spline_through(const CameraPath& path, const std::vector<CameraKey>& keys, Member member) {
  std::vector<double> times;
  std::vector<T> values;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    times.push_back(keys[i].time);
    // A still's held key (track_keys adds it) repeats the only keyframe.
    values.push_back(member(path.keyframes[std::min(i, path.keyframes.size() - 1)]));
  }
  return catmull_rom_segments(extend_keys<T>(times, values, path.track.ends, path.track.period, ReflectPoint{}));
}

}  // namespace

bool aims_exactly(const CameraPath& path) {
  if (path.look_at_track == LookAtTrack::spline) return false;
  for (const PathKeyframe& keyframe : path.keyframes)
    if (!keyframe.look_at) return false;
  if (path.look_at_track == LookAtTrack::exact) return true;
  // automatic: exact for one shared target. Moving targets keep the spline, whose
  // turns stay smooth where a target's own spline swings fast past the camera.
  const glm::dvec3 first = *path.keyframes.front().look_at;
  for (const PathKeyframe& keyframe : path.keyframes)
    if (glm::length(*keyframe.look_at - first) > 1e-9 * std::max(1.0, glm::length(first))) return false;
  return true;
}

AimTrack::AimTrack(const CameraPath& path) {
  const std::vector<CameraKey> keys = track_keys(path);
  targets_ = spline_through<glm::dvec3>(path, keys, [](const PathKeyframe& k) {
    assert(k.look_at);
    return *k.look_at;
  });
  ups_ = spline_through<glm::dvec3>(path, keys, [](const PathKeyframe& k) { return glm::normalize(k.up); });
  rolls_ = spline_through<double>(path, keys, [](const PathKeyframe& k) { return k.roll_degrees; });
}

glm::dvec3 AimTrack::target_at(double t) const { return eval_segments(targets_, t); }

Quat AimTrack::rotation_at(double t, const glm::dvec3& position, const Quat& spline_rotation) const {
  const glm::dvec3 target = target_at(t);
  const glm::dvec3 up = eval_segments(ups_, t);
  const double reach = glm::length(target - position);
  if (!(reach > kMinLookAtDistance * std::max(1.0, glm::length(position))) || !(glm::length(up) > 0.0))
    return spline_rotation;
  const double angle = up_view_angle_degrees(position, target, up);
  if (!(angle > kMinUpViewDegrees && angle < 180.0 - kMinUpViewDegrees)) return spline_rotation;
  const Quat aimed = look_at_rotation(position, target, up, eval_segments(rolls_, t));
  return glm::dot(aimed, spline_rotation) < 0.0 ? -aimed : aimed;
}

}  // namespace camanim
