// The diffuse / specular AOVs (they add up to the colour and split where the
// lobes say) and the NFOR filter on synthetic halves with a known answer.
#include <catch2/catch.hpp>

#include <algorithm>

#include <cmath>
#include <cstring>

#include "camanim/camera/look_at.hpp"
#include "camanim/denoise/denoise.hpp"
#include "camanim/denoise/nfor_filter.hpp"
#include "camanim/render/renderer.hpp"
#include "denoise/synthetic_frames.hpp"
#include "render/test_scenes.hpp"

using namespace camanim;
using namespace camanim::denoise;
using camanim::testing::mean_squared_error;
using camanim::testing::synthetic_frame;

namespace {

FrameBuffer render_sphere(float metallic, int spp, bool split, bool variance) {
  Material material;
  material.base_color_factor = glm::vec4(0.6f, 0.4f, 0.3f, 1.0f);
  material.metallic_factor = metallic;
  material.roughness_factor = 0.3f;
  const Scene scene = testing::single_mesh_scene(testing::make_sphere(1.0f, 24, 48), material);
  RenderSettings settings;  // the default sun and sky
  settings.spp = spp;
  settings.aov_specular = split;
  settings.aov_variance = variance;
  const RenderScene render_scene(scene, settings.lighting);
  CameraPose pose;
  pose.position = {0.0, 0.5, 3.5};
  pose.rotation = look_at_rotation(pose.position, glm::dvec3(0.0), {0, 1, 0}, 0.0);
  pose.vfov_degrees = 45.0;
  return render_frame(render_scene, make_frame_camera(pose, 24, 24), settings, 0);
}

// Noisy halves of a synthetic frame: each half is the truth plus independent noise of `sigma`.
HalfSignal noisy_halves(const FeatureFrame& truth, float sigma, std::uint64_t seed) {
  HalfSignal signal;
  signal.a = synthetic_frame(truth.width, truth.height, {0, 0, 0}, true, sigma, seed).irradiance;
  signal.b = synthetic_frame(truth.width, truth.height, {0, 0, 0}, true, sigma, seed + 1000).irradiance;
  signal.variance = half_variance(truth, signal);
  return signal;
}

}  // namespace

TEST_CASE("denoise: diffuse + specular add up to the colour, and the split does not change it", "[render][denoise]") {
  const FrameBuffer split = render_sphere(0.0f, 8, true, true);
  const std::size_t pixels = 24 * 24;
  REQUIRE(split.diffuse.size() == pixels * 3);
  REQUIRE(split.specular_half.size() == pixels * 3);
  double diffuse_total = 0.0, specular_total = 0.0;
  for (std::size_t p = 0; p < pixels; ++p)
    for (std::size_t c = 0; c < 3; ++c) {
      const float colour = split.rgba[4 * p + c];
      // diffuse = colour - specular: the sum is the colour to one rounding.
      REQUIRE(std::abs(split.diffuse[3 * p + c] + split.specular[3 * p + c] - colour) <= 2e-7f * std::max(1.0f, colour));
      CHECK(split.specular[3 * p + c] >= 0.0f);
      diffuse_total += split.diffuse[3 * p + c];
      specular_total += split.specular[3 * p + c];
    }
  // A rough dielectric under a sun: mostly diffuse, with a visible specular part.
  CHECK(specular_total > 0.02 * diffuse_total);
  CHECK(specular_total < 0.5 * diffuse_total);
  // The colour is bit for bit the render without the split.
  const FrameBuffer plain = render_sphere(0.0f, 8, false, true);
  CHECK(std::memcmp(plain.rgba.data(), split.rgba.data(), plain.rgba.size() * sizeof(float)) == 0);
  // The first half is the mean of the first spp / 2 samples: the 4-spp render.
  const FrameBuffer half = render_sphere(0.0f, 4, false, false);
  for (std::size_t p = 0; p < pixels; ++p)
    for (std::size_t c = 0; c < 3; ++c)
      REQUIRE(split.diffuse_half[3 * p + c] + split.specular_half[3 * p + c] ==
              Approx(half.rgba[4 * p + c]).margin(1e-6).epsilon(1e-5));
}

