#include "camanim/sequence/shot.hpp"

#include <cmath>
#include <stdexcept>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim {

namespace {

// A still (one key) has nowhere to move, so constant speed (which the path
// format allows there) means nothing: the still keeps the key's own timing.
TimingOptions timing_of(const CameraPath& path) {
  TimingOptions timing = path.timing;
  if (path.keyframes.size() == 1) timing.mode = TimingMode::keys;
  return timing;
}

}  // namespace

int count_frames(double duration, double fps, bool open_end) {
  const double frames = duration * fps;
  const double slack = 1e-9 * std::max(1.0, frames);
  if (open_end) return std::max(1, static_cast<int>(std::ceil(frames - slack)));
  return static_cast<int>(std::floor(frames + slack)) + 1;
}

Shot::Shot(const CameraPath& path, std::optional<double> fps_override)
    : fps_(fps_override.value_or(path.fps)),
      track_(std::make_unique<CameraTrack>(track_keys(path), path.track)),
      clock_(std::make_unique<ShotClock>(*track_, timing_of(path))),
      lens_(path) {
  if (!(fps_ > 0.0)) throw std::invalid_argument("fps must be positive");
  // Checked before counting: a shot of 2.4e10 frames must be an error, not an int overflow.
  if (!(fps_ <= kMaxFps) || !(clock_->duration() * fps_ <= static_cast<double>(kMaxShotFrames)))
    throw InputError(located_message(path.source, "", "the shot lasts " + format_double(clock_->duration()) +
                                                          " s, which at " + format_double(fps_) + " fps is more than the " +
                                                          std::to_string(kMaxShotFrames) + " frames accepted"));
  if (aims_exactly(path)) aim_.emplace(path);
  frame_count_ = path.keyframes.size() == 1 ? 1 : count_frames(clock_->duration(), fps_, track_->closed());
}

double Shot::frame_time(int frame) const { return track_->begin_time() + frame / fps_; }

PathSample Shot::sample_at_time(double time) const {
  const double shot_time = time - track_->begin_time();
  PathSample sample;
  sample.time = time;
  const double track_time = clock_->track_time(shot_time);
  sample.pose = track_->pose_at(track_time);
  if (aim_) sample.pose.rotation = aim_->rotation_at(track_time, sample.pose.position, sample.pose.rotation);
  sample.lens = lens_.at(track_time, sample.pose);
  sample.speed = clock_->speed(shot_time);
  return sample;
}

PathSample Shot::sample_in_exposure(double time) const {
  if (track_->closed()) {
    const double begin = track_->begin_time(), period = track_->end_time() - begin;
    if (time < begin || time >= begin + period) time = begin + period * (((time - begin) / period) - std::floor((time - begin) / period));
  }
  return sample_at_time(time);
}

PathSample Shot::sample(int frame) const {
  PathSample result = sample_at_time(frame_time(frame));
  result.frame = frame;
  return result;
}

}  // namespace camanim
