// Shared helpers for the animation tests: seeded random values and tolerances.
#pragma once

#include <random>

#include <glm/glm.hpp>

#include "camanim/anim/quat_math.hpp"

namespace camanim::testing {

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double uniform(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  glm::dvec3 vec3(double extent = 10.0) { return {uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent)}; }
  // Uniformly distributed unit quaternion (Shoemake's method).
  Quat rotation() {
    const double u1 = uniform(), u2 = uniform(0, 6.283185307179586), u3 = uniform(0, 6.283185307179586);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return glm::normalize(quat_from_xyzw(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)));
  }
  // A rotation within max_angle radians of `from`.
  Quat near(const Quat& from, double max_angle) {
    const glm::dvec3 axis = glm::normalize(vec3(1.0) + glm::dvec3(1e-9));
    return glm::normalize(glm::angleAxis(uniform(0.0, max_angle), axis) * from);
  }

 private:
  std::mt19937_64 engine_;
};

inline double distance(const glm::dvec3& a, const glm::dvec3& b) { return glm::length(a - b); }

}  // namespace camanim::testing
