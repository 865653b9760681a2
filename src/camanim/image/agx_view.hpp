// camanim's AgX-style view transform (docs/output.md), written from the idea
// Troy Sobotka's AgX and Blender 4 describe, with camanim's own numbers:
//   1. inset: each channel moves a fraction kInset towards the pixel's channel
//      mean, so no channel of a bright saturated colour stays near zero and the
//      curve below takes it to white instead of clipping it at full saturation;
//   2. log encoding per channel: log2(x / 0.18) from kMinStops to kMaxStops,
//      mapped to [0, 1] (16.5 stops);
//   3. a sigmoid on the encoded value straight to a display-encoded value:
//      mid-grey 0.18 lands on sRGB's own code for it (0.46), with the slope
//      sRGB has there, and the toe and shoulder reach 0 and 1 smoothly;
//   4. back to display-linear (sRGB EOTF), then the inverse of the inset,
//      which restores the saturation of everything the curve left alone.
// Unlike per-channel filmic curves (ACES fits, Reinhard), hues do not skew
// towards yellow and cyan in the highlights: a bright gold stays gold.
#pragma once

#include <array>
#include <cstdint>

namespace camanim {

class AgxView {
 public:
  static constexpr float kInset = 0.2f;
  static constexpr float kMinStops = -10.0f;  // 0.18 * 2^-10: black
  static constexpr float kMaxStops = 6.5f;    // 0.18 * 2^6.5 = 16.3: white
  static constexpr float kMidGreyDisplay = 0.4614f;  // srgb_oetf(0.18)
  static constexpr float kMidGreySlope = 2.46f;      // display code per encoded unit at mid-grey (sRGB's slope)

  AgxView();

  // Exposed scene-referred linear Rec.709 -> display-referred linear in [0, 1]
  // (the sRGB OETF comes after). Non-finite and negative inputs count as 0.
  void apply(const float exposed[3], float display_linear[3]) const;

  // Steps 2-4 for one channel: a grey pixel's display-linear value.
  float curve(float inset_linear) const;
  // The same by the formulas, without the table (tests, building the table).
  static float curve_exact(float inset_linear);

 private:
  // The curve at 128 points an octave over the 16.5 stops it spans, indexed by
  // the top 16 bits of the float (sign, exponent, 7 bits of mantissa), so a
  // lookup needs no log2: between two points the curve is linear in x.
  static constexpr int kEntries = 18 * 128 + 2;
  std::array<float, kEntries> table_{};
  std::uint32_t first_bucket_ = 0;  // the bucket of table_[0]
};

// The one shared instance (its table is built once, on first use).
const AgxView& agx_view();

}  // namespace camanim
