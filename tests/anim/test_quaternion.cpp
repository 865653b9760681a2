// Quaternion algebra and the quaternion Catmull-Rom spline: unit length, keys hit,
// q/-q equivalence, constant-rate rotation, C1 angular velocity, and which GLM
// functions take the short arc.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "camanim/anim/camera_track.hpp"
#include "camanim/anim/quat_spline.hpp"
#include "test_helpers.hpp"

using namespace camanim;
using camanim::testing::Random;

namespace {

Quat about_y(double radians) { return glm::angleAxis(radians, glm::dvec3(0, 1, 0)); }

// Textbook slerp, independent of quat_lerp: (sin((1-u)w) a + sin(uw) b) / sin(w).
Quat reference_slerp(Quat a, Quat b, double u) {
  if (glm::dot(a, b) < 0.0) b = -b;
  // Angle between the 4-vectors, in the atan2 form that stays accurate near zero.
  const double omega = 2.0 * std::atan2(std::sqrt(glm::dot(a - b, a - b)), std::sqrt(glm::dot(a + b, a + b)));
  if (omega < 1e-12) return a;
  return (std::sin((1 - u) * omega) * a + std::sin(u * omega) * b) / std::sin(omega);
}

struct QuatKeys {
  std::vector<double> times;
  std::vector<Quat> values;
};

QuatKeys random_quat_keys(Random& random, std::size_t count, bool uneven, double max_step) {
  QuatKeys keys;
  double t = 0.0;
  Quat q = random.rotation();
  for (std::size_t i = 0; i < count; ++i) {
    keys.times.push_back(t);
    // Flip signs at random: the spline must not care.
    keys.values.push_back(random.uniform() < 0.5 ? q : -q);
    q = random.near(q, max_step);
    t += uneven ? random.uniform(0.2, 2.5) : 1.0;
  }
  return keys;
}

std::vector<CubicSegment<Quat>> bake(const QuatKeys& keys, EndCondition ends,
                                     RotationTangents tangents = RotationTangents::secant, double period = 0.0) {
  return quaternion_segments(extend_keys<Quat>(keys.times, keys.values, ends, period, reflect_rotation), tangents);
}

// World angular velocity at the segment's ends from its controls: 6 log(p1 p0^-1) / h.
glm::dvec3 start_rate(const CubicSegment<Quat>& s) {
  return 6.0 * quat_log(s.controls[1] * glm::conjugate(s.controls[0])) / s.duration();
}
glm::dvec3 end_rate(const CubicSegment<Quat>& s) {
  return 6.0 * quat_log(s.controls[3] * glm::conjugate(s.controls[2])) / s.duration();
}

// One-sided numerical angular velocity; Richardson extrapolation cancels the first-order error.
glm::dvec3 numeric_rate(const CubicSegment<Quat>& s, double u, double direction) {
  const auto difference = [&](double du) {
    const Quat a = de_casteljau(s.controls, u, QuatLerp{});
    const Quat b = de_casteljau(s.controls, u + direction * du, QuatLerp{});
    return direction * 2.0 * quat_log(b * glm::conjugate(a)) / (du * s.duration());
  };
  return 2.0 * difference(5e-5) - difference(1e-4);
}

}  // namespace

TEST_CASE("quaternion: log and exp are inverse and stable at tiny angles", "[unit][quaternion]") {
  Random random(21);
  for (int trial = 0; trial < 100; ++trial) {
    const Quat q = short_arc(random.rotation());
    REQUIRE(angle_between(quat_exp(quat_log(q)), q) < 1e-12);
  }
  const Quat tiny = about_y(1e-10);
  REQUIRE(quat_log(tiny).y == Approx(0.5e-10).epsilon(1e-9));
  REQUIRE(quat_pow(tiny, 0.5).y == Approx(0.25e-10).epsilon(1e-9));
  REQUIRE(glm::length(quat_log(Quat(1, 0, 0, 0))) == 0.0);
}

TEST_CASE("quaternion: powers take the short arc for q and -q alike", "[unit][quaternion]") {
  const Quat q = about_y(glm::radians(100.0));
  for (const Quat& representative : {q, -q}) {
    const Quat half = quat_pow(representative, 0.5);
    REQUIRE(glm::degrees(angle_between(Quat(1, 0, 0, 0), half)) == Approx(50.0));
  }
}

