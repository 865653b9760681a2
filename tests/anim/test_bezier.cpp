// Properties of Bezier curves that the splines rely on (docs/splines.md): de Casteljau
// equals Bernstein, end derivatives, affine invariance, convex hull, C0/C1 stitching.
#include <catch2/catch.hpp>

#include <array>
#include <vector>

#include "camanim/anim/bezier.hpp"
#include "test_helpers.hpp"

using namespace camanim;
using camanim::testing::Random;
using camanim::testing::distance;

namespace {

std::array<glm::dvec3, 4> random_cubic(Random& random) {
  return {random.vec3(), random.vec3(), random.vec3(), random.vec3()};
}

}  // namespace

TEST_CASE("bezier: Bernstein basis is a partition of unity with 0 <= B_i <= 1 on [0, 1]", "[unit][bezier]") {
  for (int degree = 1; degree <= 7; ++degree) {
    for (int step = 0; step <= 100; ++step) {
      const double u = step / 100.0;
      double sum = 0.0;
      for (int i = 0; i <= degree; ++i) {
        const double b = bernstein(degree, i, u);
        REQUIRE(b >= 0.0);
        REQUIRE(b <= 1.0);
        sum += b;
      }
      REQUIRE(sum == Approx(1.0).margin(1e-14));
    }
  }
}

TEST_CASE("bezier: cubic Bernstein basis is C(3,i) u^i (1-u)^(3-i)", "[unit][bezier]") {
  const double u = 0.3;
  CHECK(bernstein(3, 0, u) == Approx(0.7 * 0.7 * 0.7));
  CHECK(bernstein(3, 1, u) == Approx(3 * 0.3 * 0.7 * 0.7));
  CHECK(bernstein(3, 2, u) == Approx(3 * 0.3 * 0.3 * 0.7));
  CHECK(bernstein(3, 3, u) == Approx(0.3 * 0.3 * 0.3));
  CHECK(binomial(3, 1) == 3.0);
  CHECK(binomial(7, 3) == 35.0);
}

TEST_CASE("bezier: c(0) = p0 and c(1) = p3", "[unit][bezier]") {
  Random random(1);
  for (int trial = 0; trial < 100; ++trial) {
    const auto p = random_cubic(random);
    REQUIRE(de_casteljau(p, 0.0) == p[0]);
    REQUIRE(de_casteljau(p, 1.0) == p[3]);
  }
}

TEST_CASE("bezier: de Casteljau equals the Bernstein form for any degree", "[unit][bezier]") {
  Random random(2);
  for (int degree = 0; degree <= 8; ++degree) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<glm::dvec3> controls;
      for (int i = 0; i <= degree; ++i) controls.push_back(random.vec3());
      const double u = random.uniform();
      const glm::dvec3 casteljau = de_casteljau(std::span<const glm::dvec3>(controls), u);
      const glm::dvec3 bernstein_form = eval_bernstein(std::span<const glm::dvec3>(controls), u);
      REQUIRE(distance(casteljau, bernstein_form) < 1e-12);
    }
  }
}

TEST_CASE("bezier: fixed-size and any-degree de Casteljau agree", "[unit][bezier]") {
  Random random(3);
  const auto p = random_cubic(random);
  for (double u : {0.0, 0.25, 0.5, 0.9, 1.0})
    REQUIRE(distance(de_casteljau(p, u), de_casteljau(std::span<const glm::dvec3>(p), u)) < 1e-14);
}

TEST_CASE("bezier: derivative at the ends is 3 (p1 - p0) and 3 (p3 - p2)", "[unit][bezier]") {
  Random random(4);
  for (int trial = 0; trial < 50; ++trial) {
    const auto p = random_cubic(random);
    REQUIRE(distance(bezier_derivative(p, 0.0), 3.0 * (p[1] - p[0])) < 1e-12);
    REQUIRE(distance(bezier_derivative(p, 1.0), 3.0 * (p[3] - p[2])) < 1e-12);
  }
}

