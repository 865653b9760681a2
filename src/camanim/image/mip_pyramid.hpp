// Mip levels of a decoded texture, built once at load time so that lookups can
// be filtered over their footprint (trilinear and anisotropic, render/texture_sampler).
#pragma once

#include <cstdint>
#include <vector>

#include "camanim/image/texture_image.hpp"

namespace camanim {

// One level: 8-bit RGBA texels, row 0 at the top, as in TextureImage.
struct MipLevel {
  int width = 0;
  int height = 0;
  const std::uint8_t* rgba = nullptr;  // width * height * 4
};

// Level 0 is the texture itself; level k + 1 halves level k (sizes rounded
// down, never below 1) down to 1 x 1. Each texel of a coarser level is the
// area-weighted box average of the level-0 texels it covers (exact for odd
// sizes), computed in float from the level above and rounded to 8 bits once.
// When `srgb`, colour is averaged in linear light and stored sRGB-encoded again
// (alpha is linear), so distant colour textures keep their mean brightness.
class MipPyramid {
 public:
  MipPyramid() = default;
  // Keeps a pointer to `base`, which must outlive the pyramid and stay unchanged.
  MipPyramid(const TextureImage& base, bool srgb);

  int level_count() const { return base_ ? 1 + static_cast<int>(coarser_.size()) : 0; }
  // `level` in [0, level_count()).
  MipLevel level(int level) const;

 private:
  struct Level {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
  };
  const TextureImage* base_ = nullptr;
  std::vector<Level> coarser_;  // levels 1, 2, ...
};

// The number of levels a width x height texture gets: 1 + floor(log2(max(w, h))).
int mip_level_count(int width, int height);

}  // namespace camanim
