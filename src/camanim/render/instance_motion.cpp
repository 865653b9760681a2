#include "camanim/render/instance_motion.hpp"

#include <algorithm>
#include <cmath>

namespace camanim::render {

TransformStep decompose_transform(const glm::dmat4& world_from_object) {
  const glm::dvec3 c0(world_from_object[0]), c1(world_from_object[1]), c2(world_from_object[2]);
  // Gram-Schmidt: columns c = R s, with s the upper-triangular factor.
  constexpr double kTiny = 1e-30;
  const double s00 = glm::length(c0);
  const glm::dvec3 r0 = s00 > kTiny ? c0 / s00 : glm::dvec3(1, 0, 0);
  const double s01 = glm::dot(r0, c1);
  glm::dvec3 u1 = c1 - s01 * r0;
  double s11 = glm::length(u1);
  glm::dvec3 r1 = s11 > kTiny ? u1 / s11 : glm::normalize(glm::cross(r0, std::abs(r0.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const double s02 = glm::dot(r0, c2), s12 = glm::dot(r1, c2);
  const glm::dvec3 u2 = c2 - s02 * r0 - s12 * r1;
  glm::dvec3 r2 = glm::cross(r0, r1);  // a rotation: right-handed whatever the input
  const double s22 = glm::dot(r2, u2);  // negative for a mirroring transform
  TransformStep step;
  step.translation = glm::vec3(glm::dvec3(world_from_object[3]));
  step.rotation = glm::quat(glm::normalize(glm::quat_cast(glm::dmat3(r0, r1, r2))));
  glm::dmat3 s(0.0);
  s[0][0] = s00;
  s[1][0] = s01;
  s[1][1] = s11;
  s[2][0] = s02;
  s[2][1] = s12;
  s[2][2] = s22;
  step.scale_shear = glm::mat3(s);
  return step;
}

glm::mat4 compose_transform(const TransformStep& step) {
  const glm::mat3 linear = glm::mat3_cast(step.rotation) * step.scale_shear;
  glm::mat4 m(linear);
  m[3] = glm::vec4(step.translation, 1.0f);
  return m;
}

TransformStep interpolate_steps(const std::vector<TransformStep>& steps, float time) {
  if (steps.size() == 1) return steps.front();
  const float scaled = std::clamp(time, 0.0f, 1.0f) * static_cast<float>(steps.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(scaled), steps.size() - 2);
  const float f = scaled - static_cast<float>(k);
  const TransformStep& a = steps[k];
  const TransformStep& b = steps[k + 1];
  TransformStep out;
  out.translation = (1.0f - f) * a.translation + f * b.translation;
  out.scale_shear = (1.0f - f) * a.scale_shear + f * b.scale_shear;
  out.rotation = glm::normalize(glm::slerp(a.rotation, b.rotation, f));
  return out;
}

std::vector<TransformStep> instance_time_steps(const std::function<glm::dmat4(double)>& exact, bool instant,
                                               const glm::vec3& lower, const glm::vec3& upper) {
  if (instant) return {decompose_transform(exact(0.0))};
  std::vector<glm::vec3> corners;
  for (int c = 0; c < 8; ++c)
    corners.emplace_back(c & 1 ? upper.x : lower.x, c & 2 ? upper.y : lower.y, c & 4 ? upper.z : lower.z);
  // The midpoints tested at one level are the new steps of the next ((k + 0.5) / n is
  // exactly (2k + 1) / 2n), so each time is evaluated once.
  std::vector<TransformStep> exact_steps{decompose_transform(exact(0.0)), decompose_transform(exact(1.0))};
  std::vector<TransformStep> steps, midpoints;
  for (int intervals = 1;; intervals *= 2) {
    steps = exact_steps;
    // Neighbouring steps on one hemisphere: slerp then takes the short arc, in Embree as here.
    for (std::size_t k = 1; k < steps.size(); ++k)
      if (glm::dot(steps[k - 1].rotation, steps[k].rotation) < 0.0f) steps[k].rotation = -steps[k].rotation;
    if (2 * intervals + 1 > kMaxInstanceTimeSteps) return steps;
    double error = 0.0, size = 0.0;
    midpoints.clear();
    for (int k = 0; k < intervals; ++k) {
      const double w = (k + 0.5) / intervals;
      const glm::dmat4 truth = exact(w);
      midpoints.push_back(decompose_transform(truth));
      const glm::dmat4 approximation(compose_transform(interpolate_steps(steps, static_cast<float>(w))));
      const glm::dvec3 a(truth * glm::dvec4(glm::dvec3(lower), 1.0)), b(truth * glm::dvec4(glm::dvec3(upper), 1.0));
      size = std::max(size, glm::length(b - a));
      for (const glm::vec3& corner : corners) {
        const glm::dvec4 p(glm::dvec3(corner), 1.0);
        error = std::max(error, glm::length(glm::dvec3(truth * p) - glm::dvec3(approximation * p)));
      }
    }
    if (!(error > kMaxInstanceMotionError * size)) return steps;
    std::vector<TransformStep> refined;
    refined.reserve(exact_steps.size() + midpoints.size());
    for (std::size_t k = 0; k < midpoints.size(); ++k) {
      refined.push_back(exact_steps[k]);
      refined.push_back(midpoints[k]);
    }
    refined.push_back(exact_steps.back());
    exact_steps = std::move(refined);
  }
}

}  // namespace camanim::render
