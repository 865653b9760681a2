// How shot time maps to the track's key time: pass through keys at their times,
// or move at constant speed along the arc length, with optional ease-in/out.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "camanim/anim/camera_track.hpp"

namespace camanim {

enum class TimingMode { keys, constant_speed };

struct TimingModeInfo {
  TimingMode value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<TimingModeInfo, 2> kTimingModes{{
    {TimingMode::keys, "keys", "pass through each key at its time (the default)"},
    {TimingMode::constant_speed, "constant-speed", "constant speed along the path's arc length"},
}};

std::string_view to_string(TimingMode mode);
std::optional<TimingMode> parse_timing_mode(std::string_view name);

// ease_in / ease_out are seconds of constant acceleration at the start / end of
// the shot (a trapezoidal speed profile); their sum must not exceed the shot.
struct TimingOptions {
  TimingMode mode = TimingMode::keys;
  double ease_in = 0.0;
  double ease_out = 0.0;
};

// Progress p(x) in [0, 1] over x in [0, duration] with a trapezoidal rate:
// rising linearly for ease_in seconds, constant, falling for ease_out seconds.
struct EaseProfile {
  double duration = 1.0;
  double ease_in = 0.0;
  double ease_out = 0.0;
  double progress(double x) const;
  double rate(double x) const;  // dp/dx, per second
};

// Cumulative arc length of the position spline, accurate to ~1e-12 relative
// (adaptive Gauss-Legendre on 32 sub-intervals per segment, Newton with bisection to invert).
class ArcLengthTable {
 public:
  explicit ArcLengthTable(const std::vector<CubicSegment<glm::dvec3>>& segments);
  double total_length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  // Arc length from the first segment's start to global time t.
  double length_at(double t) const;
  // Global time at which the arc length reaches s (clamped to [0, total]).
  double time_at_length(double s) const;

  static constexpr int kSubintervals = 32;

 private:
  const std::vector<CubicSegment<glm::dvec3>>* segments_;
  std::vector<double> cumulative_;  // per sub-interval end, over all segments
  double length_in(std::size_t segment, double u0, double u1) const;
};

// Shot time (seconds from the first sampled key) to track time and path speed.
class ShotClock {
 public:
  // Throws std::invalid_argument for constant-speed on a path of zero length.
  ShotClock(const CameraTrack& track, const TimingOptions& options);

  double duration() const { return track_->end_time() - track_->begin_time(); }
  double track_time(double shot_time) const;
  double speed(double shot_time) const;  // units per second along the path
  double path_length() const { return arc_.total_length(); }

 private:
  const CameraTrack* track_;
  TimingOptions options_;
  EaseProfile ease_;
  ArcLengthTable arc_;
};

}  // namespace camanim
