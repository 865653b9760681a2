// Quaternion Catmull-Rom spline (Shoemake 1985): the position construction of
// catmull_rom.hpp carried over to rotations; derivation in docs/splines.md.
//
// Substitutions: a - b -> a b^-1, k a -> a^k, and de Casteljau with
// lerp(a, b, u) = (b a^-1)^u a, all multiplying on the left (world frame).
// Keys (with their end-condition neighbours, see catmull_rom.hpp) are first
// hemisphere-aligned, dot(q_j, q_{j-1}) >= 0, so q and -q never cause a 360 degree
// spin; every power then takes the short arc (quat_pow). For segment j, with the
// same weights as positions (1/6 for evenly spaced keys):
//   secant (default) p1 = (q_{j+1} q_{j-1}^-1)^(h_j / (3 (t_{j+1} - t_{j-1}))) q_j
//                    p2 = ((q_{j+2} q_j^-1)^(h_j / (3 (t_{j+2} - t_j))))^-1 q_{j+1}
//                    the tangent follows the secant rotation from the previous key
//                    to the next, as positions follow c_{j+1} - c_{j-1}.
//   log-average      the tangent at key j is a time-weighted mean of the incoming
//                    and outgoing log maps (Kochanek-Bartels 1984 with tension,
//                    continuity and bias 0, as in the `splines` Python library):
//                      w_in = log(q_j q_{j-1}^-1) / (t_j - t_{j-1}),
//                      w_out = log(q_{j+1} q_j^-1) / (t_{j+1} - t_j),
//                      w_j = ((t_{j+1} - t_j) w_in + (t_j - t_{j-1}) w_out) / (t_{j+1} - t_{j-1})
//                    p1 = exp(w_j h_j / 3) q_j,  p2 = exp(-w_{j+1} h_j / 3) q_{j+1}.
// Both give the same world-frame angular velocity on either side of a key (C1).
// For evenly spaced keys about one axis they agree exactly. Otherwise secant takes
// one chord over two intervals (log of a product) and, about one axis, reproduces
// the scalar spline of the angle for any spacing; log-average adds the two turns'
// logs, weighted like the slope of a parabola through three keys.
// secant needs each two-interval turn q_{j+1} q_{j-1}^-1 below 180 degrees, or the
// short arc reverses the tangent; log-average needs only each single turn below it.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "camanim/anim/catmull_rom.hpp"
#include "camanim/anim/quat_math.hpp"

namespace camanim {

enum class RotationTangents { secant, log_average };

struct RotationTangentsInfo {
  RotationTangents value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<RotationTangentsInfo, 2> kRotationTangents{{
    {RotationTangents::secant, "secant", "powers of the secant rotation q_{j+1} q_{j-1}^-1 (the default)"},
    {RotationTangents::log_average, "log-average", "mean of incoming and outgoing log maps (Kochanek-Bartels)"},
}};

std::string_view to_string(RotationTangents tangents);

// A name from kRotationTangents, or a deprecated alias (so old files keep working);
// nullopt for anything else.
std::optional<RotationTangents> parse_rotation_tangents(std::string_view name);

// "secant" was called "seed" until it was renamed for what it computes.
inline constexpr std::string_view kDeprecatedSecantName = "seed";

inline constexpr std::array<RotationTangentsInfo, 1> kDeprecatedRotationTangents{{
    {RotationTangents::secant, kDeprecatedSecantName, "old name of secant"},
}};

// The value of a deprecated alias, nullopt for current names and unknown ones:
// readers call it to warn "'seed' was renamed to 'secant'".
std::optional<RotationTangents> parse_deprecated_rotation_tangents(std::string_view name);

// a b^-1 a: the rotation as far past a as b is before it (reflect end condition).
Quat reflect_rotation(const Quat& a, const Quat& b);

// Aligns hemispheres in order, then bakes one quaternion Bezier per segment.
std::vector<CubicSegment<Quat>> quaternion_segments(ExtendedKeys<Quat> keys,
                                                    RotationTangents tangents);

// Unit rotation at global time t (de Casteljau with QuatLerp).
Quat eval_rotation(const std::vector<CubicSegment<Quat>>& segments, double t);

// World-frame angular velocity (radians per second, axis * rate) at global time t,
// by a central difference inside the segment.
glm::dvec3 eval_angular_velocity(const std::vector<CubicSegment<Quat>>& segments, double t);

}  // namespace camanim
