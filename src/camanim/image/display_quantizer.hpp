// 8-bit display codes of linear values, as display_encode() followed by rounding
// gives them (except one code off at rare one-ulp spots where float rounding makes
// display_encode itself non-monotone), at a fraction of the cost. The code is a monotone step
// function of the linear value (exposure, tone map, sRGB and rounding all are),
// so its 255 steps are found once by bisection over the floats and each value
// is then quantised with eight comparisons instead of a pow().
#pragma once

#include <array>
#include <cstdint>

#include "camanim/image/frame_output.hpp"

namespace camanim {

class DisplayQuantizer8 {
 public:
  DisplayQuantizer8(ToneMap tone_map, double exposure_ev);

  std::uint8_t operator()(float linear) const {
    // Branch-free binary search: the largest k with linear >= step_[k]. NaN and
    // values below the first step compare false everywhere and give 0.
    unsigned k = 0;
    for (unsigned half = 128; half > 0; half >>= 1) k += linear >= step_[k + half] ? half : 0u;
    return static_cast<std::uint8_t>(k);
  }
  // The smallest value whose code is at least k (1 <= k <= 255); NaN if none is.
  float step(unsigned k) const { return step_[k]; }

 private:
  std::array<float, 256> step_{};  // step_[k], k >= 1: the smallest float whose code is >= k
};

// The code display_encode() and rounding give, the definition the quantiser matches.
std::uint8_t display_code8(float linear, ToneMap tone_map, double exposure_ev);

}  // namespace camanim
