// Adaptive sampling (settings.adaptive): every pixel takes min_spp samples, then
// doubles its count round by round until its estimated relative error is below
// the noise threshold or it reaches the maximum. Internal to the render module.
//
// After a round that ends at n samples, a pixel's error is estimated from its two
// halves, A = samples [0, n/2) and B = [n/2, n) — each an aligned block of the
// Owen-scrambled Sobol sequence, so each is stratified on its own:
//     e = (sum_c |A_c - B_c| / 2) / (sum_c I_c + 0.3)
// where I = (A + B) / 2 and |A - B| / 2 estimates I's standard error (about 0.8
// of it for normal noise); the 0.1-per-channel floor keeps near-black pixels
// from sampling forever, as relative-MSE metrics floor their denominator too.
// A pixel stops when the largest e in its 3x3 neighbourhood is below the
// threshold (so a converged pixel never sits next to a noisy one, as Cycles
// dilates its convergence mask). Decisions are taken between rounds on the whole
// frame, so they never depend on the thread count; only time_limit depends on
// the machine.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

#include "camanim/image/frame_buffer.hpp"
#include "camanim/render/pixel_kernel.hpp"

namespace camanim::render {

struct AdaptiveStats {
  std::uint64_t rays = 0;
  std::uint64_t nonfinite = 0;
  int rounds = 0;
};

// Fills buffer.rgba and buffer.samples (sized by the caller) for every pixel.
// `progress` (called from worker threads) counts 16x16 tiles over the most
// rounds the frame can take, so a frame whose pixels all stop early jumps to the end.
AdaptiveStats render_adaptive(const PixelKernel& kernel, FrameBuffer& buffer, std::chrono::steady_clock::time_point start,
                              const std::function<void(int done, int total)>& progress = {});

// The relative error estimate above, from the sums of the two halves (each of `half` samples).
float adaptive_error(const glm::vec3& first_half_sum, const glm::vec3& second_half_sum, int half);

}  // namespace camanim::render
