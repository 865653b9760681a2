#include "camanim/anim/key_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/anim/quat_math.hpp"
#include "camanim/base/text.hpp"

namespace camanim {

std::optional<GltfInterpolation> interpolation_from_name(std::string_view name) {
  if (name.empty() || name == "LINEAR") return GltfInterpolation::linear;
  if (name == "STEP") return GltfInterpolation::step;
  if (name == "CUBICSPLINE") return GltfInterpolation::cubic_spline;
  return std::nullopt;
}

std::optional<SamplerProblem> sampler_problem(const GltfSampler& sampler) {
  const std::size_t keys = sampler.times.size();
  if (keys == 0) return SamplerProblem{"input", "has no key times"};
  const std::size_t components = static_cast<std::size_t>(sampler.components);
  const std::size_t per_key = sampler.interpolation == GltfInterpolation::cubic_spline ? 3 : 1;
  if (sampler.values.size() != keys * per_key * components)
    return SamplerProblem{"output", "holds " + std::to_string(sampler.values.size() / components) + " elements for " +
                                        count_of(keys, "key time")};
  for (std::size_t k = 0; k < keys; ++k)
    if (!std::isfinite(sampler.times[k]) || (k > 0 && !(sampler.times[k] > sampler.times[k - 1])))
      return SamplerProblem{"input", "key times must increase strictly and be finite (key " + std::to_string(k) + ")"};
  for (double v : sampler.values)
    if (!std::isfinite(v)) return SamplerProblem{"output", "has a value that is not finite"};
  return std::nullopt;
}

glm::dmat4 trs_matrix(const glm::dvec3& translation, const glm::dquat& rotation, const glm::dvec3& scale) {
  glm::dmat4 matrix = glm::mat4_cast(rotation);
  for (int c = 0; c < 3; ++c) matrix[c] *= scale[c];
  matrix[3] = glm::dvec4(translation, 1.0);
  return matrix;
}

std::vector<double> evaluate_sampler(const GltfSampler& sampler, double t, bool rotation) {
  const int n = sampler.components;
  const std::size_t keys = sampler.times.size();
  const bool cubic = sampler.interpolation == GltfInterpolation::cubic_spline;
  // The value of key k (the middle of the in-tangent, value, out-tangent triple for cubic splines).
  auto value = [&](std::size_t k) { return &sampler.values[(cubic ? 3 * k + 1 : k) * n]; };
  auto output = [&](const double* v) { return std::vector<double>(v, v + n); };
  if (keys == 1 || t <= sampler.times.front()) return output(value(0));
  if (t >= sampler.times.back()) return output(value(keys - 1));
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(sampler.times.begin(), sampler.times.end(), t) - sampler.times.begin()) - 1;
  const double h = sampler.times[k + 1] - sampler.times[k];
  const double s = (t - sampler.times[k]) / h;
  std::vector<double> result(n);
  switch (sampler.interpolation) {
    case GltfInterpolation::step: return output(value(k));
    case GltfInterpolation::linear:
      if (rotation) {
        const double* a = value(k);
        const double* b = value(k + 1);
        const Quat q = quat_lerp(quat_from_xyzw(a[0], a[1], a[2], a[3]), quat_from_xyzw(b[0], b[1], b[2], b[3]), s);
        const auto xyzw = quat_to_xyzw(q);
        return {xyzw[0], xyzw[1], xyzw[2], xyzw[3]};
      }
      for (int c = 0; c < n; ++c) result[c] = (1.0 - s) * value(k)[c] + s * value(k + 1)[c];
      return result;
    case GltfInterpolation::cubic_spline: {
      const double s2 = s * s, s3 = s2 * s;
      const double* out_tangent = &sampler.values[(3 * k + 2) * n];
      const double* in_tangent = &sampler.values[(3 * (k + 1)) * n];
      for (int c = 0; c < n; ++c)
        result[c] = (2 * s3 - 3 * s2 + 1) * value(k)[c] + (s3 - 2 * s2 + s) * h * out_tangent[c] +
                    (-2 * s3 + 3 * s2) * value(k + 1)[c] + (s3 - s2) * h * in_tangent[c];
      return result;
    }
  }
  return result;
}

}  // namespace camanim