TEST_CASE("quaternion: quat_lerp agrees with the textbook slerp formula and glm::slerp", "[unit][quaternion]") {
  Random random(22);
  for (int trial = 0; trial < 200; ++trial) {
    const Quat a = random.rotation();
    const Quat b = random.uniform() < 0.5 ? random.rotation() : random.near(a, 1e-6);
    const double u = random.uniform();
    const Quat ours = quat_lerp(a, b, u);
    REQUIRE(angle_between(ours, reference_slerp(a, b, u)) < 1e-9);
    REQUIRE(angle_between(ours, glm::slerp(a, b, u)) < 1e-7);
  }
}

TEST_CASE("quaternion: pinned GLM 0.9.9.8 behaviour on opposite hemispheres", "[unit][quaternion][glm]") {
  // camanim relies on its own quat_pow/quat_log; glm::slerp is only a test oracle.
  const Quat a(1, 0, 0, 0);
  const Quat b = -about_y(glm::radians(90.0));  // same rotation as +90 degrees, w < 0
  // glm::slerp flips b to a's hemisphere: the short 45 degree halfway rotation.
  REQUIRE(glm::degrees(angle_between(a, glm::slerp(a, b, 0.5))) == Approx(45.0));
  // glm::mix does not flip: halfway along the long arc is 135 degrees.
  REQUIRE(glm::degrees(angle_between(a, glm::normalize(glm::mix(a, b, 0.5)))) == Approx(135.0));
  // glm::pow does not flip either, and it loses tiny angles entirely.
  REQUIRE(glm::degrees(angle_between(a, glm::pow(b, 0.5))) == Approx(135.0));
  REQUIRE(glm::pow(about_y(1e-9), 0.5).y == 0.0);
  // Ours takes the short arc in both cases.
  REQUIRE(glm::degrees(angle_between(a, quat_pow(b, 0.5))) == Approx(45.0));
}

TEST_CASE("quaternion spline: samples stay unit length and keys are hit", "[unit][quaternion]") {
  Random random(23);
  for (EndCondition ends : {EndCondition::clamp, EndCondition::reflect, EndCondition::loop}) {
    for (RotationTangents tangents : {RotationTangents::secant, RotationTangents::log_average}) {
      const QuatKeys keys = random_quat_keys(random, 6, true, 2.5);
      const auto segments = bake(keys, ends, tangents, keys.times.back() + 1.0);
      for (std::size_t i = 0; i < keys.times.size(); ++i)
        REQUIRE(angle_between(eval_rotation(segments, keys.times[i]), keys.values[i]) < 1e-9);
      for (int step = 0; step <= 500; ++step) {
        const double t = keys.times.back() * step / 500.0;
        const Quat q = de_casteljau(segments[find_segment(segments, t).segment].controls,
                                    find_segment(segments, t).u, QuatLerp{});
        REQUIRE(std::sqrt(glm::dot(q, q)) == Approx(1.0).margin(1e-12));
      }
    }
  }
}

TEST_CASE("quaternion spline: negating any key changes nothing (q and -q)", "[unit][quaternion]") {
  Random random(24);
  QuatKeys keys = random_quat_keys(random, 6, false, 1.5);
  const auto reference = bake(keys, EndCondition::clamp);
  keys.values[1] = -keys.values[1];
  keys.values[4] = -keys.values[4];
  const auto flipped = bake(keys, EndCondition::clamp);
  for (int step = 0; step <= 100; ++step) {
    const double t = 5.0 * step / 100.0;
    REQUIRE(angle_between(eval_rotation(reference, t), eval_rotation(flipped, t)) < 1e-12);
  }
}

TEST_CASE("quaternion spline: keys on opposite hemispheres never spin 360 degrees", "[unit][quaternion]") {
  // 0, 30, 60 degrees about Y, with the middle key stored as -q.
  const QuatKeys keys{{0, 1, 2}, {about_y(0), -about_y(glm::radians(30.0)), about_y(glm::radians(60.0))}};
  const auto segments = bake(keys, EndCondition::clamp);
  double travelled = 0.0;
  Quat previous = eval_rotation(segments, 0.0);
  for (int step = 1; step <= 1000; ++step) {
    const Quat q = eval_rotation(segments, 2.0 * step / 1000.0);
    travelled += angle_between(previous, q);
    previous = q;
  }
  REQUIRE(glm::degrees(travelled) == Approx(60.0).epsilon(1e-6));
}

