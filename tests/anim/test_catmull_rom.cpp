// Catmull-Rom position splines: interpolation, the 1/6 rule for even keys, C1 joins
// for even and uneven keys, and every end condition.
#include <catch2/catch.hpp>

#include <vector>

#include "camanim/anim/camera_track.hpp"
#include "camanim/anim/catmull_rom.hpp"
#include "test_helpers.hpp"

using namespace camanim;
using camanim::testing::Random;
using camanim::testing::distance;

namespace {

const auto kMirror = [](const auto& a, const auto& b) { return 2.0 * a - b; };

struct Keys {
  std::vector<double> times;
  std::vector<glm::dvec3> values;
};

Keys random_keys(Random& random, std::size_t count, bool uneven) {
  Keys keys;
  double t = random.uniform(-2, 2);
  for (std::size_t i = 0; i < count; ++i) {
    keys.times.push_back(t);
    keys.values.push_back(random.vec3());
    t += uneven ? random.uniform(0.1, 3.0) : 0.75;
  }
  return keys;
}

std::vector<CubicSegment<glm::dvec3>> bake(const Keys& keys, EndCondition ends, double period = 0.0) {
  return catmull_rom_segments(extend_keys<glm::dvec3>(keys.times, keys.values, ends, period, kMirror));
}

glm::dvec3 velocity_at(const CubicSegment<glm::dvec3>& segment, double u) {
  return bezier_derivative(segment.controls, u) / segment.duration();
}

}  // namespace

TEST_CASE("catmull-rom: evenly spaced keys give exactly the 1/6 rule's controls", "[unit][catmull-rom]") {
  Random random(11);
  const Keys keys = random_keys(random, 6, false);
  // phantom uses the keys as c(-1)..c(n+1) directly, with no added neighbours.
  const auto segments = bake(keys, EndCondition::phantom);
  REQUIRE(segments.size() == 3);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::size_t i = s + 1;
    const auto& c = keys.values;
    const auto& p = segments[s].controls;
    REQUIRE(p[0] == c[i]);
    REQUIRE(distance(p[1], c[i] + (c[i + 1] - c[i - 1]) / 6.0) < 1e-14);
    REQUIRE(distance(p[2], c[i + 1] - (c[i + 2] - c[i]) / 6.0) < 1e-14);
    REQUIRE(p[3] == c[i + 1]);
  }
}

TEST_CASE("catmull-rom: the spline passes through every key", "[unit][catmull-rom]") {
  Random random(12);
  for (EndCondition ends : {EndCondition::clamp, EndCondition::reflect, EndCondition::loop}) {
    for (bool uneven : {false, true}) {
      const Keys keys = random_keys(random, 7, uneven);
      const double period = keys.times.back() - keys.times.front() + 1.3;
      const auto segments = bake(keys, ends, period);
      for (std::size_t i = 0; i < keys.times.size(); ++i)
        REQUIRE(distance(eval_segments(segments, keys.times[i]), keys.values[i]) < 1e-12);
    }
  }
}

TEST_CASE("catmull-rom: velocity is continuous at keys, even for uneven key times", "[unit][catmull-rom]") {
  Random random(13);
  for (EndCondition ends : {EndCondition::clamp, EndCondition::reflect, EndCondition::phantom, EndCondition::loop}) {
    const Keys keys = random_keys(random, 8, true);
    const auto segments = bake(keys, ends, keys.times.back() - keys.times.front() + 0.9);
    for (std::size_t s = 0; s + 1 < segments.size(); ++s) {
      REQUIRE(segments[s].controls[3] == segments[s + 1].controls[0]);  // C0
      const glm::dvec3 before = velocity_at(segments[s], 1.0);
      const glm::dvec3 after = velocity_at(segments[s + 1], 0.0);
      REQUIRE(distance(before, after) < 1e-10 * (1.0 + glm::length(before)));  // C1 in time
    }
  }
}

TEST_CASE("catmull-rom: key velocity is the secant over the neighbours in units per second", "[unit][catmull-rom]") {
  Random random(14);
  const Keys keys = random_keys(random, 5, true);
  const auto segments = bake(keys, EndCondition::clamp);
  for (std::size_t i = 1; i + 1 < keys.times.size(); ++i) {
    const glm::dvec3 expected = (keys.values[i + 1] - keys.values[i - 1]) / (keys.times[i + 1] - keys.times[i - 1]);
    REQUIRE(distance(velocity_at(segments[i], 0.0), expected) < 1e-10);
  }
}