TEST_CASE("bezier: derivative matches a central finite difference", "[unit][bezier]") {
  Random random(5);
  for (int trial = 0; trial < 50; ++trial) {
    const auto p = random_cubic(random);
    const double u = random.uniform(0.01, 0.99);
    const double h = 1e-5;
    const glm::dvec3 numeric = (de_casteljau(p, u + h) - de_casteljau(p, u - h)) / (2 * h);
    REQUIRE(distance(bezier_derivative(p, u), numeric) < 1e-6);
  }
}

TEST_CASE("bezier: scalar derivative follows the Bernstein form differentiated term by term", "[unit][bezier]") {
  const std::array<double, 4> p{0.5, -1.0, 2.0, 0.25};
  for (double u : {0.1, 0.4, 0.8}) {
    // d/du sum p_i C(3,i) [i u^(i-1) (1-u)^(3-i) - (3-i) u^i (1-u)^(2-i)]
    double expected = 0.0;
    for (int i = 0; i <= 3; ++i) {
      const double left = i > 0 ? i * std::pow(u, i - 1) * std::pow(1 - u, 3 - i) : 0.0;
      const double right = i < 3 ? (3 - i) * std::pow(u, i) * std::pow(1 - u, 2 - i) : 0.0;
      expected += p[static_cast<std::size_t>(i)] * binomial(3, i) * (left - right);
    }
    REQUIRE(bezier_derivative(p, u) == Approx(expected).epsilon(1e-12));
  }
}

TEST_CASE("bezier: controls above t = 0, 1/3, 2/3, 1 reproduce t (linear precision)", "[unit][bezier]") {
  const std::array<double, 4> p{0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  for (int step = 0; step <= 20; ++step) {
    const double u = step / 20.0;
    REQUIRE(de_casteljau(p, u) == Approx(u).margin(1e-15));
  }
}

TEST_CASE("bezier: affine maps commute with evaluation (affine invariance)", "[unit][bezier]") {
  Random random(6);
  const glm::dmat3 linear(random.vec3(1), random.vec3(1), random.vec3(1));
  const glm::dvec3 offset = random.vec3();
  for (int trial = 0; trial < 20; ++trial) {
    const auto p = random_cubic(random);
    std::array<glm::dvec3, 4> mapped;
    for (std::size_t i = 0; i < 4; ++i) mapped[i] = linear * p[i] + offset;
    const double u = random.uniform();
    REQUIRE(distance(de_casteljau(mapped, u), linear * de_casteljau(p, u) + offset) < 1e-11);
  }
}

TEST_CASE("bezier: adding a constant to the controls adds it to the curve", "[unit][bezier]") {
  const std::array<double, 4> p{1.0, 4.0, -2.0, 3.0};
  std::array<double, 4> shifted = p;
  for (double& value : shifted) value += 7.5;
  for (double u : {0.0, 0.2, 0.5, 0.7, 1.0}) REQUIRE(de_casteljau(shifted, u) == Approx(de_casteljau(p, u) + 7.5));
}

TEST_CASE("bezier: the curve lies in the convex hull of its controls", "[unit][bezier]") {
  // A point is in the hull iff no direction separates it: dot(c, d) <= max_i dot(p_i, d).
  Random random(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto p = random_cubic(random);
    for (int k = 0; k < 50; ++k) {
      const glm::dvec3 c = de_casteljau(p, random.uniform());
      const glm::dvec3 direction = random.vec3(1.0);
      double support = -1e300;
      for (const glm::dvec3& control : p) support = std::max(support, glm::dot(control, direction));
      REQUIRE(glm::dot(c, direction) <= support + 1e-12);
    }
  }
}

TEST_CASE("bezier: stitching with l3 = r0 is C0, and 3(l3 - l2) = 3(r1 - r0) is C1", "[unit][bezier]") {
  Random random(8);
  const auto left = random_cubic(random);
  std::array<glm::dvec3, 4> right{left[3], left[3] + (left[3] - left[2]), random.vec3(), random.vec3()};
  REQUIRE(de_casteljau(left, 1.0) == de_casteljau(right, 0.0));
  REQUIRE(distance(bezier_derivative(left, 1.0), bezier_derivative(right, 0.0)) < 1e-12);
  // And breaking the C1 condition is detected.
  right[1] += glm::dvec3(0.1, 0, 0);
  REQUIRE(distance(bezier_derivative(left, 1.0), bezier_derivative(right, 0.0)) > 0.1);
}
