#include "camanim/sequence/lint.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/base/text.hpp"
#include "camanim/camera/look_at.hpp"
#include "camanim/sequence/lint_lens.hpp"

namespace camanim {

namespace {

std::string key_name(std::size_t index) { return "keyframes[" + std::to_string(index) + "]"; }

// Keyframe indices at the two ends of drawn segment `segment`.
std::pair<std::size_t, std::size_t> segment_keys(EndCondition ends, std::size_t segment, std::size_t key_count) {
  if (ends == EndCondition::phantom) return {segment + 1, segment + 2};
  if (ends == EndCondition::loop) return {segment, (segment + 1) % key_count};
  return {segment, segment + 1};
}

std::string segment_name(const CameraPath& path, std::size_t segment) {
  const auto [a, b] = segment_keys(path.track.ends, segment, path.keyframes.size());
  return key_name(a) + "->" + key_name(b);
}

std::string fixed(double value, int digits = 1) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

void check_key_turns(const CameraPath& path, const LintLimits& limits, std::vector<LintFinding>& findings) {
  const std::size_t n = path.keyframes.size();
  const std::size_t pairs = path.track.ends == EndCondition::loop ? n : n - 1;
  for (std::size_t i = 0; i < pairs; ++i) {
    const std::size_t j = (i + 1) % n;
    const double turn = glm::degrees(angle_between(path.keyframes[i].key.rotation, path.keyframes[j].key.rotation));
    if (turn > limits.max_key_turn_degrees)
      findings.push_back({key_name(i) + "->" + key_name(j),
                          "orientation turns " + fixed(turn) + " degrees between consecutive keys (more than " +
                              fixed(limits.max_key_turn_degrees, 0) + "); add a key in between"});
  }
}

void check_up_vectors(const CameraPath& path, const LintLimits& limits, std::vector<LintFinding>& findings) {
  for (std::size_t i = 0; i < path.keyframes.size(); ++i) {
    const PathKeyframe& keyframe = path.keyframes[i];
    if (!keyframe.look_at) continue;
    const double angle = up_view_angle_degrees(keyframe.key.position, *keyframe.look_at, keyframe.up);
    const double off_axis = std::min(angle, 180.0 - angle);
    if (off_axis < limits.min_up_view_degrees)
      findings.push_back({key_name(i) + ".up", "is " + fixed(off_axis, 2) +
                                                   " degrees from the view direction (less than " +
                                                   fixed(limits.min_up_view_degrees, 0) +
                                                   "): the roll is ill-defined; pick another up"});
  }
}

struct DenseSample {
  double time;
  std::size_t segment;
  glm::dvec3 position;
  Quat rotation;
  double speed;          // units per second
  double angular_speed;  // degrees per second, from the neighbouring sample
};

std::vector<DenseSample> dense_samples(const Shot& shot, const LintLimits& limits) {
  const CameraTrack& track = shot.track();
  const std::size_t segments = track.position_segments().size();
  const std::size_t per_segment = std::clamp<std::size_t>(
      static_cast<std::size_t>(limits.dense_sample_budget) / std::max<std::size_t>(segments, 1), 8,
      static_cast<std::size_t>(std::max(limits.samples_per_segment, 8)));
  const std::size_t count = segments * per_segment + 1;
  const double begin = track.begin_time();
  const double duration = shot.clock().duration();
  std::vector<DenseSample> samples;
  samples.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double time = begin + duration * static_cast<double>(i) / static_cast<double>(count - 1);
    const PathSample sample = shot.sample_at_time(time);
    const double track_time = shot.clock().track_time(time - begin);
    const std::size_t segment = find_segment(track.position_segments(), track_time).segment;
    samples.push_back({time, segment, sample.pose.position, sample.pose.rotation, sample.speed, 0.0});
  }
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double dt = samples[i].time - samples[i - 1].time;
    samples[i].angular_speed = glm::degrees(angle_between(samples[i - 1].rotation, samples[i].rotation)) / dt;
  }
  if (samples.size() > 1) samples[0].angular_speed = samples[1].angular_speed;
  return samples;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Reports each drawn segment whose peak exceeds `threshold` once, at its peak.
template <class Value>
void report_peaks(const CameraPath& path, const std::vector<DenseSample>& samples, Value value, double threshold,
                  const std::string& what, const std::string& unit, double typical,
                  std::vector<LintFinding>& findings) {
  std::size_t i = 0;
  while (i < samples.size()) {
    if (!(value(samples[i]) > threshold)) { ++i; continue; }
    const std::size_t segment = samples[i].segment;
    std::size_t peak = i;
    for (; i < samples.size() && samples[i].segment == segment; ++i)
      if (value(samples[i]) > value(samples[peak])) peak = i;
    findings.push_back({segment_name(path, segment),
                        what + " spikes to " + fixed(value(samples[peak]), 2) + " " + unit + " at t = " +
                            fixed(samples[peak].time, 3) + " s (" + fixed(value(samples[peak]) / typical, 1) +
                            "x the shot's median " + fixed(typical, 2) + ")"});
  }
}

void check_spikes(const CameraPath& path, const std::vector<DenseSample>& samples, const LintLimits& limits,
                  std::vector<LintFinding>& findings) {
  std::vector<double> speeds, turns;
  for (const DenseSample& s : samples) {
    speeds.push_back(s.speed);
    turns.push_back(s.angular_speed);
  }
  const double typical_speed = median(speeds);
  if (typical_speed > 0.0)
    report_peaks(path, samples, [](const DenseSample& s) { return s.speed; }, limits.spike_ratio * typical_speed,
                 "speed", "units/s", typical_speed, findings);
  const double typical_turn = median(turns);
  const double turn_threshold = std::max(limits.spike_ratio * typical_turn, limits.min_angular_spike_degrees);
  report_peaks(path, samples, [](const DenseSample& s) { return s.angular_speed; }, turn_threshold,
               "angular speed", "degrees/s", std::max(typical_turn, 1e-9), findings);
}

void check_overshoot(const CameraPath& path, const std::vector<DenseSample>& samples, const LintLimits& limits,
                     std::vector<LintFinding>& findings) {
  glm::dvec3 lower(std::numeric_limits<double>::infinity()), upper(-std::numeric_limits<double>::infinity());
  for (const PathKeyframe& keyframe : path.keyframes) {
    lower = glm::min(lower, keyframe.key.position);
    upper = glm::max(upper, keyframe.key.position);
  }
  const double size = glm::length(upper - lower);
  if (!(size > 0.0)) return;
  const double limit = limits.overshoot_fraction * size;
  const auto outside = [&](const DenseSample& s) {
    return glm::length(s.position - glm::clamp(s.position, lower, upper));
  };
  std::size_t reported_segment = static_cast<std::size_t>(-1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!(outside(samples[i]) > limit) || samples[i].segment == reported_segment) continue;
    reported_segment = samples[i].segment;
    std::size_t peak = i;
    for (std::size_t k = i; k < samples.size() && samples[k].segment == reported_segment; ++k)
      if (outside(samples[k]) > outside(samples[peak])) peak = k;
    findings.push_back({segment_name(path, reported_segment),
                        "overshoots the keys' bounding box by " + fixed(outside(samples[peak]), 3) +
                            " units at t = " + fixed(samples[peak].time, 3) + " s (more than " +
                            fixed(limits.overshoot_fraction * 100.0, 0) + "% of its size " + fixed(size, 3) + ")"});
  }
}

void check_vfov(const CameraPath& path, const CameraTrack& track, std::vector<LintFinding>& findings) {
  const auto& segments = track.vfov_segments();
  for (std::size_t s = 0; s < segments.size(); ++s) {
    // Convex hull property: the curve stays within its control values.
    const auto [low, high] = std::minmax_element(segments[s].controls.begin(), segments[s].controls.end());
    if (*low <= 0.0 || *high >= 180.0)
      findings.push_back({segment_name(path, s), "vfov may leave (0, 180) degrees between these keys (controls span " +
                                                     fixed(*low, 2) + " to " + fixed(*high, 2) + ")"});
  }
}

}  // namespace

std::vector<LintFinding> lint_path(const CameraPath& path, const LintLimits& limits) {
  std::vector<LintFinding> findings;
  check_key_turns(path, limits, findings);
  check_up_vectors(path, limits, findings);
  const Shot shot(path);
  const std::vector<DenseSample> samples = dense_samples(shot, limits);
  check_spikes(path, samples, limits, findings);
  check_overshoot(path, samples, limits, findings);
  check_vfov(path, shot.track(), findings);
  check_lens(path, shot, findings);
  return findings;
}

}  // namespace camanim
