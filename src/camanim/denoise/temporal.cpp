#include "camanim/denoise/temporal.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace camanim::denoise {

namespace {

glm::dvec3 world_point(const FeatureFrame& frame, int x, int y) {
  const Ray ray = generate_ray(frame.camera, {x + 0.5, y + 0.5});
  return ray.origin + ray.direction * static_cast<double>(frame.depth[static_cast<std::size_t>(y * frame.width + x)]);
}

}  // namespace

ReprojectionTaps reprojection_taps(const FeatureFrame& target, const FeatureFrame& source, const TemporalSettings& settings) {
  ReprojectionTaps result;
  reprojection_taps(target, source, settings, result);
  return result;
}

void reprojection_taps(const FeatureFrame& target, const FeatureFrame& source, const TemporalSettings& settings,
                       ReprojectionTaps& result) {
  result.taps.resize(target.pixels());
  tbb::parallel_for(tbb::blocked_range<int>(0, target.height, 4), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < target.width; ++x) {
        const std::size_t p = static_cast<std::size_t>(y * target.width + x);
        PixelTaps& out = result.taps[p];
        out = {};
        if (!target.surface(p)) continue;
        const glm::dvec3 point = world_point(target, x, y);
        const glm::dvec3 from_target = glm::normalize(point - target.camera.origin);
        const glm::dvec3 from_source = glm::normalize(point - source.camera.origin);
        out.view_cosine = glm::dot(from_target, from_source);
        const std::optional<Projected> projected = project_point(source.camera, point);
        if (!projected) continue;
        // Pixel centres sit at +0.5: tap (i, j) covers the continuous point (i + 0.5, j + 0.5).
        const double u = projected->pixel.x - 0.5, v = projected->pixel.y - 0.5;
        const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(v));
        const auto fu = static_cast<float>(u - x0), fv = static_cast<float>(v - y0);
        const glm::vec3 normal = target.normal[p];
        const float tolerance = settings.max_plane_distance * target.depth[p];
        for (int tap = 0; tap < 4; ++tap) {
          const int qx = x0 + (tap & 1), qy = y0 + (tap >> 1);
          if (qx < 0 || qy < 0 || qx >= source.width || qy >= source.height) continue;
          const std::size_t q = static_cast<std::size_t>(qy * source.width + qx);
          if (!source.surface(q)) continue;
          const glm::dvec3 tap_point = world_point(source, qx, qy);
          if (std::abs(glm::dot(glm::dvec3(normal), tap_point - point)) > tolerance) continue;
          if (glm::dot(normal, source.normal[q]) < settings.min_normal_cosine) continue;
          if (factor_difference(target.factor[p], source.factor[q]) > settings.max_albedo_difference) continue;
          const float w = ((tap & 1) != 0 ? fu : 1.0f - fu) * ((tap >> 1) != 0 ? fv : 1.0f - fv);
          if (!(w > 0.0f)) continue;
          out.index[out.count] = static_cast<std::uint32_t>(q);
          out.weight[out.count] = w;
          ++out.count;
        }
      }
  });
}

namespace {

// The resampled value of pixel p and its variance (when source_variance is given);
// false where nothing passed the tests or the view turned by more than cos_view allows.
bool resample_pixel(const PixelTaps& pixel, const std::vector<glm::vec3>& source_values,
                    const std::vector<float>* source_variance, double cos_view, glm::vec3& value, float& variance) {
  if (pixel.count == 0 || pixel.view_cosine < cos_view) return false;
  glm::vec3 sum(0.0f);
  float weights = 0.0f, variance_sum = 0.0f;
  for (std::size_t i = 0; i < pixel.count; ++i) {
    const float w = pixel.weight[i];
    const std::size_t q = pixel.index[i];
    sum += w * source_values[q];
    weights += w;
    if (source_variance) variance_sum += w * w * (*source_variance)[q];
  }
  if (!(weights > 1e-4f)) return false;
  value = sum / weights;
  if (source_variance) variance = variance_sum / (weights * weights);
  return true;
}

double view_cosine_limit(float max_view_angle_degrees) {
  return std::cos(glm::radians(static_cast<double>(max_view_angle_degrees)));
}

}  // namespace

Reprojected resample(const ReprojectionTaps& taps, const std::vector<glm::vec3>& source_values,
                     const std::vector<float>* source_variance, float max_view_angle_degrees) {
  const std::size_t pixels = taps.taps.size();
  Reprojected result;
  result.value.assign(pixels, glm::vec3(0.0f));
  result.valid.assign(pixels, 0);
  if (source_variance) result.variance.assign(pixels, 0.0f);
  const double cos_view = view_cosine_limit(max_view_angle_degrees);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t p = range.begin(); p != range.end(); ++p) {
      float variance = 0.0f;
      if (!resample_pixel(taps.taps[p], source_values, source_variance, cos_view, result.value[p], variance)) continue;
      if (source_variance) result.variance[p] = variance;
      result.valid[p] = 1;
    }
  });
  return result;
}

