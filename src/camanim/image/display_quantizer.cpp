#include "camanim/image/display_quantizer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace camanim {

std::uint8_t display_code8(float linear, ToneMap tone_map, double exposure_ev) {
  const float display = std::clamp(display_encode(linear, tone_map, exposure_ev), 0.0f, 1.0f);
  return static_cast<std::uint8_t>(std::lround(display * 255.0f));
}

DisplayQuantizer8::DisplayQuantizer8(ToneMap tone_map, double exposure_ev) {
  // Non-negative floats are ordered like their bit patterns, so bisect those
  // between 0 and +inf for the first value that reaches each code.
  const std::uint32_t infinity_bits = std::bit_cast<std::uint32_t>(std::numeric_limits<float>::infinity());
  std::uint32_t low = 0;
  for (unsigned k = 1; k < step_.size(); ++k) {
    std::uint32_t high = infinity_bits;
    if (display_code8(std::bit_cast<float>(high), tone_map, exposure_ev) < k) {
      step_[k] = std::numeric_limits<float>::quiet_NaN();  // never reached: compares false
      continue;
    }
    while (low < high) {  // invariant: code(high) >= k, and every float below `low` has code < k
      const std::uint32_t middle = low + (high - low) / 2;
      if (display_code8(std::bit_cast<float>(middle), tone_map, exposure_ev) >= k) high = middle;
      else low = middle + 1;
    }
    step_[k] = std::bit_cast<float>(low);
  }
  step_[0] = -std::numeric_limits<float>::infinity();
  step_[256] = std::numeric_limits<float>::quiet_NaN();
  // Buckets of negative values and NaNs (sign bit set, or above +inf) keep code 0;
  // so does +inf's bucket, which it shares with NaNs: +inf climbs the steps.
  for (std::uint32_t bucket = 0; bucket < (infinity_bits >> 16); ++bucket)
    bucket_code_[bucket] = search(std::bit_cast<float>(bucket << 16));
}

}  // namespace camanim