TEST_CASE("denoise: a metal reflects only specular light", "[render][denoise]") {
  const FrameBuffer metal = render_sphere(1.0f, 4, true, false);
  int covered = 0;
  for (std::size_t p = 0; p < 24 * 24; ++p) {
    if (metal.rgba[4 * p + 3] < 1.0f) continue;  // the sky behind counts as diffuse
    ++covered;
    for (std::size_t c = 0; c < 3; ++c) REQUIRE(std::abs(metal.diffuse[3 * p + c]) <= 1e-6f * std::max(1.0f, metal.rgba[4 * p + c]));
  }
  CHECK(covered > 100);
}

TEST_CASE("denoise: NFOR cross-filters the halves to a fraction of their noise and keeps the board's edge", "[unit][denoise]") {
  const FeatureFrame truth = synthetic_frame(48, 32, {0, 0, 0}, true, 0.0f, 1);
  const HalfSignal noisy = noisy_halves(truth, 0.2f, 40);
  const std::vector<glm::vec3> filtered = filter_nfor(truth, noisy, {});
  const double before = mean_squared_error(noisy.mean(), truth.irradiance);
  const double after = mean_squared_error(filtered, truth.irradiance);
  CHECK(before > 0.015);  // 0.2^2 / 2
  CHECK(after < 0.15 * before);
  const testing::EdgeError edge = testing::depth_edge_error(truth, filtered);
  REQUIRE(edge.pixels > 30);
  CHECK(edge.mean < 0.08);
}

TEST_CASE("denoise: NFOR and the split temporal pass give the same pixels on 1 and 2 threads", "[unit][denoise]") {
  const FeatureFrame centre = synthetic_frame(40, 24, {0, 0, 0}, true, 0.0f, 2);
  const FeatureFrame other = synthetic_frame(40, 24, {0.05, 0, 0}, true, 0.0f, 3);
  SplitFrame centre_split{noisy_halves(centre, 0.2f, 50), noisy_halves(centre, 0.1f, 60)};
  SplitFrame other_split{noisy_halves(other, 0.2f, 70), noisy_halves(other, 0.1f, 80)};
  FrameBuffer original;
  original.width = centre.width;
  original.height = centre.height;
  original.rgba.assign(centre.pixels() * 4, 1.0f);
  DenoiseSettings settings;
  settings.temporal.radius = 1;
  std::vector<FrameBuffer> results;
  for (const int threads : {1, 2}) {
    const ThreadLimit limit(threads);
    const DenoisedFrame denoised = denoise_input({&centre, &centre_split}, original, {{&other, &other_split}}, settings);
    // The split halves were filtered and remodulated: the flat original (all 1) is replaced.
    CHECK(std::any_of(denoised.buffer.rgba.begin(), denoised.buffer.rgba.end(), [](float v) { return v != 1.0f; }));
    CHECK(denoised.mean_frames_reused > 0.5);
    results.push_back(denoised.buffer);
  }
  CHECK(std::memcmp(results[0].rgba.data(), results[1].rgba.data(), results[0].rgba.size() * sizeof(float)) == 0);
}

TEST_CASE("denoise: NFOR's per-pixel bandwidth choice lowers the error of one bandwidth, the second pass keeps it", "[unit][denoise]") {
  const FeatureFrame truth = synthetic_frame(48, 32, {0, 0, 0}, true, 0.0f, 4);
  const HalfSignal noisy = noisy_halves(truth, 0.3f, 90);
  NforSettings single;
  single.wide_bandwidth = 0.0f;
  single.second_pass = false;
  NforSettings chosen = single;
  chosen.wide_bandwidth = 1.0f;
  const double before = mean_squared_error(noisy.mean(), truth.irradiance);
  const double one = mean_squared_error(filter_nfor(truth, noisy, single), truth.irradiance);
  const double two = mean_squared_error(filter_nfor(truth, noisy, chosen), truth.irradiance);
  const double both = mean_squared_error(filter_nfor(truth, noisy, {}), truth.irradiance);
  INFO("raw " << before << ", one bandwidth " << one << ", chosen " << two << ", two passes " << both);
  CHECK(two < one);
  // The second pass pays on rendered frames (docs/denoise.md); on this smooth wall
  // it is neutral, so it is only held to the same factor.
  CHECK(both < 1.1 * two);
  CHECK(both < 0.12 * before);
}

