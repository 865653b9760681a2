#include "camanim/render/sampling.hpp"

#include <algorithm>
#include <vector>

namespace camanim::render {

namespace {

// 4-term Blackman-Harris window over [-radius, radius] (the filter Cycles uses, 1.5 px wide here).
double blackman_harris(double x, double radius) {
  const double t = (x + radius) / (2.0 * radius);  // 0..1
  const double two_pi_t = 2.0 * 3.14159265358979323846 * t;
  return 0.35875 - 0.48829 * std::cos(two_pi_t) + 0.14128 * std::cos(2 * two_pi_t) -
         0.01168 * std::cos(3 * two_pi_t);
}

}  // namespace

FilterSampler::FilterSampler() {
  constexpr int kFine = 4096;
  std::vector<double> cdf(kFine + 1, 0.0);
  for (int i = 0; i < kFine; ++i) {
    const double x = -kRadius + 2.0 * kRadius * (i + 0.5) / kFine;
    cdf[static_cast<std::size_t>(i) + 1] = cdf[static_cast<std::size_t>(i)] + blackman_harris(x, kRadius);
  }
  for (double& value : cdf) value /= cdf.back();
  for (int k = 0; k <= kTableSize; ++k) {
    const double target = static_cast<double>(k) / kTableSize;
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
    const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cdf.begin()));
    const double lo = cdf[index - 1], hi = cdf[std::min(index, cdf.size() - 1)];
    const double fraction = hi > lo ? (target - lo) / (hi - lo) : 0.0;
    const double x = -kRadius + 2.0 * kRadius * (static_cast<double>(index - 1) + fraction) / kFine;
    inverse_cdf_[static_cast<std::size_t>(k)] = static_cast<float>(x);
  }
  inverse_cdf_[0] = -kRadius;
  inverse_cdf_[kTableSize] = kRadius;
}

float FilterSampler::sample(float u) const {
  const float position = u * kTableSize;
  const int index = std::min(kTableSize - 1, static_cast<int>(position));
  const float fraction = position - static_cast<float>(index);
  const auto k = static_cast<std::size_t>(index);
  return inverse_cdf_[k] + fraction * (inverse_cdf_[k + 1] - inverse_cdf_[k]);
}

}  // namespace camanim::render
