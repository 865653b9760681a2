// 8-bit display codes of linear values, as display_encode() followed by rounding
// gives them (except one code off at rare one-ulp spots where float rounding makes
// display_encode itself non-monotone), at a fraction of the cost. The code is a monotone step
// function of the linear value (exposure, tone map, sRGB and rounding all are),
// so its 255 steps are found once by bisection over the floats. A value's code
// then comes from a table indexed by its top 16 bits (sign, exponent and 7
// mantissa bits: the code of the bucket's smallest value) and a step or two up
// the steps, the same code the eight-comparison search gives, several times faster.
// Building one costs about a millisecond: keep it across frames (FrameWriter).
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include "camanim/image/frame_output.hpp"

namespace camanim {

class DisplayQuantizer8 {
 public:
  DisplayQuantizer8(ToneMap tone_map, double exposure_ev);

  std::uint8_t operator()(float linear) const {
    // The largest k with linear >= step_[k]: the bucket's code is a lower bound
    // (the code is monotone), and the steps above it are climbed one by one.
    // step_[256] is NaN and stops the climb; NaN and negative values have
    // buckets of code 0 and compare false with every step (+inf, rare, climbs
    // from 0: its bucket is shared with NaNs).
    unsigned k = bucket_code_[std::bit_cast<std::uint32_t>(linear) >> 16];
    k += linear >= step_[k + 1] ? 1u : 0u;   // the usual climb, without a branch to mispredict
    while (linear >= step_[k + 1]) ++k;      // steep stretches of the curve: rare
    return static_cast<std::uint8_t>(k);
  }
  // The same code by an eight-step binary search over the steps (reference for tests).
  std::uint8_t search(float linear) const {
    unsigned k = 0;
    for (unsigned half = 128; half > 0; half >>= 1) k += linear >= step_[k + half] ? half : 0u;
    return static_cast<std::uint8_t>(k);
  }
  // The smallest value whose code is at least k (1 <= k <= 255); NaN if none is.
  float step(unsigned k) const { return step_[k]; }

 private:
  std::array<float, 257> step_{};  // step_[k], 1 <= k <= 255: the smallest float whose code is >= k; step_[256] NaN
  std::array<std::uint8_t, 65536> bucket_code_{};  // code of the float with bits (i << 16)
};

// The code display_encode() and rounding give, the definition the quantiser matches.
std::uint8_t display_code8(float linear, ToneMap tone_map, double exposure_ev);

}  // namespace camanim
