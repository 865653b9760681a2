// The denoiser on synthetic frames with a known answer: the spatial filter, exact
// reprojection with rejection, and temporal accumulation.
#include <catch2/catch.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/denoise/atrous_filter.hpp"
#include "camanim/denoise/temporal.hpp"
#include "denoise/synthetic_frames.hpp"

using namespace camanim;
using namespace camanim::denoise;
using camanim::testing::synthetic_frame;

using camanim::testing::mean_squared_error;

TEST_CASE("denoise: the a-trous filter removes most noise and keeps a depth edge", "[unit][denoise]") {
  const FeatureFrame truth = synthetic_frame(64, 40, {0, 0, 0}, true, 0.0f, 1);
  const FeatureFrame noisy = synthetic_frame(64, 40, {0, 0, 0}, true, 0.2f, 1);
  const std::vector<glm::vec3> filtered = filter_spatial(noisy, {});
  const double before = mean_squared_error(noisy.irradiance, truth.irradiance);
  const double after = mean_squared_error(filtered, truth.irradiance);
  CHECK(before > 0.03);
  CHECK(after < 0.2 * before);
  // Wall pixels next to the board (irradiance 2 against about 0.5) must not take its light.
  const testing::EdgeError edge = testing::depth_edge_error(truth, filtered);
  REQUIRE(edge.pixels > 40);
  CHECK(edge.mean < 0.08);
}

TEST_CASE("denoise: zero iterations leave the frame as it is", "[unit][denoise]") {
  const FeatureFrame noisy = synthetic_frame(16, 12, {0, 0, 0}, true, 0.2f, 2);
  SpatialSettings settings;
  settings.iterations = 0;
  CHECK(filter_spatial(noisy, settings) == noisy.irradiance);
}

TEST_CASE("denoise: reprojection through depth and the poses is exact and rejects disocclusions", "[unit][denoise]") {
  const FeatureFrame target = synthetic_frame(64, 40, {0, 0, 0}, true, 0.0f, 3);
  const FeatureFrame source = synthetic_frame(64, 40, {0.3, 0.05, 0.1}, true, 0.0f, 4);
  TemporalSettings settings;
  const Reprojected reprojected = reproject(target, source, source.irradiance, &source.variance, settings);
  int valid = 0, ghosts = 0, rejected_wall = 0;
  double error = 0.0;
  for (std::size_t p = 0; p < target.pixels(); ++p) {
    const bool on_board = target.depth[p] < 4.0f;
    if (reprojected.valid[p] == 0) {
      if (!on_board) ++rejected_wall;
      continue;
    }
    ++valid;
    error += std::abs(reprojected.value[p].x - target.irradiance[p].x);
    // The board's light on a wall pixel would be a ghost.
    if (!on_board && reprojected.value[p].x > 1.0f) ++ghosts;
  }
  CHECK(valid > static_cast<int>(target.pixels() * 8 / 10));
  CHECK(error / valid < 0.01);
  CHECK(ghosts == 0);
  CHECK(rejected_wall > 20);  // wall the board hides in the source frame (and the border)
}

TEST_CASE("denoise: temporal accumulation divides the noise by the frames reused", "[unit][denoise]") {
  const FeatureFrame truth = synthetic_frame(48, 32, {0, 0, 0}, false, 0.0f, 5);
  const FeatureFrame centre = synthetic_frame(48, 32, {0, 0, 0}, false, 0.2f, 6);
  std::vector<FeatureFrame> others;
  for (int k = 1; k <= 4; ++k)
    others.push_back(synthetic_frame(48, 32, {0.02 * k, 0.0, -0.01 * k}, false, 0.2f, 10 + static_cast<std::uint64_t>(k)));
  std::vector<const FeatureFrame*> neighbours;
  for (const FeatureFrame& other : others) neighbours.push_back(&other);
  std::vector<std::uint8_t> reused;
  // The geometric tests alone; the consistency test is checked below.
  TemporalSettings geometric;
  geometric.consistency_sigma = 0.0f;
  const FeatureFrame accumulated = accumulate_temporal(centre, neighbours, geometric, &reused);
  // Interior pixels see all four neighbours.
  double squared = 0.0, variance = 0.0;
  int count = 0;
  for (int y = 4; y < 28; ++y)
    for (int x = 4; x < 40; ++x) {
      const auto p = static_cast<std::size_t>(y * 48 + x);
      REQUIRE(reused[p] == 4);
      const float d = accumulated.irradiance[p].x - truth.irradiance[p].x;
      squared += d * d;
      variance += accumulated.variance[p];
      ++count;
    }
  const double mse = squared / count;
  CHECK(mse < 0.04 / 4.0);  // five frames' noise: 0.04 / 5 plus a little resampling blur
  CHECK(mse > 0.04 / 12.0);
  CHECK(variance / count < 0.04 / 4.0);
  // Honest noise rarely fails the consistency test.
  accumulate_temporal(centre, neighbours, {}, &reused);
  int all_four = 0;
  for (int y = 4; y < 28; ++y)
    for (int x = 4; x < 40; ++x) all_four += reused[static_cast<std::size_t>(y * 48 + x)] == 4 ? 1 : 0;
  CHECK(all_four > count * 8 / 10);
}

TEST_CASE("denoise: the consistency test drops a highlight that moved", "[unit][denoise]") {
  const FeatureFrame centre = synthetic_frame(32, 24, {0, 0, 0}, false, 0.02f, 20);
  FeatureFrame other = synthetic_frame(32, 24, {0.01, 0, 0}, false, 0.02f, 21);
  for (std::size_t p = 0; p < other.pixels(); ++p)
    if (p % 32 > 12 && p % 32 < 20) other.irradiance[p] += glm::vec3(5.0f);  // a glint the centre frame does not see
  std::vector<std::uint8_t> reused;
  const FeatureFrame accumulated = accumulate_temporal(centre, {&other}, {}, &reused);
  const std::size_t middle = 12 * 32 + 16;
  CHECK(reused[middle] == 0);
  CHECK(accumulated.irradiance[middle].x < 1.0f);
  CHECK(reused[12 * 32 + 4] == 1);
}

TEST_CASE("denoise: a single-pixel spike is clamped, ordinary noise is not", "[unit][denoise]") {
  FeatureFrame frame = synthetic_frame(32, 24, {0, 0, 0}, false, 0.05f, 7);
  const std::size_t spike = 12 * 32 + 16;
  frame.irradiance[spike] = glm::vec3(50.0f);
  const std::size_t clamped = clamp_fireflies(frame, 3.0f);
  CHECK(frame.irradiance[spike].x < 1.0f);
  CHECK(clamped >= 1);
  CHECK(clamped < 32 * 24 / 50);  // Gaussian noise passes mean + 3 deviations rarely
  FeatureFrame untouched = synthetic_frame(32, 24, {0, 0, 0}, false, 0.05f, 7);
  CHECK(clamp_fireflies(untouched, 0.0f) == 0);
}