Reprojected reproject(const FeatureFrame& target, const FeatureFrame& source, const std::vector<glm::vec3>& source_values,
                      const std::vector<float>* source_variance, const TemporalSettings& settings) {
  return resample(reprojection_taps(target, source, settings), source_values, source_variance, settings.max_view_angle_degrees);
}

namespace {

// Mean and variance of the luminance over each surface pixel's 3x3 surface neighbours (itself included).
void neighbourhood_statistics(const FeatureFrame& frame, const std::vector<glm::vec3>& values, std::vector<float>& mean,
                              std::vector<float>& variance) {
  mean.assign(frame.pixels(), 0.0f);
  variance.assign(frame.pixels(), 0.0f);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const auto p = static_cast<std::size_t>(y * frame.width + x);
      if (!frame.surface(p)) continue;
      const LuminanceMoments around = neighbourhood_luminance(frame, values, x, y, true);
      mean[p] = around.mean;
      variance[p] = around.variance;
    }
}

}  // namespace

FeatureFrame accumulate_temporal(const FeatureFrame& centre, const std::vector<const FeatureFrame*>& neighbours,
                                 const TemporalSettings& settings, std::vector<std::uint8_t>* reused) {
  std::vector<Signal> signals;
  for (const FeatureFrame* neighbour : neighbours) signals.push_back({&neighbour->irradiance, &neighbour->variance});
  AccumulatedSignal accumulated = accumulate_signal(centre, {&centre.irradiance, &centre.variance}, neighbours, signals, settings);
  FeatureFrame result = centre;
  result.irradiance = std::move(accumulated.value);
  result.variance = std::move(accumulated.variance);
  if (reused) *reused = std::move(accumulated.reused);
  return result;
}

std::vector<AccumulatedSignal> accumulate_signals(const FeatureFrame& centre, const std::vector<Signal>& centre_signals,
                                                  const std::vector<float>& max_view_angles_degrees,
                                                  const std::vector<const FeatureFrame*>& neighbours,
                                                  const std::vector<std::vector<Signal>>& signals,
                                                  const TemporalSettings& settings) {
  const std::size_t pixels = centre.pixels(), count = centre_signals.size();
  const bool check = settings.consistency_sigma > 0.0f;
  std::vector<std::vector<float>> local_mean(count), local_variance(count);
  std::vector<AccumulatedSignal> results(count);
  std::vector<std::vector<glm::vec3>> sums(count);
  std::vector<std::vector<float>> variance_sums(count);
  for (std::size_t s = 0; s < count; ++s) {
    if (check) neighbourhood_statistics(centre, *centre_signals[s].value, local_mean[s], local_variance[s]);
    sums[s] = *centre_signals[s].value;
    variance_sums[s] = *centre_signals[s].variance;
    results[s].reused.assign(pixels, 0);
  }
  // Neighbours are added in the order given, so the sums never depend on threads;
  // each is reprojected once for all the signals.
  // (Resampled straight into the sums: no per-signal image is allocated.)
  ReprojectionTaps taps;
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    reprojection_taps(centre, *neighbours[i], settings, taps);
    for (std::size_t s = 0; s < count; ++s) {
      const std::vector<glm::vec3>& values = *signals[i][s].value;
      const std::vector<float>* variances = signals[i][s].variance;
      const double cos_view = view_cosine_limit(max_view_angles_degrees[s]);
      std::vector<std::uint8_t>& reused = results[s].reused;
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t p = range.begin(); p != range.end(); ++p) {
          glm::vec3 value(0.0f);
          float variance = 0.0f;
          if (!resample_pixel(taps.taps[p], values, variances, cos_view, value, variance)) continue;
          if (check && std::abs(luminance(value) - local_mean[s][p]) >
                           settings.consistency_sigma * std::sqrt(local_variance[s][p] + variance))
            continue;
          sums[s][p] += value;
          variance_sums[s][p] += variance;
          ++reused[p];
        }
      });
    }
  }
  for (std::size_t s = 0; s < count; ++s) {
    AccumulatedSignal& result = results[s];
    result.value.resize(pixels);
    result.variance.resize(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
      const float n = 1.0f + static_cast<float>(result.reused[p]);
      result.value[p] = sums[s][p] / n;
      result.variance[p] = variance_sums[s][p] / (n * n);
    }
  }
  return results;
}

AccumulatedSignal accumulate_signal(const FeatureFrame& centre, Signal centre_signal,
                                    const std::vector<const FeatureFrame*>& neighbours, const std::vector<Signal>& signals,
                                    const TemporalSettings& settings) {
  std::vector<std::vector<Signal>> per_neighbour;
  for (const Signal& signal : signals) per_neighbour.push_back({signal});
  return std::move(accumulate_signals(centre, {centre_signal}, {settings.max_view_angle_degrees}, neighbours, per_neighbour,
                                      settings)
                       .front());
}

}  // namespace camanim::denoise
