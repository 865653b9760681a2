// Unit-quaternion operations behind the quaternion spline's substitutions: a - b ->
// a b^-1, k a -> a^k, lerp -> (b a^-1)^u a. Double precision; q and -q are one rotation.
#pragma once

#include <array>

#include <glm/gtc/quaternion.hpp>

namespace camanim {

using Quat = glm::dquat;

// Builds a quaternion from the file order [x, y, z, w] (GLM's constructor is w-first).
Quat quat_from_xyzw(double x, double y, double z, double w);
std::array<double, 4> quat_to_xyzw(const Quat& q);

// The same rotation with w >= 0, i.e. the representative whose angle is <= 180 degrees.
Quat short_arc(const Quat& q);

// Returns b or -b, whichever is on a's hemisphere (dot(a, result) >= 0).
Quat align_hemisphere(const Quat& a, const Quat& b);

// Quaternion logarithm of a unit quaternion (short arc): the vector (theta/2) * axis.
// Stable as the angle goes to zero.
glm::dvec3 quat_log(const Quat& q);

// Inverse of quat_log: exp((theta/2) axis) = (cos(theta/2), sin(theta/2) axis).
Quat quat_exp(const glm::dvec3& half_angle_axis);

// q^a = exp(a log q), taking the short arc of q first (the spline's k a -> a^k).
Quat quat_pow(const Quat& q, double a);

// Slerp in the form (b a^-1)^u a, the blend that replaces (1 - u) a + u b in
// de Casteljau: a at u = 0, b at u = 1, along the short arc.
Quat quat_lerp(const Quat& a, const Quat& b, double u);

// Rotation angle (radians, in [0, pi]) from a to b, ignoring the sign of either.
double angle_between(const Quat& a, const Quat& b);

// de Casteljau blending functor for quaternions.
struct QuatLerp {
  Quat operator()(const Quat& a, const Quat& b, double u) const { return quat_lerp(a, b, u); }
};

}  // namespace camanim
