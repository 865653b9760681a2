// The statistical block test of noisy renders: the normal quantile, the
// false-positive rate under the null hypothesis, and a real shift caught.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "camanim/regress/block_test.hpp"
#include "support/lcg.hpp"

using namespace camanim;
using camanim::testing::Lcg;

TEST_CASE("block test: the normal quantile and the block test's false-positive rate", "[unit][regress]") {
  CHECK(normal_quantile(0.975) == Approx(1.959963985).epsilon(1e-8));
  CHECK(normal_quantile(0.5) == Approx(0.0).margin(1e-12));

  // Null hypothesis: reference and new batches from the same distribution
  // (per-pixel Gaussian noise around the same image). With alpha = 0.05 per
  // frame, about 5% of the frames may fail, never many more.
  constexpr int kTrials = 200;
  const auto batches = [](std::uint64_t seed, float offset) {
    std::vector<FrameBuffer> out;
    Lcg rng{seed};
    for (int k = 0; k < 4; ++k) {
      FrameBuffer f;
      f.width = 32;
      f.height = 32;
      for (int i = 0; i < 32 * 32; ++i) {
        const float base = 0.2f + 0.6f * static_cast<float>((i * 7) % 32) / 32.0f;
        for (int c = 0; c < 3; ++c) f.rgba.push_back(base + offset + static_cast<float>(0.3 * rng.gaussian()));
        f.rgba.push_back(1.0f);
      }
      out.push_back(std::move(f));
    }
    return out;
  };
  int false_positives = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const BlockStats reference = block_stats(batches(2 * trial + 1, 0.0f), 16, 0);
    const BlockStats fresh = block_stats(batches(2 * trial + 2, 0.0f), 16, 1);
    false_positives += block_test(reference, fresh, 0.05, 0.0).failed ? 1 : 0;
  }
  CHECK(false_positives <= 20);  // expected at most 10 (Bonferroni is conservative)

  // A shift of 0.1 (about 7.5 standard errors of the difference of block means) is caught.
  const BlockTestResult shifted = block_test(block_stats(batches(1, 0.0f), 16, 0), block_stats(batches(2, 0.1f), 16, 1), 1e-3, 0.0);
  CHECK(shifted.failed);
  CHECK(shifted.tests == 2 * 2 * 3);
}
