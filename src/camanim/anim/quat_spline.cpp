#include "camanim/anim/quat_spline.hpp"

#include <algorithm>

#include "camanim/base/name_table.hpp"

namespace camanim {

std::string_view to_string(RotationTangents tangents) { return name_in(kRotationTangents, tangents); }

std::optional<RotationTangents> parse_rotation_tangents(std::string_view name) {
  if (const auto current = value_in(kRotationTangents, name)) return current;
  return parse_deprecated_rotation_tangents(name);
}

std::optional<RotationTangents> parse_deprecated_rotation_tangents(std::string_view name) {
  return value_in(kDeprecatedRotationTangents, name);
}

Quat reflect_rotation(const Quat& a, const Quat& b) {
  return glm::normalize(a * glm::conjugate(b) * a);
}

namespace {

// Log-map angular rate at key j (half-angle vector per second) for log-average.
glm::dvec3 log_average_rate(const ExtendedKeys<Quat>& keys, std::size_t j) {
  const double dt_in = keys.times[j] - keys.times[j - 1];
  const double dt_out = keys.times[j + 1] - keys.times[j];
  const glm::dvec3 rate_in = quat_log(keys.values[j] * glm::conjugate(keys.values[j - 1])) / dt_in;
  const glm::dvec3 rate_out = quat_log(keys.values[j + 1] * glm::conjugate(keys.values[j])) / dt_out;
  return (dt_out * rate_in + dt_in * rate_out) / (dt_in + dt_out);
}

}  // namespace

std::vector<CubicSegment<Quat>> quaternion_segments(ExtendedKeys<Quat> keys,
                                                    RotationTangents tangents) {
  for (Quat& q : keys.values) q = glm::normalize(q);
  for (std::size_t j = 1; j < keys.values.size(); ++j)
    keys.values[j] = align_hemisphere(keys.values[j - 1], keys.values[j]);

  std::vector<CubicSegment<Quat>> segments(keys.segment_count());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::size_t j = s + 1;
    const std::vector<Quat>& q = keys.values;
    const double h = keys.times[j + 1] - keys.times[j];
    CubicSegment<Quat>& segment = segments[s];
    segment.t_begin = keys.times[j];
    segment.t_end = keys.times[j + 1];
    segment.controls[0] = q[j];
    segment.controls[3] = q[j + 1];
    if (tangents == RotationTangents::secant) {
      const double out_weight = h / (3.0 * (keys.times[j + 1] - keys.times[j - 1]));
      const double in_weight = h / (3.0 * (keys.times[j + 2] - keys.times[j]));
      // The positions' p1 - p0 = (c_{j+1} - c_{j-1}) h_j / (3 (t_{j+1} - t_{j-1})), with
      // a - b -> a b^-1 and k a -> a^k (docs/splines.md).
      segment.controls[1] = quat_pow(q[j + 1] * glm::conjugate(q[j - 1]), out_weight) * q[j];
      segment.controls[2] =
          glm::conjugate(quat_pow(q[j + 2] * glm::conjugate(q[j]), in_weight)) * q[j + 1];
    } else {
      segment.controls[1] = quat_exp(log_average_rate(keys, j) * (h / 3.0)) * q[j];
      segment.controls[2] = quat_exp(log_average_rate(keys, j + 1) * (-h / 3.0)) * q[j + 1];
    }
    segment.controls[1] = glm::normalize(segment.controls[1]);
    segment.controls[2] = glm::normalize(segment.controls[2]);
  }
  return segments;
}

Quat eval_rotation(const std::vector<CubicSegment<Quat>>& segments, double t) {
  const SegmentParam at = find_segment(segments, t);
  return glm::normalize(de_casteljau(segments[at.segment].controls, at.u, QuatLerp{}));
}

glm::dvec3 eval_angular_velocity(const std::vector<CubicSegment<Quat>>& segments, double t) {
  const SegmentParam at = find_segment(segments, t);
  const CubicSegment<Quat>& segment = segments[at.segment];
  constexpr double kStep = 1e-5;
  const double u0 = std::max(0.0, at.u - kStep);
  const double u1 = std::min(1.0, at.u + kStep);
  const Quat q0 = de_casteljau(segment.controls, u0, QuatLerp{});
  const Quat q1 = de_casteljau(segment.controls, u1, QuatLerp{});
  // 2 log(q1 q0^-1) is the rotation vector that carries q0 to q1.
  return 2.0 * quat_log(q1 * glm::conjugate(q0)) / ((u1 - u0) * segment.duration());
}

}  // namespace camanim
