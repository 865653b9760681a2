#include "camanim/denoise/nfor_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace camanim::denoise {

namespace {

constexpr int kDims = 10;  // 1, normal (3), albedo (3), depth, screen x, y
constexpr int kTriangle = kDims * (kDims + 1) / 2;
constexpr int kMaxCandidates = 2;
// Ridge on the non-constant terms, relative to the sum of weights: keeps the fit
// solvable in flat windows (constant features) at no visible bias.
constexpr double kRidge = 1e-3;
// exp(-9.2) < 1e-4: taps beyond this distance are left out.
constexpr float kMaxDistance = 9.2f;
// The second pass's guide variance is at least this fraction of a half's
// (chosen by measured error, docs/denoise.md: 0.00823 without, 0.00748 at 0.05,
// 0.00759 at 0.2).
constexpr float kGuideVarianceFloor = 0.05f;

using Features = std::array<float, kDims>;

// The weighted normal equations X^T W X beta = X^T W y of one fit; the matrix
// as its packed upper triangle, row by row.
struct NormalEquations {
  std::array<float, kTriangle> matrix{};
  std::array<glm::vec3, kDims> right{};

  void add(const Features& x, float weight, const glm::vec3& value) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < kDims; ++i) {
      const float wi = weight * x[i];
      for (std::size_t j = i; j < kDims; ++j) matrix[k++] += wi * x[j];
      right[i] += wi * value;
    }
  }
};

// Solves the ridge-regularised normal equations by a fixed-size Cholesky
// factorisation in double; the constant term of the fit, or the weighted mean
// when the system is singular.
glm::vec3 solve_constant_term(const NormalEquations& system) {
  std::array<std::array<double, kDims>, kDims> a{}, l{};
  for (std::size_t i = 0, k = 0; i < kDims; ++i)
    for (std::size_t j = i; j < kDims; ++j, ++k) a[i][j] = a[j][i] = static_cast<double>(system.matrix[k]);
  const double total = a[0][0];
  const double ridge = kRidge * total + 1e-12;
  for (std::size_t i = 1; i < kDims; ++i) a[i][i] += ridge;
  for (std::size_t i = 0; i < kDims; ++i)
    for (std::size_t j = 0; j <= i; ++j) {
      double sum = a[i][j];
      for (std::size_t k = 0; k < j; ++k) sum -= l[i][k] * l[j][k];
      if (i == j) {
        if (!(sum > 0.0)) return total > 0.0 ? system.right[0] / static_cast<float>(total) : glm::vec3(0.0f);
        l[i][i] = std::sqrt(sum);
      } else {
        l[i][j] = sum / l[j][j];
      }
    }
  glm::dvec3 z[kDims];
  for (std::size_t i = 0; i < kDims; ++i) {  // L z = b
    glm::dvec3 sum(system.right[i]);
    for (std::size_t k = 0; k < i; ++k) sum -= l[i][k] * z[k];
    z[i] = sum / l[i][i];
  }
  glm::dvec3 beta[kDims];
  for (std::size_t i = kDims; i-- > 0;) {  // L^T beta = z
    glm::dvec3 sum = z[i];
    for (std::size_t k = i + 1; k < kDims; ++k) sum -= l[k][i] * beta[k];
    beta[i] = sum / l[i][i];
  }
  return glm::vec3(beta[0]);
}

// What steers the weights of one fit: a colour per pixel and the variance of its luminance.
struct Guide {
  const std::vector<glm::vec3>* value;
  const std::vector<float>* variance;
};

// The candidates' 1 / k^2: the distance at bandwidth k is the one at k = 1 over k^2.
struct Candidates {
  int count = 1;
  std::array<float, kMaxCandidates> inverse_k2{};
  float smallest_inverse_k2 = 0.0f;  // of the widest candidate
};

Candidates candidates_of(const NforSettings& settings) {
  Candidates result;
  result.inverse_k2[0] = 1.0f / (settings.bandwidth * settings.bandwidth);
  if (settings.wide_bandwidth > 0.0f) {
    result.inverse_k2[1] = 1.0f / (settings.wide_bandwidth * settings.wide_bandwidth);
    result.count = 2;
  }
  result.smallest_inverse_k2 = *std::min_element(result.inverse_k2.begin(), result.inverse_k2.begin() + result.count);
  return result;
}

