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

// Halves a width x height image whose texel channel i of row y is row(y)[i]
// (`Row` gives a row as floats, into a scratch buffer if it must convert).
// The horizontal pass runs one source row at a time, into a row buffer, as
// the vertical pass needs it: no half-width copy of the whole image is made,
// and the sums are the same, in the same order, as filtering the whole image
// horizontally first.
template <typename Row>
FloatLevel downsample(int width, int height, const Row& row) {
  FloatLevel result{std::max(1, width / 2), std::max(1, height / 2), {}};
  const std::size_t out_row = static_cast<std::size_t>(result.width) * 4;
  result.rgba.assign(out_row * static_cast<std::size_t>(result.height), 0.0f);
  const auto x_taps = box_taps(width, result.width);
  const auto y_taps = box_taps(height, result.height);
  std::vector<float> source_scratch, wide(out_row);
  for (int y = 0; y < result.height; ++y)
    for (const Tap& y_tap : y_taps[static_cast<std::size_t>(y)]) {
      const float* in = row(y_tap.source, source_scratch);
      std::fill(wide.begin(), wide.end(), 0.0f);
      for (int x = 0; x < result.width; ++x)
        for (const Tap& tap : x_taps[static_cast<std::size_t>(x)])
          for (int c = 0; c < 4; ++c)
            wide[static_cast<std::size_t>(x) * 4 + static_cast<std::size_t>(c)] +=
                tap.weight * in[static_cast<std::size_t>(tap.source) * 4 + static_cast<std::size_t>(c)];
      float* out = &result.rgba[static_cast<std::size_t>(y) * out_row];
      for (std::size_t i = 0; i < out_row; ++i) out[i] += y_tap.weight * wide[i];
    }
  return result;
}

FloatLevel downsample(const FloatLevel& source) {
  const std::size_t row = static_cast<std::size_t>(source.width) * 4;
  return downsample(source.width, source.height,
                    [&](int y, std::vector<float>&) { return &source.rgba[static_cast<std::size_t>(y) * row]; });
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
  // The base level is decoded to floats a row at a time as the first halving reads it.
  const std::size_t base_row = static_cast<std::size_t>(base.width) * 4;
  const auto decoded_row = [&](int y, std::vector<float>& scratch) {
    scratch.resize(base_row);
    const std::uint8_t* in = &base.rgba[static_cast<std::size_t>(y) * base_row];
    for (std::size_t i = 0; i < base_row; ++i) scratch[i] = i % 4 == 3 ? static_cast<float>(in[i]) / 255.0f : decode[in[i]];
    return static_cast<const float*>(scratch.data());
  };
  FloatLevel current;
  const int levels = mip_level_count(base.width, base.height);
  for (int k = 1; k < levels; ++k) {
    current = k == 1 ? downsample(base.width, base.height, decoded_row) : downsample(current);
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