TEST_CASE("quaternion spline: constant-rate rotation about one axis has constant angular speed", "[unit][quaternion]") {
  // 40 degrees per second about Y; reflect ends extend the rate past the ends.
  QuatKeys keys;
  for (int i = 0; i < 6; ++i) {
    keys.times.push_back(i);
    keys.values.push_back(about_y(glm::radians(40.0 * i)));
  }
  const auto segments = bake(keys, EndCondition::reflect);
  for (int step = 0; step <= 500; ++step) {
    const double t = 5.0 * step / 500.0;
    const glm::dvec3 omega = eval_angular_velocity(segments, t);
    REQUIRE(glm::degrees(omega.y) == Approx(40.0).epsilon(1e-6));
    REQUIRE(std::abs(omega.x) + std::abs(omega.z) < 1e-9);
    REQUIRE(angle_between(eval_rotation(segments, t), about_y(glm::radians(40.0 * t))) < 1e-9);
  }
}

TEST_CASE("quaternion spline: angular velocity is continuous at keys", "[unit][quaternion]") {
  Random random(25);
  for (RotationTangents tangents : {RotationTangents::secant, RotationTangents::log_average}) {
    for (EndCondition ends : {EndCondition::clamp, EndCondition::reflect, EndCondition::phantom, EndCondition::loop}) {
      const QuatKeys keys = random_quat_keys(random, 7, true, 2.0);
      const auto segments = bake(keys, ends, tangents, keys.times.back() + 0.8);
      for (std::size_t s = 0; s + 1 < segments.size(); ++s) {
        const glm::dvec3 before = end_rate(segments[s]);
        const glm::dvec3 after = start_rate(segments[s + 1]);
        REQUIRE(glm::length(before - after) < 1e-9 * (1.0 + glm::length(before)));
        // The control-polygon rates are the curve's: checked against finite differences.
        REQUIRE(glm::length(numeric_rate(segments[s], 1.0, -1.0) - before) < 1e-5 * (1.0 + glm::length(before)));
        REQUIRE(glm::length(numeric_rate(segments[s + 1], 0.0, 1.0) - after) < 1e-5 * (1.0 + glm::length(after)));
      }
    }
  }
}

TEST_CASE("quaternion spline: even keys give the secant controls with exponent 1/6", "[unit][quaternion]") {
  Random random(26);
  QuatKeys keys = random_quat_keys(random, 5, false, 1.0);
  for (std::size_t i = 1; i < keys.values.size(); ++i)
    keys.values[i] = align_hemisphere(keys.values[i - 1], keys.values[i]);
  const auto segments = bake(keys, EndCondition::phantom);
  const auto& q = keys.values;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::size_t i = s + 1;
    const Quat p1 = quat_pow(q[i + 1] * glm::conjugate(q[i - 1]), 1.0 / 6.0) * q[i];
    const Quat p2 = glm::conjugate(quat_pow(q[i + 2] * glm::conjugate(q[i]), 1.0 / 6.0)) * q[i + 1];
    REQUIRE(angle_between(segments[s].controls[1], p1) < 1e-12);
    REQUIRE(angle_between(segments[s].controls[2], p2) < 1e-12);
  }
}

TEST_CASE("quaternion spline: reflect end uses q(-1) = q0 q1^-1 q0", "[unit][quaternion]") {
  const QuatKeys keys{{0, 1, 2}, {about_y(0.2), glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 1, 0))), about_y(1.0)}};
  const auto segments = bake(keys, EndCondition::reflect);
  const Quat before = keys.values[0] * glm::conjugate(keys.values[1]) * keys.values[0];
  const Quat p1 = quat_pow(keys.values[1] * glm::conjugate(before), 1.0 / 6.0) * keys.values[0];
  REQUIRE(angle_between(segments[0].controls[1], p1) < 1e-12);
  // Equivalently the start rotates a third of the way towards q1: (q1 q0^-1)^(1/3) q0.
  REQUIRE(angle_between(segments[0].controls[1], quat_pow(keys.values[1] * glm::conjugate(keys.values[0]), 1.0 / 3.0) *
                                                     keys.values[0]) < 1e-12);
}