// d2(p, q) at k = 1 (the header's formula).
float patch_distance(const FeatureFrame& frame, const Guide& guide, int x, int y, int qx, int qy, int f) {
  const int width = frame.width, height = frame.height;
  const std::vector<glm::vec3>& u = *guide.value;
  const std::vector<float>& v = *guide.variance;
  float distance = 0.0f;
  for (int oy = -f; oy <= f; ++oy) {
    const int py = std::clamp(y + oy, 0, height - 1) * width, ty = std::clamp(qy + oy, 0, height - 1) * width;
    for (int ox = -f; ox <= f; ++ox) {
      const auto pp = static_cast<std::size_t>(py + std::clamp(x + ox, 0, width - 1));
      const auto qq = static_cast<std::size_t>(ty + std::clamp(qx + ox, 0, width - 1));
      const glm::vec3 d = u[pp] - u[qq];
      const float vp = v[pp], vq = v[qq];
      distance += (glm::dot(d, d) - 3.0f * (vp + std::min(vp, vq))) / (1e-10f + vp + vq);
    }
  }
  return distance / (3.0f * static_cast<float>((2 * f + 1) * (2 * f + 1)));
}

// Per candidate, the fits of the two halves at one pixel.
struct PixelFits {
  std::array<glm::vec3, kMaxCandidates> a{}, b{};
};

// The fits at (x, y) of both halves of `signal`, half a weighted by guides[0] and
// half b by guides[1] (the same guide when `shared`), for every candidate bandwidth.
PixelFits fit_pixel(const FeatureFrame& frame, const HalfSignal& signal, const std::array<Guide, 2>& guides, bool shared,
                    const Candidates& candidates, int x, int y, const NforSettings& settings) {
  const int width = frame.width, height = frame.height;
  const int r = settings.radius, f = settings.patch_radius;
  const auto p = static_cast<std::size_t>(y * width + x);
  const bool surface = frame.surface(p);
  const float inverse_span = 1.0f / static_cast<float>(r + 1);
  std::array<std::array<NormalEquations, kMaxCandidates>, 2> systems;
  const std::array<const std::vector<glm::vec3>*, 2> targets{&signal.a, &signal.b};
  const int stride = std::max(1, settings.stride), dense = settings.dense_radius;
  const auto sparse_weight = static_cast<float>(stride * stride);
  for (int qy = std::max(0, y - r); qy <= std::min(height - 1, y + r); ++qy)
    for (int qx = std::max(0, x - r); qx <= std::min(width - 1, x + r); ++qx) {
      const int dx = qx - x, dy = qy - y;
      // Beyond the dense core only every stride-th row and column, each tap
      // standing for stride^2 pixels.
      const bool outer = std::max(std::abs(dx), std::abs(dy)) > dense;
      if (outer && (dx % stride != 0 || dy % stride != 0)) continue;
      const auto q = static_cast<std::size_t>(qy * width + qx);
      if (frame.surface(q) != surface) continue;
      std::array<float, 2> distance{0.0f, 0.0f};
      if (q != p) {
        distance[0] = patch_distance(frame, guides[0], x, y, qx, qy, f);
        distance[1] = shared ? distance[0] : patch_distance(frame, guides[1], x, y, qx, qy, f);
        if (std::min(distance[0], distance[1]) * candidates.smallest_inverse_k2 > kMaxDistance) continue;
      }
      Features features{};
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
      for (std::size_t half = 0; half < 2; ++half)
        for (std::size_t c = 0; c < static_cast<std::size_t>(candidates.count); ++c) {
          const float scaled = std::max(0.0f, distance[half] * candidates.inverse_k2[c]);
          if (scaled > kMaxDistance) continue;
          systems[half][c].add(features, std::exp(-scaled) * (outer ? sparse_weight : 1.0f), (*targets[half])[q]);
        }
    }
  PixelFits fits;
  for (std::size_t c = 0; c < static_cast<std::size_t>(candidates.count); ++c) {
    const auto solve = [&](const NormalEquations& system, const glm::vec3& fallback) {
      const glm::vec3 fit = solve_constant_term(system);
      const bool finite = std::isfinite(fit.x) && std::isfinite(fit.y) && std::isfinite(fit.z);
      return finite ? glm::max(fit, glm::vec3(0.0f)) : fallback;
    };
    fits.a[c] = solve(systems[0][c], signal.a[p]);
    fits.b[c] = solve(systems[1][c], signal.b[p]);
  }
  return fits;
}

