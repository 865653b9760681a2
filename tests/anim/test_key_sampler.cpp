// glTF animation samplers against values computed by hand from the spec's
// formulas (glTF 2.0, appendix C): STEP holds, LINEAR slerps rotations,
// CUBICSPLINE is the Hermite form with h-scaled tangents.
#include <catch2/catch.hpp>

#include <cmath>

#include "camanim/anim/key_sampler.hpp"

using namespace camanim;

TEST_CASE("key sampler: STEP holds the last key at or before t, and the ends outside", "[unit]") {
  GltfSampler sampler;
  sampler.interpolation = GltfInterpolation::step;
  sampler.components = 1;
  sampler.times = {0.0, 1.0, 2.0};
  sampler.values = {10.0, 20.0, 30.0};
  CHECK(evaluate_sampler(sampler, -1.0, false)[0] == 10.0);
  CHECK(evaluate_sampler(sampler, 0.999, false)[0] == 10.0);
  CHECK(evaluate_sampler(sampler, 1.0, false)[0] == 20.0);  // a key's own time takes that key
  CHECK(evaluate_sampler(sampler, 1.5, false)[0] == 20.0);
  CHECK(evaluate_sampler(sampler, 5.0, false)[0] == 30.0);
}

TEST_CASE("key sampler: CUBICSPLINE is the spec's Hermite with tangents scaled by the key interval", "[unit]") {
  GltfSampler sampler;
  sampler.interpolation = GltfInterpolation::cubic_spline;
  sampler.components = 1;
  sampler.times = {0.0, 2.0};  // h = 2
  // Per key: in-tangent a, value v, out-tangent b.
  sampler.values = {7.0, 1.0, 0.5, -1.0, 3.0, 9.0};
  // s = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875;
  // v = 0.84375 * 1 + 0.140625 * 2 * 0.5 + 0.15625 * 3 + (-0.046875) * 2 * (-1) = 1.546875.
  CHECK(evaluate_sampler(sampler, 0.5, false)[0] == Approx(1.546875).epsilon(1e-12));
  // s = 0.5: 0.5 * 1 + 0.125 * 2 * 0.5 + 0.5 * 3 + (-0.125) * 2 * (-1) = 2.375.
  CHECK(evaluate_sampler(sampler, 1.0, false)[0] == Approx(2.375).epsilon(1e-12));
  // The keys themselves, and the first key's in-tangent / last key's out-tangent never used.
  CHECK(evaluate_sampler(sampler, 0.0, false)[0] == 1.0);
  CHECK(evaluate_sampler(sampler, 2.0, false)[0] == 3.0);
  CHECK(evaluate_sampler(sampler, 3.0, false)[0] == 3.0);
}

TEST_CASE("key sampler: LINEAR rotations slerp along the short arc", "[unit]") {
  GltfSampler sampler;
  sampler.interpolation = GltfInterpolation::linear;
  sampler.components = 4;
  sampler.times = {0.0, 1.0};
  const double half = 0.25 * 3.14159265358979323846;  // 90 degrees about +Y
  // The second key on the far hemisphere: the same rotation, so the short arc is still 90 degrees.
  sampler.values = {0.0, 0.0, 0.0, 1.0, 0.0, -std::sin(half), 0.0, -std::cos(half)};
  const std::vector<double> q = evaluate_sampler(sampler, 0.25, true);
  const double angle = 2.0 * std::atan2(std::abs(q[1]), std::abs(q[3]));
  CHECK(angle == Approx(0.25 * 0.5 * 3.14159265358979323846).epsilon(1e-9));  // 22.5 degrees, not the long way
  CHECK(std::hypot(std::hypot(q[0], q[1]), std::hypot(q[2], q[3])) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("key sampler: interpolation names, and the checks both glTF readers share", "[unit]") {
  CHECK(interpolation_from_name("") == GltfInterpolation::linear);
  CHECK(interpolation_from_name("STEP") == GltfInterpolation::step);
  CHECK(interpolation_from_name("CUBICSPLINE") == GltfInterpolation::cubic_spline);
  CHECK_FALSE(interpolation_from_name("linear").has_value());  // the spec's names are upper case

  GltfSampler sampler;
  sampler.components = 3;
  CHECK(sampler_problem(sampler)->text == "has no key times");
  sampler.times = {0.0, 1.0};
  sampler.values = {0, 0, 0, 1, 1, 1};
  CHECK_FALSE(sampler_problem(sampler).has_value());
  sampler.interpolation = GltfInterpolation::cubic_spline;  // needs in-tangent, value and out-tangent per key
  const auto short_output = sampler_problem(sampler);
  REQUIRE(short_output.has_value());
  CHECK(short_output->field == "output");
  CHECK(short_output->text == "holds 2 elements for 2 key times");
  sampler.interpolation = GltfInterpolation::linear;
  sampler.times = {1.0, 1.0};
  const auto repeated = sampler_problem(sampler);
  REQUIRE(repeated.has_value());
  CHECK(repeated->field == "input");
  CHECK(repeated->text == "key times must increase strictly and be finite (key 1)");
  sampler.times = {0.0, 1.0};
  sampler.values[4] = std::nan("");
  CHECK(sampler_problem(sampler)->text == "has a value that is not finite");
}

TEST_CASE("key sampler: a node's T * R * S matrix scales first, then rotates, then translates", "[unit]") {
  const glm::dquat quarter_turn_about_y = glm::angleAxis(std::acos(-1.0) / 2.0, glm::dvec3(0, 1, 0));
  const glm::dmat4 m = trs_matrix({1, 2, 3}, quarter_turn_about_y, {2, 1, 1});
  const glm::dvec4 moved = m * glm::dvec4(1, 0, 0, 1);  // scaled to (2,0,0), turned to (0,0,-2), then moved
  CHECK(moved.x == Approx(1.0).margin(1e-12));
  CHECK(moved.y == Approx(2.0));
  CHECK(moved.z == Approx(1.0));
  CHECK(moved.w == 1.0);
}
