#include "camanim/image/mip_pyramid.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "camanim/image/srgb.hpp"

namespace camanim {

namespace {

// A source texel and the share of a destination texel it covers.
struct Tap {
  int source;
  float weight;
};

// Box filter from `from` texels to `to` (<= from): destination i covers the
// source interval [i * from / to, (i + 1) * from / to), each source texel
// weighted by how much of it lies inside; the weights of a destination sum to 1.
std::vector<std::vector<Tap>> box_taps(int from, int to) {
  std::vector<std::vector<Tap>> taps(static_cast<std::size_t>(to));
  const double ratio = static_cast<double>(from) / to;
  for (int i = 0; i < to; ++i) {
    const double begin = i * ratio, end = (i + 1) * ratio;
    for (int s = static_cast<int>(std::floor(begin)); s < static_cast<int>(std::ceil(end)) && s < from; ++s) {
      const double covered = std::min(end, s + 1.0) - std::max(begin, static_cast<double>(s));
      if (covered > 0.0) taps[static_cast<std::size_t>(i)].push_back({s, static_cast<float>(covered / ratio)});
    }
  }
  return taps;
}

// Float RGBA image, linear light for colour when the pyramid is sRGB.
struct FloatLevel {
  int width = 0, height = 0;
  std::vector<float> rgba;
};

FloatLevel downsample(const FloatLevel& source) {
  FloatLevel wide{std::max(1, source.width / 2), source.height, {}};
  wide.rgba.assign(static_cast<std::size_t>(wide.width) * static_cast<std::size_t>(wide.height) * 4, 0.0f);
  const auto x_taps = box_taps(source.width, wide.width);
  for (int y = 0; y < source.height; ++y)
    for (int x = 0; x < wide.width; ++x) {
      float* out = &wide.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(wide.width) + static_cast<std::size_t>(x)) * 4];
      for (const Tap& tap : x_taps[static_cast<std::size_t>(x)]) {
        const float* in = &source.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(source.width) +
                                        static_cast<std::size_t>(tap.source)) * 4];
        for (int c = 0; c < 4; ++c) out[c] += tap.weight * in[c];
      }
    }
  FloatLevel result{wide.width, std::max(1, source.height / 2), {}};
  result.rgba.assign(static_cast<std::size_t>(result.width) * static_cast<std::size_t>(result.height) * 4, 0.0f);
  const auto y_taps = box_taps(source.height, result.height);
  const std::size_t row = static_cast<std::size_t>(result.width) * 4;
  for (int y = 0; y < result.height; ++y)
    for (const Tap& tap : y_taps[static_cast<std::size_t>(y)]) {
      float* out = &result.rgba[static_cast<std::size_t>(y) * row];
      const float* in = &wide.rgba[static_cast<std::size_t>(tap.source) * row];
      for (std::size_t i = 0; i < row; ++i) out[i] += tap.weight * in[i];
    }
  return result;
}

std::uint8_t quantize(float value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

int mip_level_count(int width, int height) {
  int levels = 1;
  for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
  return levels;
}

MipPyramid::MipPyramid(const TextureImage& base, bool srgb) : base_(&base) {
  if (base.width <= 0 || base.height <= 0) return;
  std::array<float, 256> decode{};
  for (int i = 0; i < 256; ++i)
    decode[static_cast<std::size_t>(i)] = srgb ? srgb_eotf(static_cast<float>(i) / 255.0f) : static_cast<float>(i) / 255.0f;
  FloatLevel current{base.width, base.height, {}};
  current.rgba.resize(base.rgba.size());
  for (std::size_t i = 0; i < base.rgba.size(); ++i)
    current.rgba[i] = i % 4 == 3 ? static_cast<float>(base.rgba[i]) / 255.0f : decode[base.rgba[i]];
  const int levels = mip_level_count(base.width, base.height);
  for (int k = 1; k < levels; ++k) {
    current = downsample(current);
    Level level{current.width, current.height, std::vector<std::uint8_t>(current.rgba.size())};
    for (std::size_t i = 0; i < current.rgba.size(); ++i) {
      const float value = current.rgba[i];
      level.rgba[i] = quantize(srgb && i % 4 != 3 ? srgb_oetf(value) : value);
    }
    coarser_.push_back(std::move(level));
  }
}

MipLevel MipPyramid::level(int level) const {
  if (level == 0) return {base_->width, base_->height, base_->rgba.data()};
  const Level& coarser = coarser_[static_cast<std::size_t>(level - 1)];
  return {coarser.width, coarser.height, coarser.rgba.data()};
}

}  // namespace camanim
