#include "camanim/render/environment.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/render/sampling.hpp"

namespace camanim::render {

// Half as bright as before 2026-12-17: the sky's irradiance on open ground is
// then 0.78 (luminance), against 3.15 from the colonnade's sun and 2.4 from the
// default sun, 3-4 to 1 (a clear day is 3-8 to 1), so sun shadows read instead
// of being filled in by the sky (docs/output.md, the default look).
glm::vec3 sky_radiance(const glm::vec3& direction) {
  const float y = direction.y;
  const glm::vec3 zenith(0.11f, 0.21f, 0.425f);
  const glm::vec3 horizon(0.425f, 0.45f, 0.5f);
  const glm::vec3 ground(0.14f, 0.13f, 0.12f);
  if (y >= 0.0f) return glm::mix(horizon, zenith, std::pow(y, 0.45f));
  return glm::mix(horizon * 0.6f, ground, std::min(1.0f, -y * 6.0f));
}

Environment::Environment(const EnvironmentSettings& settings, FloatImage map)
    : settings_(settings), map_(std::move(map)), rotation_(glm::radians(settings.rotation_degrees)) {
  if (settings_.kind == EnvironmentKind::map && map_.width > 0 && map_.height > 0) {
    const auto w = static_cast<std::size_t>(map_.width);
    const auto h = static_cast<std::size_t>(map_.height);
    column_cdf_.assign(h * (w + 1), 0.0f);
    row_weight_.assign(h, 0.0f);
    row_cdf_.assign(h + 1, 0.0f);
    for (std::size_t y = 0; y < h; ++y) {
      const float sin_theta = std::sin(kPi * (static_cast<float>(y) + 0.5f) / static_cast<float>(h));
      float* cdf = &column_cdf_[y * (w + 1)];
      for (std::size_t x = 0; x < w; ++x)
        cdf[x + 1] = cdf[x] + std::max(1e-6f, luminance(map_.pixels[y * w + x])) * sin_theta;
      row_weight_[y] = cdf[w];
      row_cdf_[y + 1] = row_cdf_[y] + cdf[w];
    }
    total_weight_ = row_cdf_[h];
  }
  // Cosine-weighted mean over the upper hemisphere by a fixed quadrature.
  glm::vec3 sum(0.0f);
  float weight = 0.0f;
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 64; ++j) {
      const float cos_theta = (static_cast<float>(i) + 0.5f) / 32.0f;
      const float sin_theta = std::sqrt(1.0f - cos_theta * cos_theta);
      const float phi = 2.0f * kPi * (static_cast<float>(j) + 0.5f) / 64.0f;
      const glm::vec3 direction(sin_theta * std::cos(phi), cos_theta, sin_theta * std::sin(phi));
      sum += radiance(direction) * cos_theta;
      weight += cos_theta;
    }
  }
  ambient_up_ = sum / weight;
}

glm::vec2 Environment::direction_to_uv(const glm::vec3& d) const {
  const float phi = std::atan2(d.x, -d.z) - rotation_;  // the image centre looks down -Z
  float u = 0.5f + phi / (2.0f * kPi);
  u -= std::floor(u);
  const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
  return {u, v};
}

glm::vec3 Environment::uv_to_direction(glm::vec2 uv) const {
  const float phi = (uv.x - 0.5f) * 2.0f * kPi + rotation_;
  const float theta = uv.y * kPi;
  const float sin_theta = std::sin(theta);
  return {sin_theta * std::sin(phi), std::cos(theta), -sin_theta * std::cos(phi)};
}

glm::vec3 Environment::map_radiance(const glm::vec3& direction) const {
  const glm::vec2 uv = direction_to_uv(direction);
  const int x = std::min(map_.width - 1, static_cast<int>(uv.x * static_cast<float>(map_.width)));
  const int y = std::min(map_.height - 1, static_cast<int>(uv.y * static_cast<float>(map_.height)));
  return map_.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(map_.width) + static_cast<std::size_t>(x)];
}

glm::vec3 Environment::radiance(const glm::vec3& direction) const {
  const glm::vec3 scale = settings_.color * settings_.intensity;
  switch (settings_.kind) {
    case EnvironmentKind::constant: return scale;
    case EnvironmentKind::sky: return scale * sky_radiance(direction);
    case EnvironmentKind::map: return total_weight_ > 0.0f ? scale * map_radiance(direction) : glm::vec3(0.0f);
  }
  return glm::vec3(0.0f);
}

Environment::Sample Environment::sample(glm::vec2 u) const {
  Sample result;
  if (settings_.kind != EnvironmentKind::map || total_weight_ <= 0.0f) {
    result.direction = sample_sphere(u);
    result.pdf = 1.0f / (4.0f * kPi);
    result.radiance = radiance(result.direction);
    return result;
  }
  const auto w = static_cast<std::size_t>(map_.width);
  const float row_target = u.y * total_weight_;
  const auto row_it = std::upper_bound(row_cdf_.begin() + 1, row_cdf_.end(), row_target);
  const std::size_t y = std::min<std::size_t>(static_cast<std::size_t>(row_it - row_cdf_.begin()) - 1,
                                              static_cast<std::size_t>(map_.height - 1));
  const float* cdf = &column_cdf_[y * (w + 1)];
  const float column_target = u.x * row_weight_[y];
  const auto column_it = std::upper_bound(cdf + 1, cdf + w + 1, column_target);
  const std::size_t x = std::min<std::size_t>(static_cast<std::size_t>(column_it - cdf) - 1, w - 1);
  // Uniform within the chosen pixel, reusing the leftover of each search.
  const float fx = (column_target - cdf[x]) / std::max(1e-30f, cdf[x + 1] - cdf[x]);
  const float fy = (row_target - row_cdf_[y]) / std::max(1e-30f, row_cdf_[y + 1] - row_cdf_[y]);
  const glm::vec2 uv((static_cast<float>(x) + std::clamp(fx, 0.0f, 0.999f)) / static_cast<float>(map_.width),
                     (static_cast<float>(y) + std::clamp(fy, 0.0f, 0.999f)) / static_cast<float>(map_.height));
  result.direction = uv_to_direction(uv);
  result.pdf = pdf(result.direction);
  result.radiance = radiance(result.direction);
  return result;
}

float Environment::pdf(const glm::vec3& direction) const {
  if (settings_.kind != EnvironmentKind::map || total_weight_ <= 0.0f) return 1.0f / (4.0f * kPi);
  const glm::vec2 uv = direction_to_uv(direction);
  const int x = std::min(map_.width - 1, static_cast<int>(uv.x * static_cast<float>(map_.width)));
  const int y = std::min(map_.height - 1, static_cast<int>(uv.y * static_cast<float>(map_.height)));
  const float sin_theta = std::sin(kPi * (static_cast<float>(y) + 0.5f) / static_cast<float>(map_.height));
  if (sin_theta <= 0.0f) return 0.0f;
  const auto w = static_cast<std::size_t>(map_.width);
  const float* cdf = &column_cdf_[static_cast<std::size_t>(y) * (w + 1)];
  const float pixel_weight = cdf[x + 1] - cdf[x];
  // Probability of the pixel over its solid angle: (2 pi / W) (pi / H) sin(theta).
  const float pixel_solid_angle = (2.0f * kPi / static_cast<float>(map_.width)) *
                                  (kPi / static_cast<float>(map_.height)) * sin_theta;
  return pixel_weight / total_weight_ / pixel_solid_angle;
}

}  // namespace camanim::render
