#include "camanim/render/adaptive_sampling.hpp"

#include <algorithm>
#include <atomic>
#include <vector>

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

namespace camanim::render {

namespace {

constexpr int kTile = 16;

// One pixel's state across rounds.
struct PixelState {
  SampleSums sums;
  glm::vec3 checkpoint{0.0f};  // radiance sum of the first half of the last evaluated round
  float error = 1e30f;         // relative error at the last evaluation
  bool done = false;
};

}  // namespace

float adaptive_error(const glm::vec3& first_half_sum, const glm::vec3& second_half_sum, int half) {
  const glm::vec3 a = first_half_sum / static_cast<float>(half);
  const glm::vec3 b = second_half_sum / static_cast<float>(half);
  const glm::vec3 mean = 0.5f * (a + b);
  const glm::vec3 spread = 0.5f * glm::abs(a - b);
  return (spread.x + spread.y + spread.z) / (mean.x + mean.y + mean.z + 0.3f);
}

AdaptiveStats render_adaptive(const PixelKernel& kernel, FrameBuffer& buffer, std::chrono::steady_clock::time_point start,
                              const std::function<void(int done, int total)>& progress) {
  const RenderSettings& settings = kernel.settings();
  const int width = buffer.width, height = buffer.height;
  const int most = settings.samples_per_pixel();
  const auto threshold = static_cast<float>(settings.adaptive.noise_threshold);
  std::vector<PixelState> states(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const auto state_at = [&](int x, int y) -> PixelState& {
    return states[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  };
  std::atomic<std::uint64_t> rays{0}, nonfinite{0};
  AdaptiveStats stats;
  int most_rounds = 1;
  for (int target = adaptive_min_spp(settings); target < most; target = std::min(most, 2 * target)) ++most_rounds;
  const int tiles = ((width + kTile - 1) / kTile) * ((height + kTile - 1) / kTile);
  const std::size_t pixels = states.size();
  std::atomic<std::size_t> pixels_done{0};

  for (int target = adaptive_min_spp(settings);; target = std::min(most, 2 * target)) {
    const auto round_start = std::chrono::steady_clock::now();
    const int half = target / 2;
    // Render every unfinished pixel up to `target`, keeping the sum at target / 2.
    tbb::parallel_for(tbb::blocked_range2d<int>(0, height, kTile, 0, width, kTile), [&](const tbb::blocked_range2d<int>& tile) {
      std::uint64_t tile_rays = 0, tile_nonfinite = 0;
      for (int y = tile.rows().begin(); y != tile.rows().end(); ++y)
        for (int x = tile.cols().begin(); x != tile.cols().end(); ++x) {
          PixelState& state = state_at(x, y);
          if (state.done) continue;
          const std::uint64_t rays_before = state.sums.rays, nonfinite_before = state.sums.nonfinite;
          if (state.sums.count < half) kernel.add_samples(x, y, state.sums.count, half, state.sums);
          if (state.sums.count == half) state.checkpoint = state.sums.radiance;
          kernel.add_samples(x, y, state.sums.count, target, state.sums);
          tile_rays += state.sums.rays - rays_before;
          tile_nonfinite += state.sums.nonfinite - nonfinite_before;
        }
      rays += tile_rays;
      nonfinite += tile_nonfinite;
      if (progress) {
        const std::size_t done = pixels_done += tile.rows().size() * tile.cols().size();
        progress(stats.rounds * tiles + static_cast<int>(done * static_cast<std::size_t>(tiles) / pixels), most_rounds * tiles);
      }
    });
    pixels_done = 0;
    ++stats.rounds;
    if (target >= most) break;

    // Evaluate: the error of pixels that sampled this round, then the 3x3 maximum.
    tbb::parallel_for(tbb::blocked_range2d<int>(0, height, kTile, 0, width, kTile), [&](const tbb::blocked_range2d<int>& tile) {
      for (int y = tile.rows().begin(); y != tile.rows().end(); ++y)
        for (int x = tile.cols().begin(); x != tile.cols().end(); ++x) {
          PixelState& state = state_at(x, y);
          if (!state.done && half > 0)
            state.error = adaptive_error(state.checkpoint, state.sums.radiance - state.checkpoint, half);
        }
    });
    std::vector<char> finished(states.size(), 0);
    tbb::parallel_for(tbb::blocked_range2d<int>(0, height, kTile, 0, width, kTile), [&](const tbb::blocked_range2d<int>& tile) {
      for (int y = tile.rows().begin(); y != tile.rows().end(); ++y)
        for (int x = tile.cols().begin(); x != tile.cols().end(); ++x) {
          float worst = 0.0f;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = std::clamp(x + dx, 0, width - 1), ny = std::clamp(y + dy, 0, height - 1);
              worst = std::max(worst, state_at(nx, ny).error);
            }
          finished[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = worst < threshold;
        }
    });
    bool any_left = false;
    for (std::size_t i = 0; i < states.size(); ++i) {
      states[i].done = states[i].done || finished[i] != 0;
      any_left = any_left || !states[i].done;
    }
    if (!any_left) break;
    if (settings.adaptive.time_limit > 0.0) {
      // The next round samples as much as this one did at most: stop when it cannot finish in time.
      const auto now = std::chrono::steady_clock::now();
      const double elapsed = std::chrono::duration<double>(now - start).count();
      const double round = std::chrono::duration<double>(now - round_start).count();
      if (elapsed + 2.0 * round > settings.adaptive.time_limit) break;
    }
  }

  for (std::size_t i = 0; i < states.size(); ++i) {
    const glm::vec4 mean = states[i].sums.mean();
    for (int c = 0; c < 4; ++c) buffer.rgba[4 * i + static_cast<std::size_t>(c)] = mean[c];
    buffer.samples[i] = static_cast<float>(states[i].sums.count);
  }
  stats.rays = rays;
  stats.nonfinite = nonfinite;
  return stats;
}

}  // namespace camanim::render