TEST_CASE("denoise: NFOR's fits on a sparse grid, averaged where their windows overlap, keep the error of a fit per pixel", "[unit][denoise]") {
  // 45 x 29: the grid, the tiles and the bands of the scatter do not divide the frame.
  const FeatureFrame truth = synthetic_frame(45, 29, {0, 0, 0}, true, 0.0f, 5);
  const HalfSignal noisy = noisy_halves(truth, 0.2f, 100);
  NforSettings every_pixel;
  every_pixel.fit_stride = 0;
  NforSettings sparse;  // every other pixel (--nfor-fit-stride 2)
  sparse.fit_stride = 2;
  NforSettings sparser = sparse;
  sparser.fit_stride = 3;
  const double before = mean_squared_error(noisy.mean(), truth.irradiance);
  const double own = mean_squared_error(filter_nfor(truth, noisy, every_pixel), truth.irradiance);
  const double two = mean_squared_error(filter_nfor(truth, noisy, sparse), truth.irradiance);
  const double three = mean_squared_error(filter_nfor(truth, noisy, sparser), truth.irradiance);
  INFO("raw " << before << ", a fit per pixel " << own << ", every 2nd " << two << ", every 3rd " << three);
  CHECK(two < 1.15 * own);
  CHECK(three < 1.3 * own);
  CHECK(two < 0.15 * before);
  const testing::EdgeError edge = testing::depth_edge_error(truth, filter_nfor(truth, noisy, sparse));
  REQUIRE(edge.pixels > 30);
  CHECK(edge.mean < 0.08);
}

TEST_CASE("denoise: several signals accumulated at once, each neighbour reprojected once, equal one call each", "[unit][denoise]") {
  const FeatureFrame centre = synthetic_frame(40, 24, {0, 0, 0}, true, 0.0f, 2);
  const FeatureFrame other = synthetic_frame(40, 24, {0.05, 0, 0}, true, 0.0f, 3);
  const HalfSignal centre_signal = noisy_halves(centre, 0.2f, 50), other_signal = noisy_halves(other, 0.2f, 70);
  TemporalSettings settings;
  const std::vector<Signal> centre_signals{{&centre_signal.a, &centre_signal.variance}, {&centre_signal.b, &centre_signal.variance}};
  const std::vector<Signal> other_signals{{&other_signal.a, &other_signal.variance}, {&other_signal.b, &other_signal.variance}};
  // Half a may turn by any angle, half b by at most 0.5 degrees (the camera moved 5 cm).
  const std::vector<float> angles{180.0f, 0.5f};
  const std::vector<AccumulatedSignal> together = accumulate_signals(centre, centre_signals, angles, {&other}, {other_signals}, settings);
  REQUIRE(together.size() == 2);
  for (std::size_t s = 0; s < 2; ++s) {
    settings.max_view_angle_degrees = angles[s];
    const AccumulatedSignal alone = accumulate_signal(centre, centre_signals[s], {&other}, {other_signals[s]}, settings);
    CHECK(std::memcmp(alone.value.data(), together[s].value.data(), alone.value.size() * sizeof(glm::vec3)) == 0);
    CHECK(std::memcmp(alone.variance.data(), together[s].variance.data(), alone.variance.size() * sizeof(float)) == 0);
    CHECK(alone.reused == together[s].reused);
  }
  // The angle limit applies per signal: the tighter one reuses less.
  const auto reused = [](const AccumulatedSignal& a) { return std::count(a.reused.begin(), a.reused.end(), 1); };
  CHECK(reused(together[0]) > 100);
  CHECK(reused(together[1]) < reused(together[0]));
}
