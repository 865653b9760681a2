// A shot: a camera path turned into numbered frames. Frame f is sampled at
// shot time f / fps after the first sampled key (the second key for phantom),
// up to the last sampled key inclusive where it lands on a frame; a loop stops
// just before its period, so the sequence repeats seamlessly.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camanim/anim/camera_track.hpp"
#include "camanim/anim/timing.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/aim_track.hpp"
#include "camanim/sequence/lens_track.hpp"

namespace camanim {

struct PathSample {
  int frame = 0;
  double time = 0.0;  // seconds, in the keyframes' time
  CameraPose pose;
  LensState lens;      // the thin lens at this time
  double speed = 0.0;  // units per second along the path
};

class Shot {
 public:
  // fps_override replaces the path's fps when given (must be > 0).
  explicit Shot(const CameraPath& path, std::optional<double> fps_override = std::nullopt);
  Shot(const Shot&) = delete;
  Shot& operator=(const Shot&) = delete;

  double fps() const { return fps_; }
  int frame_count() const { return frame_count_; }
  double frame_time(int frame) const;  // seconds, in the keyframes' time
  PathSample sample(int frame) const;
  // Sample at any time within the shot (used for dense path drawing).
  PathSample sample_at_time(double time) const;
  // Sample at a time within a frame's exposure, which may reach past the
  // shot's ends: a loop wraps round (its last frame blurs into its first), any
  // other path holds its end pose, as a camera at rest before and after the shot.
  PathSample sample_in_exposure(double time) const;

  const CameraTrack& track() const { return *track_; }
  const ShotClock& clock() const { return *clock_; }

 private:
  double fps_;
  std::unique_ptr<CameraTrack> track_;  // the clock keeps pointers into the track
  std::unique_ptr<ShotClock> clock_;
  std::optional<AimTrack> aim_;  // exact look-at tracking, when the path uses it
  LensTrack lens_;
  int frame_count_ = 0;
};

// Number of frames in [0, duration] (or [0, duration) when open_end) at fps,
// tolerating rounding in duration * fps.
int count_frames(double duration, double fps, bool open_end);

}  // namespace camanim
