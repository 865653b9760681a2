#include "camanim/anim/camera_track.hpp"

#include <stdexcept>
#include <string>

namespace camanim {

namespace {

void check_keys(std::span<const CameraKey> keys, const TrackOptions& options) {
  if (static_cast<int>(keys.size()) < min_key_count(options.ends))
    throw std::invalid_argument("CameraTrack: too few keys for end condition " +
                                std::string(to_string(options.ends)));
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (!(keys[i].time > keys[i - 1].time))
      throw std::invalid_argument("CameraTrack: key times must increase strictly");
  if (options.ends == EndCondition::loop &&
      !(options.period > keys.back().time - keys.front().time))
    throw std::invalid_argument("CameraTrack: loop period must exceed the keys' time span");
}

template <class T, class Member>
std::vector<T> gather(std::span<const CameraKey> keys, Member member) {
  std::vector<T> values;
  values.reserve(keys.size());
  for (const CameraKey& key : keys) values.push_back(key.*member);
  return values;
}

}  // namespace

CameraTrack::CameraTrack(std::span<const CameraKey> keys, const TrackOptions& options)
    : keys_(keys.begin(), keys.end()), options_(options) {
  check_keys(keys, options);
  const std::vector<double> times = gather<double>(keys, &CameraKey::time);
  const auto positions = gather<glm::dvec3>(keys, &CameraKey::position);
  const auto rotations = gather<Quat>(keys, &CameraKey::rotation);
  const auto vfovs = gather<double>(keys, &CameraKey::vfov_degrees);
  const double period = options.period;

  positions_ = catmull_rom_segments(extend_keys<glm::dvec3>(times, positions, options.ends, period, ReflectPoint{}));
  vfovs_ = catmull_rom_segments(extend_keys<double>(times, vfovs, options.ends, period, ReflectPoint{}));
  rotations_ = quaternion_segments(
      extend_keys<Quat>(times, rotations, options.ends, period, reflect_rotation),
      options.rotation_tangents);
}

CameraPose CameraTrack::pose_at(double t) const {
  return {eval_segments(positions_, t), eval_rotation(rotations_, t), eval_segments(vfovs_, t)};
}

glm::dvec3 CameraTrack::velocity_at(double t) const { return eval_segments_velocity(positions_, t); }

glm::dvec3 CameraTrack::angular_velocity_at(double t) const {
  return eval_angular_velocity(rotations_, t);
}

}  // namespace camanim
