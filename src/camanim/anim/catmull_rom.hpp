// Catmull-Rom splines (Catmull and Rom 1974) through timed keys, baked into cubic
// Bezier segments, for scalars and vectors; quat_spline.hpp reuses the end
// conditions and segment lookup for rotations. Derivation in docs/splines.md.
//
// Keys c_j at strictly increasing times t_j. Segment j runs from t_j to t_{j+1},
// h_j = t_{j+1} - t_j, local parameter u = (t - t_j) / h_j in [0, 1].
// Velocity at a key (units per second), a secant over the two neighbours:
//     v_j = (c_{j+1} - c_{j-1}) / (t_{j+1} - t_{j-1})
// Bezier controls of segment j:
//     p0 = c_j,  p1 = c_j + (h_j / 3) v_j,  p2 = c_{j+1} - (h_j / 3) v_{j+1},  p3 = c_{j+1}
// Since dc/dt = 3 (p1 - p0) / h_j at u = 0 and 3 (p3 - p2) / h_j at u = 1, both
// segments meeting at a key have velocity v_j there: C1 in time, even for uneven keys.
// With evenly spaced keys h_j / (3 (t_{j+1} - t_{j-1})) = 1/6, the textbook rule
//     p1 - p0 = 1/6 (c(i+1) - c(i-1)),  p3 - p2 = 1/6 (c(i+2) - c(i)).
//
// End conditions supply the neighbours c_{-1} and c_n of the first and last key:
//   clamp    c_{-1} = c_0, c_n = c_{n-1}: the ends ease in at half the secant speed.
//   reflect  c_{-1} = 2 c_0 - c_1: the curve leaves c_0 heading straight at c_1.
//   phantom  the first and last keys only shape tangents; the shot runs from the
//            second key to the second-to-last: of keys c(-1)..c(n+1)
//            it passes through c(0)..c(n).
//   loop     closed: the last key joins the first after the path's period, with
//            neighbours wrapped around, so the seam is C1 as well.
// Added neighbours sit one interval beyond the end key (t_{-1} = 2 t_0 - t_1), so
// clamp and reflect give the end velocities (c_1 - c_0) / (2 h_0) and (c_1 - c_0) / h_0.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "camanim/anim/bezier.hpp"