TEST_CASE("catmull-rom: an uneven-time C1 check fails for the naive 1/6 rule", "[unit][catmull-rom]") {
  // Guards the test above: without the time weights, velocity jumps at keys.
  const std::vector<double> t{0.0, 1.0, 4.0};
  const std::vector<double> c{0.0, 1.0, 2.0};
  const double naive_left = 3.0 * (c[2] - c[0]) / 6.0 / (t[1] - t[0]);
  const double naive_right = 3.0 * (c[2] - c[0]) / 6.0 / (t[2] - t[1]);
  REQUIRE(std::abs(naive_left - naive_right) > 0.1);
  const auto segments = catmull_rom_segments(extend_keys<double>(t, c, EndCondition::clamp, 0.0, kMirror));
  REQUIRE(bezier_derivative(segments[0].controls, 1.0) / 1.0 ==
          Approx(bezier_derivative(segments[1].controls, 0.0) / 3.0));
}

TEST_CASE("catmull-rom: clamp and reflect end velocities", "[unit][catmull-rom]") {
  const Keys keys{{0.0, 2.0, 3.0}, {glm::dvec3(0), glm::dvec3(4, 0, 0), glm::dvec3(4, 2, 0)}};
  const auto clamped = bake(keys, EndCondition::clamp);
  const auto reflected = bake(keys, EndCondition::reflect);
  // clamp: c(-1) = c(0), so v0 = (c1 - c0) / (2 h0); reflect: c(-1) = 2c0 - c1, v0 = (c1 - c0) / h0.
  REQUIRE(distance(velocity_at(clamped.front(), 0.0), glm::dvec3(1, 0, 0)) < 1e-12);
  REQUIRE(distance(velocity_at(reflected.front(), 0.0), glm::dvec3(2, 0, 0)) < 1e-12);
  REQUIRE(distance(velocity_at(clamped.back(), 1.0), glm::dvec3(0, 1, 0)) < 1e-12);
  REQUIRE(distance(velocity_at(reflected.back(), 1.0), glm::dvec3(0, 2, 0)) < 1e-12);
}

TEST_CASE("catmull-rom: reflect on collinear evenly spaced keys is a straight line at constant speed", "[unit][catmull-rom]") {
  const Keys keys{{0, 1, 2, 3}, {glm::dvec3(0), glm::dvec3(1, 2, 3), glm::dvec3(2, 4, 6), glm::dvec3(3, 6, 9)}};
  const auto segments = bake(keys, EndCondition::reflect);
  for (int step = 0; step <= 30; ++step) {
    const double t = step / 10.0;
    REQUIRE(distance(eval_segments(segments, t), t * glm::dvec3(1, 2, 3)) < 1e-12);
  }
}

TEST_CASE("catmull-rom: phantom runs from the second key to the second-to-last", "[unit][catmull-rom]") {
  Random random(15);
  const Keys keys = random_keys(random, 6, true);
  const auto segments = bake(keys, EndCondition::phantom);
  REQUIRE(segments.size() == 3);
  REQUIRE(segments.front().t_begin == keys.times[1]);
  REQUIRE(segments.back().t_end == keys.times[4]);
  REQUIRE(eval_segments(segments, keys.times[1]) == keys.values[1]);
}

TEST_CASE("catmull-rom: loop closes with C0 and C1 across the seam", "[unit][catmull-rom]") {
  Random random(16);
  const Keys keys = random_keys(random, 5, true);
  const double period = keys.times.back() - keys.times.front() + 1.7;
  const auto segments = bake(keys, EndCondition::loop, period);
  REQUIRE(segments.size() == 5);
  REQUIRE(segments.back().t_end == Approx(keys.times.front() + period));
  REQUIRE(segments.back().controls[3] == segments.front().controls[0]);
  REQUIRE(distance(velocity_at(segments.back(), 1.0), velocity_at(segments.front(), 0.0)) < 1e-10);
}

TEST_CASE("catmull-rom: find_segment maps times to segments and local u", "[unit][catmull-rom]") {
  const Keys keys{{0.0, 1.0, 3.0}, {glm::dvec3(0), glm::dvec3(1), glm::dvec3(2)}};
  const auto segments = bake(keys, EndCondition::clamp);
  CHECK(find_segment(segments, 0.5).segment == 0);
  CHECK(find_segment(segments, 0.5).u == Approx(0.5));
  CHECK(find_segment(segments, 2.0).segment == 1);
  CHECK(find_segment(segments, 2.0).u == Approx(0.5));
  CHECK(find_segment(segments, -5.0).u == 0.0);
  CHECK(find_segment(segments, 9.0).segment == 1);
  CHECK(find_segment(segments, 9.0).u == 1.0);
}

TEST_CASE("catmull-rom: end-condition names round-trip through the table", "[unit][catmull-rom]") {
  for (const EndConditionInfo& info : kEndConditions) REQUIRE(parse_end_condition(info.name) == info.value);
  REQUIRE_FALSE(parse_end_condition("clamped").has_value());
  REQUIRE(min_key_count(EndCondition::phantom) == 4);
  REQUIRE(min_key_count(EndCondition::clamp) == 2);
}