// The mean of `values` over the pixels of the same kind (surface or not) in each
// pixel's (2s+1)^2 neighbourhood.
std::vector<float> box_same_kind(const FeatureFrame& frame, const std::vector<float>& values, int s) {
  std::vector<float> result(values.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, frame.height, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < frame.width; ++x) {
        const auto p = static_cast<std::size_t>(y * frame.width + x);
        float sum = 0.0f;
        int count = 0;
        for (int qy = std::max(0, y - s); qy <= std::min(frame.height - 1, y + s); ++qy)
          for (int qx = std::max(0, x - s); qx <= std::min(frame.width - 1, x + s); ++qx) {
            const auto q = static_cast<std::size_t>(qy * frame.width + qx);
            if (frame.surface(q) != frame.surface(p)) continue;
            sum += values[q];
            ++count;
          }
        result[p] = sum / static_cast<float>(count);
      }
  });
  return result;
}

// One pass: every candidate's fits, then per pixel the candidate with the smaller
// estimated error (the header's estimate). Returns the chosen fits of the two halves.
HalfSignal filter_pass(const FeatureFrame& frame, const HalfSignal& signal, const std::array<Guide, 2>& guides, bool shared,
                       const NforSettings& settings) {
  const Candidates candidates = candidates_of(settings);
  const std::size_t pixels = frame.pixels();
  std::vector<PixelFits> fits(pixels);
  tbb::parallel_for(tbb::blocked_range<int>(0, frame.height, 2), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < frame.width; ++x)
        fits[static_cast<std::size_t>(y * frame.width + x)] = fit_pixel(frame, signal, guides, shared, candidates, x, y, settings);
  });
  std::vector<std::vector<float>> errors;
  for (std::size_t c = 0; c < static_cast<std::size_t>(candidates.count) && candidates.count > 1; ++c) {
    std::vector<float> error(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
      const float la = luminance(fits[p].a[c]), lb = luminance(fits[p].b[c]);
      const float ya = luminance(signal.a[p]), yb = luminance(signal.b[p]);
      const float half_error = 0.5f * ((la - yb) * (la - yb) + (lb - ya) * (lb - ya)) - signal.variance[p];
      const float fit_variance = 0.5f * (la - lb) * (la - lb);
      const float mean = 0.5f * (la + lb);
      error[p] = (half_error - 0.5f * fit_variance) / (mean * mean + 0.01f);
    }
    errors.push_back(box_same_kind(frame, error, settings.selection_radius));
  }
  HalfSignal result;
  result.a.resize(pixels);
  result.b.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < errors.size(); ++c)
      if (errors[c][p] < errors[best][p]) best = c;
    result.a[p] = fits[p].a[best];
    result.b[p] = fits[p].b[best];
  }
  return result;
}

}  // namespace

std::vector<glm::vec3> filter_nfor(const FeatureFrame& frame, const HalfSignal& signal, const NforSettings& settings) {
  // Pass 1: each half weighted by the other.
  const Guide from_a{&signal.a, &signal.variance}, from_b{&signal.b, &signal.variance};
  if (!settings.second_pass) return filter_pass(frame, signal, {from_b, from_a}, false, settings).mean();
  // Before a second pass the first takes only the narrow bandwidth: the choice pays
  // in the last pass (0.00833 against 0.00841 with it in both, at 86% of the cost).
  NforSettings narrow = settings;
  narrow.wide_bandwidth = 0.0f;
  const HalfSignal first = filter_pass(frame, signal, {from_b, from_a}, false, narrow);
  // Pass 2: both halves weighted by the first pass's output; the variance of
  // its luminance is a quarter of the squared difference of the filtered halves.
  const std::vector<glm::vec3> guide = first.mean();
  std::vector<float> raw(frame.pixels());
  for (std::size_t p = 0; p < raw.size(); ++p) {
    const float d = luminance(first.a[p]) - luminance(first.b[p]);
    raw[p] = 0.25f * d * d;
  }
  // The halves' difference misses the bias the two fits share: with no floor the
  // weights reject neighbours whose difference the affine fit explains (gradients).
  for (std::size_t p = 0; p < raw.size(); ++p) raw[p] = std::max(raw[p], kGuideVarianceFloor * signal.variance[p]);
  const std::vector<float> guide_variance = box_same_kind(frame, raw, 1);
  const Guide from_first{&guide, &guide_variance};
  return filter_pass(frame, signal, {from_first, from_first}, true, settings).mean();
}

}  // namespace camanim::denoise
