#include "camanim/image/agx_view.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "camanim/image/srgb.hpp"

namespace camanim {
namespace {

constexpr float kRange = AgxView::kMaxStops - AgxView::kMinStops;
constexpr float kPivot = -AgxView::kMinStops / kRange;  // mid-grey's encoded value
constexpr float kShape = 2.0f;                          // sigmoid sharpness (p in the comment below)

float encoded(float inset_linear) { return (std::log2(inset_linear / 0.18f) - AgxView::kMinStops) / kRange; }

// One side of the sigmoid, t in [-1, 1] from the pivot to that side's end:
// g(t) = k t / (1 + |k t|^p)^(1/p), normalised so that g(1) = 1, with k chosen
// so that the slope at the pivot is kMidGreySlope whatever the side's width
// (width * slope / height = (1 + k^p)^(1/p)).
float side_shape(float t, float width, float height) {
  const float ratio = AgxView::kMidGreySlope * width / height;
  const float k = std::pow(std::pow(ratio, kShape) - 1.0f, 1.0f / kShape);
  const auto g = [k](float s) { return k * s / std::pow(1.0f + std::pow(std::abs(k * s), kShape), 1.0f / kShape); };
  return g(t) / g(1.0f);
}

float display_code(float e) {
  const float u = e - kPivot;
  const bool above = u >= 0.0f;
  const float width = above ? 1.0f - kPivot : kPivot;
  const float height = above ? 1.0f - AgxView::kMidGreyDisplay : AgxView::kMidGreyDisplay;
  const float t = std::clamp(u / width, -1.0f, 1.0f);
  return std::clamp(AgxView::kMidGreyDisplay + height * side_shape(t, width, height), 0.0f, 1.0f);
}

float channel_mean(const float v[3]) { return (v[0] + v[1] + v[2]) * (1.0f / 3.0f); }

}  // namespace

float AgxView::curve_exact(float inset_linear) {
  if (!(inset_linear > 0.0f)) return 0.0f;  // also NaN
  const float e = encoded(inset_linear);
  if (!(e > 0.0f)) return 0.0f;
  if (!(e < 1.0f)) return 1.0f;
  return srgb_eotf(display_code(e));
}

namespace {
std::uint32_t bucket_of(float x) { return std::bit_cast<std::uint32_t>(x) >> 16; }
float bucket_start(std::uint32_t bucket) { return std::bit_cast<float>(bucket << 16); }
}  // namespace

AgxView::AgxView() : first_bucket_(bucket_of(0.18f * std::exp2(kMinStops))) {
  static_assert(kEntries >= 2);
  for (int i = 0; i < kEntries; ++i)
    table_[static_cast<std::size_t>(i)] = curve_exact(bucket_start(first_bucket_ + static_cast<std::uint32_t>(i)));
}

float AgxView::curve(float inset_linear) const {
  if (!(inset_linear > 0.0f)) return 0.0f;  // also NaN
  const std::uint32_t bucket = bucket_of(inset_linear);
  if (bucket < first_bucket_) return 0.0f;  // below the encoding's black
  const std::uint32_t i = bucket - first_bucket_;
  if (i + 1 >= static_cast<std::uint32_t>(kEntries)) return 1.0f;  // past its white (and +inf)
  // Within a bucket the mantissa, and so x, is linear in the low 16 bits.
  const float f = static_cast<float>(std::bit_cast<std::uint32_t>(inset_linear) & 0xffffU) * (1.0f / 65536.0f);
  return table_[i] + f * (table_[i + 1] - table_[i]);
}

void AgxView::apply(const float exposed[3], float display_linear[3]) const {
  float x[3];  // NaN and negatives count as 0, +inf as very bright
  for (int c = 0; c < 3; ++c) x[c] = exposed[c] > 0.0f ? std::min(exposed[c], 1e30f) : 0.0f;
  const float mean = channel_mean(x);
  float curved[3];
  for (int c = 0; c < 3; ++c) curved[c] = curve(x[c] + kInset * (mean - x[c]));
  // The inset keeps the channel mean, so its exact inverse is (v - s m) / (1 - s).
  const float curved_mean = channel_mean(curved);
  for (int c = 0; c < 3; ++c)
    display_linear[c] = std::clamp((curved[c] - kInset * curved_mean) / (1.0f - kInset), 0.0f, 1.0f);
}

const AgxView& agx_view() {
  static const AgxView view;
  return view;
}

}  // namespace camanim
