#include "camanim/anim/quat_math.hpp"

#include <algorithm>
#include <cmath>

namespace camanim {

Quat quat_from_xyzw(double x, double y, double z, double w) { return Quat(w, x, y, z); }

std::array<double, 4> quat_to_xyzw(const Quat& q) { return {q.x, q.y, q.z, q.w}; }

Quat short_arc(const Quat& q) { return q.w < 0.0 ? -q : q; }

Quat align_hemisphere(const Quat& a, const Quat& b) { return glm::dot(a, b) < 0.0 ? -b : b; }

glm::dvec3 quat_log(const Quat& q) {
  const Quat s = short_arc(q);
  const glm::dvec3 v(s.x, s.y, s.z);
  const double sin_half = glm::length(v);
  // atan2 keeps full precision at both small and near-180-degree angles, unlike acos(w).
  const double half_angle = std::atan2(sin_half, s.w);
  if (sin_half < 1e-12) return v / std::max(s.w, 1e-300);  // half_angle / sin_half -> 1 / w
  return v * (half_angle / sin_half);
}

Quat quat_exp(const glm::dvec3& half_angle_axis) {
  const double half_angle = glm::length(half_angle_axis);
  // sin(x)/x with its Taylor series near zero, where the quotient loses digits.
  const double sinc = half_angle < 1e-4 ? 1.0 - half_angle * half_angle / 6.0
                                        : std::sin(half_angle) / half_angle;
  const glm::dvec3 v = half_angle_axis * sinc;
  return Quat(std::cos(half_angle), v.x, v.y, v.z);
}

Quat quat_pow(const Quat& q, double a) { return quat_exp(a * quat_log(q)); }

Quat quat_lerp(const Quat& a, const Quat& b, double u) {
  return glm::normalize(quat_pow(b * glm::conjugate(a), u) * a);
}

double angle_between(const Quat& a, const Quat& b) {
  // atan2 of the relative rotation stays accurate near 0 and 180 degrees, unlike acos(dot).
  const Quat relative = short_arc(glm::normalize(b) * glm::conjugate(glm::normalize(a)));
  return 2.0 * std::atan2(glm::length(glm::dvec3(relative.x, relative.y, relative.z)), relative.w);
}

}  // namespace camanim
