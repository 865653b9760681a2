#include "camanim/denoise/atrous_filter.hpp"

#include <array>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace camanim::denoise {

namespace {

constexpr std::array<float, 5> kB3{1.0f / 16.0f, 4.0f / 16.0f, 6.0f / 16.0f, 4.0f / 16.0f, 1.0f / 16.0f};

// The one-sided depth difference of smaller magnitude, so a silhouette next to p
// does not make p's own surface look steep.
float depth_slope(const FeatureFrame& frame, int x, int y, int dx, int dy) {
  const std::size_t p = static_cast<std::size_t>(y * frame.width + x);
  float best = 0.0f;
  bool found = false;
  for (const int sign : {-1, 1}) {
    const int qx = x + sign * dx, qy = y + sign * dy;
    if (qx < 0 || qy < 0 || qx >= frame.width || qy >= frame.height) continue;
    const std::size_t q = static_cast<std::size_t>(qy * frame.width + qx);
    if (!frame.surface(q)) continue;
    const float slope = static_cast<float>(sign) * (frame.depth[q] - frame.depth[p]);
    if (!found || std::abs(slope) < std::abs(best)) best = slope;
    found = true;
  }
  return best;
}

template <class Body>
void for_rows(int height, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height, 4), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) body(y);
  });
}

}  // namespace

std::vector<glm::vec3> filter_spatial(const FeatureFrame& frame, const SpatialSettings& settings,
                                      std::vector<float>* variance_out) {
  return filter_spatial(frame, frame.irradiance, frame.variance, settings, variance_out);
}

std::vector<glm::vec3> filter_spatial(const FeatureFrame& frame, const std::vector<glm::vec3>& values,
                                      const std::vector<float>& input_variance, const SpatialSettings& settings,
                                      std::vector<float>* variance_out) {
  const int width = frame.width, height = frame.height;
  const std::size_t pixels = frame.pixels();
  std::vector<glm::vec3> colour = values, next_colour(pixels);
  std::vector<float> variance = input_variance, next_variance(pixels);
  std::vector<glm::vec2> gradient(pixels, glm::vec2(0.0f));
  for_rows(height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y * width + x);
      if (frame.surface(p)) gradient[p] = {depth_slope(frame, x, y, 1, 0), depth_slope(frame, x, y, 0, 1)};
    }
  });
  std::vector<float> blurred_variance(pixels);

  for (int iteration = 0; iteration < settings.iterations; ++iteration) {
    const int step = 1 << iteration;
    // The luminance weight reads a 3x3 Gaussian of the variance: one pixel's
    // estimate from a few samples is itself too noisy to steer by (SVGF, sec. 4.4).
    for_rows(height, [&](int y) {
      for (int x = 0; x < width; ++x) {
        float sum = 0.0f, weights = 0.0f;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int qx = x + dx, qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= width || qy >= height) continue;
            const float w = (dx == 0 ? 2.0f : 1.0f) * (dy == 0 ? 2.0f : 1.0f);
            sum += w * variance[static_cast<std::size_t>(qy * width + qx)];
            weights += w;
          }
        blurred_variance[static_cast<std::size_t>(y * width + x)] = sum / weights;
      }
    });
    for_rows(height, [&](int y) {
      for (int x = 0; x < width; ++x) {
        const std::size_t p = static_cast<std::size_t>(y * width + x);
        const bool surface = frame.surface(p);
        const float luminance_p = luminance(colour[p]);
        const float luminance_scale = settings.sigma_luminance * std::sqrt(blurred_variance[p]) + 1e-6f;
        glm::vec3 sum(0.0f);
        float weights = 0.0f, variance_sum = 0.0f;
        for (int j = -2; j <= 2; ++j)
          for (int i = -2; i <= 2; ++i) {
            const int qx = x + i * step, qy = y + j * step;
            if (qx < 0 || qy < 0 || qx >= width || qy >= height) continue;
            const std::size_t q = static_cast<std::size_t>(qy * width + qx);
            if (frame.surface(q) != surface) continue;
            float w = kB3[static_cast<std::size_t>(i + 2)] * kB3[static_cast<std::size_t>(j + 2)];
            if (q != p) {
              float exponent = std::abs(luminance_p - luminance(colour[q])) / luminance_scale;
              if (surface) {
                const float offset = static_cast<float>(step) * std::sqrt(static_cast<float>(i * i + j * j));
                const float expected = std::abs(gradient[p].x * static_cast<float>(i * step) +
                                                gradient[p].y * static_cast<float>(j * step));
                exponent += std::abs(frame.depth[p] - frame.depth[q]) /
                            (settings.sigma_depth * expected + 1e-3f * frame.depth[p] * offset);
                exponent += factor_difference(frame.factor[p], frame.factor[q]) / settings.sigma_albedo;
                // max(0, n_p . n_q)^sigma_normal, folded into the one exp().
                const float facing = glm::dot(frame.normal[p], frame.normal[q]);
                if (!(facing > 0.0f)) continue;
                exponent -= settings.sigma_normal * std::log(facing);
              }
              w *= std::exp(-exponent);
            }
            sum += w * colour[q];
            weights += w;
            variance_sum += w * w * variance[q];
          }
        // The centre tap always has weight h0^2 > 0.
        next_colour[p] = sum / weights;
        next_variance[p] = variance_sum / (weights * weights);
      }
    });
    colour.swap(next_colour);
    variance.swap(next_variance);
  }
  if (variance_out) *variance_out = std::move(variance);
  return colour;
}

}  // namespace camanim::denoise
