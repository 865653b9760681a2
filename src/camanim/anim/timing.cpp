#include "camanim/anim/timing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "camanim/base/name_table.hpp"

namespace camanim {

std::string_view to_string(TimingMode mode) { return name_in(kTimingModes, mode); }

std::optional<TimingMode> parse_timing_mode(std::string_view name) { return value_in(kTimingModes, name); }

double EaseProfile::progress(double x) const {
  x = std::clamp(x, 0.0, duration);
  const double peak_rate = 1.0 / (duration - 0.5 * ease_in - 0.5 * ease_out);
  if (x < ease_in) return 0.5 * peak_rate * x * x / ease_in;
  const double remaining = duration - x;
  if (remaining < ease_out) return 1.0 - 0.5 * peak_rate * remaining * remaining / ease_out;
  return peak_rate * (x - 0.5 * ease_in);
}

double EaseProfile::rate(double x) const {
  x = std::clamp(x, 0.0, duration);
  const double peak_rate = 1.0 / (duration - 0.5 * ease_in - 0.5 * ease_out);
  if (x < ease_in) return peak_rate * x / ease_in;
  const double remaining = duration - x;
  if (remaining < ease_out) return peak_rate * remaining / ease_out;
  return peak_rate;
}

namespace {

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 8> kNodes{-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                       -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                       0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                         0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                         0.2223810344533745, 0.1012285362903763};

double speed_in_u(const CubicSegment<glm::dvec3>& segment, double u) {
  return glm::length(bezier_derivative(segment.controls, u));
}

}  // namespace

ArcLengthTable::ArcLengthTable(const std::vector<CubicSegment<glm::dvec3>>& segments)
    : segments_(&segments) {
  cumulative_.reserve(segments.size() * kSubintervals);
  double total = 0.0;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    for (int k = 0; k < kSubintervals; ++k) {
      total += length_in(s, double(k) / kSubintervals, double(k + 1) / kSubintervals);
      cumulative_.push_back(total);
    }
  }
}

namespace {

double gauss_legendre(const CubicSegment<glm::dvec3>& cubic, double u0, double u1) {
  const double half = 0.5 * (u1 - u0);
  const double mid = 0.5 * (u1 + u0);
  double sum = 0.0;
  for (std::size_t i = 0; i < kNodes.size(); ++i) sum += kWeights[i] * speed_in_u(cubic, mid + half * kNodes[i]);
  return sum * half;
}

// Adaptive: where the speed nearly vanishes (a path that almost reverses) |c'| has a
// kink that a fixed rule misses, so halves are compared and refined there.
double adaptive_length(const CubicSegment<glm::dvec3>& cubic, double u0, double u1, double whole, int depth) {
  const double mid = 0.5 * (u0 + u1);
  const double left = gauss_legendre(cubic, u0, mid);
  const double right = gauss_legendre(cubic, mid, u1);
  // A non-finite estimate cannot improve by refining; 2^20 evaluations of NaN were a hang.
  if (depth <= 0 || !std::isfinite(left + right) ||
      std::abs(left + right - whole) <= 1e-14 * std::max(1.0, std::abs(whole)))
    return left + right;
  return adaptive_length(cubic, u0, mid, left, depth - 1) + adaptive_length(cubic, mid, u1, right, depth - 1);
}

}  // namespace

double ArcLengthTable::length_in(std::size_t segment, double u0, double u1) const {
  const CubicSegment<glm::dvec3>& cubic = (*segments_)[segment];
  return adaptive_length(cubic, u0, u1, gauss_legendre(cubic, u0, u1), 20);
}

double ArcLengthTable::length_at(double t) const {
  const SegmentParam at = find_segment(*segments_, t);
  const int k = std::min(kSubintervals - 1, static_cast<int>(at.u * kSubintervals));
  const std::size_t index = at.segment * kSubintervals + static_cast<std::size_t>(k);
  const double before = index == 0 ? 0.0 : cumulative_[index - 1];
  return before + length_in(at.segment, double(k) / kSubintervals, at.u);
}

double ArcLengthTable::time_at_length(double s) const {
  const std::vector<CubicSegment<glm::dvec3>>& segments = *segments_;
  s = std::clamp(s, 0.0, total_length());
  // The first sub-interval whose end reaches s; zero-length stretches are passed over.
  const auto it = std::lower_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t index = it == cumulative_.end() ? cumulative_.size() - 1
                                                    : static_cast<std::size_t>(it - cumulative_.begin());
  const std::size_t segment = index / kSubintervals;
  const double k = static_cast<double>(index % kSubintervals);
  const double before = index == 0 ? 0.0 : cumulative_[index - 1];
  const double target = s - before;

  double lo = k / kSubintervals;
  double hi = (k + 1.0) / kSubintervals;
  const double u_begin = lo;
  double u = lo + (hi - lo) * std::clamp(target / std::max(cumulative_[index] - before, 1e-300), 0.0, 1.0);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double error = length_in(segment, u_begin, u) - target;
    if (std::abs(error) <= 1e-12 * std::max(1.0, total_length())) break;
    if (error > 0.0) hi = u; else lo = u;
    const double derivative = speed_in_u(segments[segment], u);
    double next = derivative > 0.0 ? u - error / derivative : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // keep Newton inside the bracket
    u = next;
  }
  return segments[segment].t_begin + u * segments[segment].duration();
}

ShotClock::ShotClock(const CameraTrack& track, const TimingOptions& options)
    : track_(&track),
      options_(options),
      ease_{track.end_time() - track.begin_time(), options.ease_in, options.ease_out},
      arc_(track.position_segments()) {
  if (options.mode == TimingMode::constant_speed && !(arc_.total_length() > 0.0))
    throw std::invalid_argument("constant-speed timing needs a path of non-zero length");
  if (options.ease_in < 0.0 || options.ease_out < 0.0 ||
      options.ease_in + options.ease_out > ease_.duration)
    throw std::invalid_argument("ease_in + ease_out must fit within the shot");
}

double ShotClock::track_time(double shot_time) const {
  const double progress = ease_.progress(shot_time);
  if (options_.mode == TimingMode::constant_speed) return arc_.time_at_length(progress * arc_.total_length());
  return track_->begin_time() + progress * duration();
}

double ShotClock::speed(double shot_time) const {
  const double rate = ease_.rate(shot_time);
  if (options_.mode == TimingMode::constant_speed) return arc_.total_length() * rate;
  return glm::length(track_->velocity_at(track_time(shot_time))) * rate * duration();
}

}  // namespace camanim
