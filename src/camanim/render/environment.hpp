// Light from infinitely far away: an analytic sky, a constant colour, or an
// equirectangular map, with importance sampling for next-event estimation.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "camanim/image/float_image.hpp"
#include "camanim/render/render_settings.hpp"

namespace camanim::render {

class Environment {
 public:
  // `map` is used when settings.kind is map.
  Environment(const EnvironmentSettings& settings, FloatImage map = {});

  glm::vec3 radiance(const glm::vec3& direction) const;
  // Whether radiance() is the same in every direction (a constant colour).
  bool uniform() const { return settings_.kind == EnvironmentKind::constant; }

  struct Sample {
    glm::vec3 direction{0.0f};
    glm::vec3 radiance{0.0f};
    float pdf = 0.0f;  // solid angle
  };
  Sample sample(glm::vec2 u) const;
  float pdf(const glm::vec3& direction) const;

  // Whether next-event estimation samples the environment by sample(): only maps
  // have bright spots; the path integrator samples a constant colour or the smooth
  // sky by cosine-weighted directions instead (integrators.cpp).
  bool needs_light_sampling() const { return settings_.kind == EnvironmentKind::map && total_weight_ > 0.0f; }

  // Mean radiance over the upper hemisphere, weighted by cosine (preview's ambient term).
  glm::vec3 ambient_up() const { return ambient_up_; }

 private:
  EnvironmentSettings settings_;
  FloatImage map_;
  float rotation_ = 0.0f;
  // Piecewise-constant distribution over map pixels (luminance * sin(theta)).
  std::vector<float> row_cdf_;      // height + 1
  std::vector<float> column_cdf_;   // height * (width + 1)
  std::vector<float> row_weight_;   // height
  float total_weight_ = 0.0f;
  glm::vec3 ambient_up_{0.0f};

  glm::vec3 map_radiance(const glm::vec3& direction) const;
  glm::vec2 direction_to_uv(const glm::vec3& direction) const;
  glm::vec3 uv_to_direction(glm::vec2 uv) const;
};

// The built-in sky: zenith blue to a bright horizon over a dim ground, radiance
// about 1 at the horizon (before intensity).
glm::vec3 sky_radiance(const glm::vec3& direction);

}  // namespace camanim::render