namespace camanim {

enum class EndCondition { clamp, reflect, phantom, loop };

struct EndConditionInfo {
  EndCondition value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<EndConditionInfo, 4> kEndConditions{{
    {EndCondition::clamp, "clamp", "repeat the end keys (the default): gentle starts and stops"},
    {EndCondition::reflect, "reflect", "mirror the neighbours of the end keys: straight, full-speed ends"},
    {EndCondition::phantom, "phantom", "first and last keys only shape tangents; shot runs from key 1 to key n-2"},
    {EndCondition::loop, "loop", "closed path; the last key joins the first after `period` seconds"},
}};

std::string_view to_string(EndCondition ends);
std::optional<EndCondition> parse_end_condition(std::string_view name);

// Fewest keys each end condition accepts.
int min_key_count(EndCondition ends);

// Keys with the neighbours the construction needs: segment s of the drawn shot
// uses keys s .. s + 3 and runs from key s + 1 to key s + 2.
template <class T>
struct ExtendedKeys {
  std::vector<double> times;
  std::vector<T> values;
  std::size_t segment_count() const { return values.size() - 3; }
};

// b mirrored across a, 2a - b: extend_keys' reflection for points and scalars
// (rotations use their own, a b^-1 a).
struct ReflectPoint {
  template <class T>
  T operator()(const T& a, const T& b) const { return 2.0 * a - b; }
};

// Adds the end condition's neighbours. `reflect(a, b)` mirrors b across a
// (ReflectPoint for vectors, a b^-1 a for rotations). `period` is used by loop only.
template <class T, class Reflect>
ExtendedKeys<T> extend_keys(std::span<const double> times, std::span<const T> values,
                            EndCondition ends, double period, Reflect reflect) {
  const std::size_t n = values.size();
  assert(times.size() == n && static_cast<int>(n) >= min_key_count(ends));
  ExtendedKeys<T> out;
  switch (ends) {
    case EndCondition::phantom:
      out.times.assign(times.begin(), times.end());
      out.values.assign(values.begin(), values.end());
      break;
    case EndCondition::clamp:
    case EndCondition::reflect: {
      const bool clamp = ends == EndCondition::clamp;
      out.times.push_back(2.0 * times[0] - times[1]);
      out.values.push_back(clamp ? values[0] : reflect(values[0], values[1]));
      out.times.insert(out.times.end(), times.begin(), times.end());
      out.values.insert(out.values.end(), values.begin(), values.end());
      out.times.push_back(2.0 * times[n - 1] - times[n - 2]);
      out.values.push_back(clamp ? values[n - 1] : reflect(values[n - 1], values[n - 2]));
      break;
    }
    case EndCondition::loop:
      out.times.push_back(times[n - 1] - period);
      out.values.push_back(values[n - 1]);
      out.times.insert(out.times.end(), times.begin(), times.end());
      out.values.insert(out.values.end(), values.begin(), values.end());
      out.times.push_back(times[0] + period);
      out.values.push_back(values[0]);
      out.times.push_back(times[1] + period);
      out.values.push_back(values[1]);
      break;
  }
  return out;
}

// One baked cubic piece over global time [t_begin, t_end].
template <class T>
struct CubicSegment {
  double t_begin = 0.0;
  double t_end = 1.0;
  std::array<T, 4> controls;
  double duration() const { return t_end - t_begin; }
};

// Segment index and local parameter u in [0, 1] for global time t; times
// outside the segments clamp to the first or last end.
struct SegmentParam {
  std::size_t segment = 0;
  double u = 0.0;
};

template <class T>
SegmentParam find_segment(const std::vector<CubicSegment<T>>& segments, double t) {
  assert(!segments.empty());
  // First segment whose end is at or after t; keys land on the segment they start.
  auto it = std::lower_bound(segments.begin(), segments.end(), t,
                             [](const CubicSegment<T>& s, double time) { return s.t_end < time; });
  if (it == segments.end()) return {segments.size() - 1, 1.0};
  const auto segment = static_cast<std::size_t>(it - segments.begin());
  const double u = (t - it->t_begin) / it->duration();
  return {segment, std::clamp(u, 0.0, 1.0)};
}

// Bakes the Catmull-Rom segments for linear values (double, glm::dvec3).
template <class T>
std::vector<CubicSegment<T>> catmull_rom_segments(const ExtendedKeys<T>& keys) {
  std::vector<CubicSegment<T>> segments(keys.segment_count());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::size_t j = s + 1;  // the segment runs from key j to key j + 1
    const double t0 = keys.times[j];
    const double t1 = keys.times[j + 1];
    const double h = t1 - t0;
    // p1 - p0 = (h_j / 3) v_j: 1/6 (c(i+1) - c(i-1)) for even keys (see header).
    const double out_weight = h / (3.0 * (keys.times[j + 1] - keys.times[j - 1]));
    const double in_weight = h / (3.0 * (keys.times[j + 2] - keys.times[j]));
    CubicSegment<T>& segment = segments[s];
    segment.t_begin = t0;
    segment.t_end = t1;
    segment.controls[0] = keys.values[j];
    segment.controls[1] = keys.values[j] + (keys.values[j + 1] - keys.values[j - 1]) * out_weight;
    segment.controls[2] = keys.values[j + 1] - (keys.values[j + 2] - keys.values[j]) * in_weight;
    segment.controls[3] = keys.values[j + 1];
  }
  return segments;
}

template <class T>
T eval_segments(const std::vector<CubicSegment<T>>& segments, double t) {
  const SegmentParam at = find_segment(segments, t);
  return de_casteljau(segments[at.segment].controls, at.u);
}

// dc/dt in units per second (the Bezier derivative over the segment's duration).
template <class T>
T eval_segments_velocity(const std::vector<CubicSegment<T>>& segments, double t) {
  const SegmentParam at = find_segment(segments, t);
  const CubicSegment<T>& segment = segments[at.segment];
  return bezier_derivative(segment.controls, at.u) * (1.0 / segment.duration());
}

}  // namespace camanim
