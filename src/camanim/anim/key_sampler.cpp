#include "camanim/anim/key_sampler.hpp"

#include <algorithm>

#include "camanim/anim/quat_math.hpp"

namespace camanim {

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