TEST_CASE("quaternion spline: neighbouring samples never jump by a large angle", "[unit][quaternion]") {
  Random random(27);
  const QuatKeys keys = random_quat_keys(random, 8, true, 2.8);
  const auto segments = bake(keys, EndCondition::clamp);
  const int steps = 4000;
  const double duration = keys.times.back() - keys.times.front();
  Quat previous = eval_rotation(segments, 0.0);
  for (int step = 1; step <= steps; ++step) {
    const Quat q = eval_rotation(segments, duration * step / steps);
    // Keys are at most 2.8 rad apart over >= 0.2 s; the spline stays within ~ pi rad/s * dt.
    REQUIRE(angle_between(previous, q) < 0.05);
    previous = q;
  }
}

TEST_CASE("quaternion spline: secant and log-average agree about one axis with even keys, and differ otherwise", "[unit][quaternion]") {
  QuatKeys coaxial{{0, 1, 2, 3}, {about_y(0), about_y(0.5), about_y(1.5), about_y(1.7)}};
  const auto secant = bake(coaxial, EndCondition::clamp, RotationTangents::secant);
  const auto average = bake(coaxial, EndCondition::clamp, RotationTangents::log_average);
  for (double t : {0.3, 1.2, 2.6}) REQUIRE(angle_between(eval_rotation(secant, t), eval_rotation(average, t)) < 1e-12);

  Random random(28);
  const QuatKeys general = random_quat_keys(random, 5, false, 2.0);
  const auto secant2 = bake(general, EndCondition::clamp, RotationTangents::secant);
  const auto average2 = bake(general, EndCondition::clamp, RotationTangents::log_average);
  REQUIRE(angle_between(eval_rotation(secant2, 1.5), eval_rotation(average2, 1.5)) > 1e-6);

  // Uneven keys about one axis: log-average weights the two turns like a parabola's
  // slope, secant like the positions' chord, so they differ here too.
  const QuatKeys uneven{{0, 1, 3, 3.5}, {about_y(0), about_y(0.5), about_y(1.5), about_y(1.7)}};
  const auto secant3 = bake(uneven, EndCondition::clamp, RotationTangents::secant);
  const auto average3 = bake(uneven, EndCondition::clamp, RotationTangents::log_average);
  REQUIRE(angle_between(eval_rotation(secant3, 1.5), eval_rotation(average3, 1.5)) > 1e-6);
}

TEST_CASE("quaternion spline: secant about one axis is the scalar Catmull-Rom of the angle, for uneven keys too", "[unit][quaternion]") {
  const std::vector<double> times{0.0, 0.4, 1.9, 2.3, 4.0};
  const std::vector<double> angles{0.1, 0.6, 1.4, 1.2, 2.0};
  QuatKeys keys{times, {}};
  for (double angle : angles) keys.values.push_back(about_y(angle));
  const auto mirror = [](double a, double b) { return 2.0 * a - b; };
  for (EndCondition ends : {EndCondition::clamp, EndCondition::reflect, EndCondition::phantom}) {
    const auto rotations = bake(keys, ends, RotationTangents::secant);
    const auto scalar = catmull_rom_segments(extend_keys<double>(times, angles, ends, 0.0, mirror));
    for (int step = 0; step <= 400; ++step) {
      const double t = times.front() + (times.back() - times.front()) * step / 400.0;
      REQUIRE(angle_between(eval_rotation(rotations, t), about_y(eval_segments(scalar, t))) < 1e-12);
    }
  }
}

TEST_CASE("quaternion spline: tangent names round-trip, and the old name seed still means secant", "[unit][quaternion]") {
  REQUIRE(parse_rotation_tangents("secant") == RotationTangents::secant);
  REQUIRE(parse_rotation_tangents("log-average") == RotationTangents::log_average);
  REQUIRE(to_string(RotationTangents::secant) == "secant");
  REQUIRE(TrackOptions{}.rotation_tangents == RotationTangents::secant);
  REQUIRE_FALSE(parse_rotation_tangents("tcb").has_value());

  // Old files keep working; the alias parser tells a reader when to warn.
  REQUIRE(parse_rotation_tangents(kDeprecatedSecantName) == RotationTangents::secant);
  REQUIRE(parse_deprecated_rotation_tangents("seed") == RotationTangents::secant);
  REQUIRE_FALSE(parse_deprecated_rotation_tangents("secant").has_value());
  REQUIRE_FALSE(parse_deprecated_rotation_tangents("log-average").has_value());
  REQUIRE_FALSE(parse_deprecated_rotation_tangents("tcb").has_value());
  // The alias stays out of the table that error messages and --help list.
  for (const auto& entry : kRotationTangents) REQUIRE(entry.name != kDeprecatedSecantName);
}
