#include "camanim/denoise/nfor_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace camanim::denoise {

namespace {

constexpr int kDims = 10;  // 1, normal (3), albedo (3), depth, screen x, y
// Ridge on the non-constant terms, relative to the sum of weights: keeps the fit
// solvable in flat windows (constant features) at no visible bias.
constexpr double kRidge = 1e-3;

struct Normal {
  std::array<std::array<float, kDims>, kDims> matrix{};  // upper triangle used
  std::array<std::array<float, 3>, kDims> right{};
};

// Solves the ridge-regularised normal equations by Cholesky; the constant term
// of the fit, or the weighted mean when the system is singular.
glm::vec3 solve_constant_term(const Normal& system) {
  std::array<std::array<double, kDims>, kDims> l{};
  const double ridge = kRidge * static_cast<double>(system.matrix[0][0]) + 1e-12;
  for (int i = 0; i < kDims; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = static_cast<double>(system.matrix[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]);
      if (i == j && i > 0) sum += ridge;
      for (int k = 0; k < j; ++k) sum -= l[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] * l[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
      if (i == j) {
        if (!(sum > 0.0)) {
          const float total = system.matrix[0][0];
          return total > 0.0f ? glm::vec3(system.right[0][0], system.right[0][1], system.right[0][2]) / total : glm::vec3(0.0f);
        }
        l[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] = std::sqrt(sum);
      } else {
        l[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = sum / l[static_cast<std::size_t>(j)][static_cast<std::size_t>(j)];
      }
    }
  glm::vec3 result(0.0f);
  for (int c = 0; c < 3; ++c) {
    std::array<double, kDims> z{};
    for (int i = 0; i < kDims; ++i) {  // L z = b
      double sum = static_cast<double>(system.right[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)]);
      for (int k = 0; k < i; ++k) sum -= l[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] * z[static_cast<std::size_t>(k)];
      z[static_cast<std::size_t>(i)] = sum / l[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)];
    }
    std::array<double, kDims> beta{};
    for (int i = kDims - 1; i >= 0; --i) {  // L^T beta = z
      double sum = z[static_cast<std::size_t>(i)];
      for (int k = i + 1; k < kDims; ++k) sum -= l[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] * beta[static_cast<std::size_t>(k)];
      beta[static_cast<std::size_t>(i)] = sum / l[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)];
    }
    result[c] = static_cast<float>(beta[0]);
  }
  return result;
}

// The fit at (x, y) of `target` with non-local-means weights from `guide`.
glm::vec3 fit_pixel(const FeatureFrame& frame, const std::vector<glm::vec3>& target, const std::vector<glm::vec3>& guide,
                    const std::vector<float>& variance, int x, int y, const NforSettings& settings) {
  const int width = frame.width, height = frame.height;
  const int r = settings.radius, f = settings.patch_radius;
  const auto p = static_cast<std::size_t>(y * width + x);
  const bool surface = frame.surface(p);
  const float k2 = settings.bandwidth * settings.bandwidth;
  const float patch_terms = 3.0f * static_cast<float>((2 * f + 1) * (2 * f + 1));
  const float inverse_span = 1.0f / static_cast<float>(r + 1);
  Normal system;
  for (int qy = std::max(0, y - r); qy <= std::min(height - 1, y + r); ++qy)
    for (int qx = std::max(0, x - r); qx <= std::min(width - 1, x + r); ++qx) {
      const auto q = static_cast<std::size_t>(qy * width + qx);
      if (frame.surface(q) != surface) continue;
      float weight = 1.0f;
      if (q != p) {
        float distance = 0.0f;
        for (int oy = -f; oy <= f; ++oy)
          for (int ox = -f; ox <= f; ++ox) {
            const auto pp = static_cast<std::size_t>(std::clamp(y + oy, 0, height - 1) * width + std::clamp(x + ox, 0, width - 1));
            const auto qq = static_cast<std::size_t>(std::clamp(qy + oy, 0, height - 1) * width + std::clamp(qx + ox, 0, width - 1));
            const glm::vec3 d = guide[pp] - guide[qq];
            const float vp = variance[pp], vq = variance[qq];
            distance += (glm::dot(d, d) - 3.0f * (vp + std::min(vp, vq))) / (1e-10f + k2 * (vp + vq));
          }
        weight = std::exp(-std::max(0.0f, distance / patch_terms));
        if (weight < 1e-4f) continue;
      }
      std::array<float, kDims> features{};
      features[0] = 1.0f;
      if (surface) {
        const glm::vec3 dn = frame.normal[q] - frame.normal[p], da = frame.albedo[q] - frame.albedo[p];
        for (int c = 0; c < 3; ++c) {
          features[static_cast<std::size_t>(1 + c)] = dn[c];
          features[static_cast<std::size_t>(4 + c)] = da[c];
        }
        features[7] = std::clamp((frame.depth[q] - frame.depth[p]) / frame.depth[p], -1.0f, 1.0f);
      }
      features[8] = static_cast<float>(qx - x) * inverse_span;
      features[9] = static_cast<float>(qy - y) * inverse_span;
      const glm::vec3 value = target[q];
      for (std::size_t i = 0; i < kDims; ++i) {
        const float wi = weight * features[i];
        for (std::size_t j = i; j < kDims; ++j) system.matrix[i][j] += wi * features[j];
        for (int c = 0; c < 3; ++c) system.right[i][static_cast<std::size_t>(c)] += wi * value[c];
      }
    }
  const glm::vec3 fit = solve_constant_term(system);
  const bool finite = std::isfinite(fit.x) && std::isfinite(fit.y) && std::isfinite(fit.z);
  return finite ? glm::max(fit, glm::vec3(0.0f)) : target[p];
}

}  // namespace

std::vector<glm::vec3> filter_nfor(const FeatureFrame& frame, const HalfSignal& signal, const NforSettings& settings) {
  std::vector<glm::vec3> result(frame.pixels());
  tbb::parallel_for(tbb::blocked_range<int>(0, frame.height, 2), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < frame.width; ++x) {
        const glm::vec3 a = fit_pixel(frame, signal.a, signal.b, signal.variance, x, y, settings);
        const glm::vec3 b = fit_pixel(frame, signal.b, signal.a, signal.variance, x, y, settings);
        result[static_cast<std::size_t>(y * frame.width + x)] = 0.5f * (a + b);
      }
  });
  return result;
}

}  // namespace camanim::denoise
