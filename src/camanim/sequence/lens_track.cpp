#include "camanim/sequence/lens_track.hpp"

#include <cmath>

#include "camanim/anim/monotone_spline.hpp"
#include "camanim/camera/look_at.hpp"

namespace camanim {

namespace {

// Loops wrap their lens round as their poses do; every other end holds the end keys' values.
EndCondition lens_ends(const CameraPath& path, std::size_t keys) {
  return path.track.ends == EndCondition::loop && static_cast<int>(keys) >= min_key_count(EndCondition::loop)
             ? EndCondition::loop
             : EndCondition::clamp;
}

}  // namespace

double LensTrack::Channel::at(double t) const { return segments.empty() ? constant : eval_segments(segments, t); }

LensTrack::LensTrack(const CameraPath& path) : focus_(path.focus) {
  f_stop_ = path.f_stop > 0.0;
  for (const PathKeyframe& key : path.keyframes) f_stop_ = f_stop_ || key.f_stop.has_value();
  const auto channel = [&](double fallback, auto member) {
    Channel result;
    result.constant = fallback;
    std::vector<double> times, values;
    for (const PathKeyframe& key : path.keyframes)
      if (const std::optional<double> value = key.*member) {
        times.push_back(key.key.time);
        values.push_back(*value);
      }
    if (values.size() == 1) result.constant = values.front();
    if (values.size() < 2) return result;
    result.segments = monotone_segments(
        extend_keys<double>(times, values, lens_ends(path, values.size()), path.track.period, ReflectPoint{}));
    return result;
  };
  focus_distance_ = channel(path.focus_distance, &PathKeyframe::focus_distance);
  aperture_ = f_stop_ ? channel(path.f_stop, &PathKeyframe::f_stop) : channel(path.aperture_radius, &PathKeyframe::aperture_radius);
  if (focus_ == FocusMode::look_at) {
    std::vector<CameraKey> keys = track_keys(path);
    std::vector<double> times;
    std::vector<glm::dvec3> targets;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      times.push_back(keys[i].time);
      targets.push_back(*path.keyframes[std::min(i, path.keyframes.size() - 1)].look_at);
    }
    // The same Catmull-Rom spline through the targets as exact aiming's (sequence/aim_track.hpp).
    targets_ =
        catmull_rom_segments(extend_keys<glm::dvec3>(times, targets, path.track.ends, path.track.period, ReflectPoint{}));
  }
}

double LensTrack::target_depth(double t, const CameraPose& pose) const {
  if (targets_.empty()) return 0.0;
  return glm::dot(eval_segments(targets_, t) - pose.position, camera_forward(pose.rotation));
}

LensState LensTrack::at(double t, const CameraPose& pose) const {
  LensState lens;
  if (f_stop_) {
    // focal = (sensor height / 2) / tan(vfov / 2); radius = focal / (2 N).
    const double focal = 0.5 * kSensorHeightMetres / std::tan(glm::radians(pose.vfov_degrees) * 0.5);
    lens.aperture_radius = focal / (2.0 * aperture_.at(t));
  } else {
    lens.aperture_radius = aperture_.at(t);
  }
  lens.focus_distance = focus_distance_.at(t);
  if (focus_ == FocusMode::look_at) {
    // A target behind the camera (lint reports it) keeps the lens renderable.
    lens.focus_distance = std::max(target_depth(t, pose), kMinFocusDistance);
  } else if (focus_ == FocusMode::auto_depth && !(lens.focus_distance > 0.0)) {
    lens.focus_distance = kAutoFocusMissMetres;
  }
  return lens;
}

}  // namespace camanim
