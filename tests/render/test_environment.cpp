// Environment maps: importance sampling consistent with pdf(), and the lookup orientation.
#include <catch2/catch.hpp>

#include "camanim/render/environment.hpp"
#include "camanim/render/sampling.hpp"

using namespace camanim;
using namespace camanim::render;

namespace {

// A dim map with one bright spot a quarter of the way across, near the top.
FloatImage spot_map() {
  FloatImage map;
  map.width = 64;
  map.height = 32;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const bool spot = x >= 14 && x < 18 && y >= 6 && y < 9;
      map.pixels.push_back(spot ? glm::vec3(50.0f, 40.0f, 30.0f) : glm::vec3(0.2f, 0.3f, 0.5f));
    }
  return map;
}

template <class F>
double sphere_integral(F f, int n = 800) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double z = -1.0 + 2.0 * (i + 0.5) / n;
      const double phi = 2.0 * 3.14159265358979 * (j + 0.5) / (2 * n);
      const double r = std::sqrt(1.0 - z * z);
      sum += f(glm::vec3(static_cast<float>(r * std::cos(phi)), static_cast<float>(z), static_cast<float>(r * std::sin(phi))));
    }
  return sum * 4.0 * 3.14159265358979 / (2.0 * n * n);
}

}  // namespace

TEST_CASE("environment: map sampling density integrates to one and matches the samples", "[render][environment]") {
  EnvironmentSettings settings;
  settings.kind = EnvironmentKind::map;
  const Environment environment(settings, spot_map());
  REQUIRE(environment.needs_light_sampling());
  REQUIRE(sphere_integral([&](const glm::vec3& d) { return environment.pdf(d); }) == Approx(1.0).epsilon(0.01));
  // Importance-sampled integral of the radiance equals quadrature.
  const double quadrature = sphere_integral([&](const glm::vec3& d) { return environment.radiance(d).x; });
  Pcg32 rng(4, 4);
  double estimate = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Environment::Sample sample = environment.sample(rng.next_2d());
    REQUIRE(sample.pdf > 0.0f);
    REQUIRE(sample.pdf == Approx(environment.pdf(sample.direction)).epsilon(1e-3));
    estimate += sample.radiance.x / sample.pdf;
  }
  REQUIRE(estimate / n == Approx(quadrature).epsilon(0.01));
}

TEST_CASE("environment: the map's centre is towards -Z and its top is +Y", "[render][environment]") {
  FloatImage map;
  map.width = 4;
  map.height = 2;
  // Top row red, bottom row blue; the second column of the top row white.
  map.pixels = {glm::vec3(1, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 1), glm::vec3(1, 0, 0),
                glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
  EnvironmentSettings settings;
  settings.kind = EnvironmentKind::map;
  const Environment environment(settings, map);
  REQUIRE(environment.radiance({0.0f, 1.0f, 0.0f}).x == 1.0f);   // up: top row
  REQUIRE(environment.radiance({0.0f, -1.0f, 0.0f}).z == 1.0f);  // down: bottom row
  // Columns 2 covers u in [0.5, 0.75): from -Z turning towards +X.
  REQUIRE(environment.radiance(glm::normalize(glm::vec3(0.3f, 0.2f, -1.0f))) == glm::vec3(1.0f));
  REQUIRE(environment.radiance(glm::normalize(glm::vec3(-0.3f, 0.2f, -1.0f))) == glm::vec3(1, 0, 0));
}

TEST_CASE("environment: constant and sky need no light sampling; sky is brighter at the horizon than below", "[render][environment]") {
  EnvironmentSettings settings;
  settings.kind = EnvironmentKind::constant;
  settings.color = glm::vec3(0.5f);
  const Environment constant(settings);
  REQUIRE_FALSE(constant.needs_light_sampling());
  REQUIRE(constant.radiance({0, 0, 1}) == glm::vec3(0.5f));
  REQUIRE(constant.ambient_up().x == Approx(0.5f));
  settings.kind = EnvironmentKind::sky;
  settings.color = glm::vec3(1.0f);
  const Environment sky(settings);
  REQUIRE_FALSE(sky.needs_light_sampling());
  REQUIRE(luminance(sky.radiance({1, 0, 0})) > luminance(sky.radiance({0, -1, 0})));
}
