// Filtered texture lookups over a footprint: the level of detail from the UV
// derivatives, trilinear mip filtering and up to kMaxAnisotropy probes along
// the footprint's major axis, with the glTF sampler's wrap, minFilter and
// magFilter. Mip pyramids are built once per scene (image/mip_pyramid.hpp).
// Internal to the render module.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/image/mip_pyramid.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim::render {

// How a texture coordinate changes along a lookup's two footprint axes (UV units).
// Zero: a point lookup at level 0 with the magnification filter.
inline constexpr int kMaxAnisotropy = 8;

struct UvFootprint {
  glm::vec2 d_dx{0.0f}, d_dy{0.0f};
  int max_anisotropy = kMaxAnisotropy;  // 1: one (trilinear) probe
};

// What a footprint given in level-0 texels asks for. As GPUs do (OpenGL 4.6
// 8.14 and EXT_texture_filter_anisotropic): N = min(ceil(major / minor),
// max_anisotropy, ceil(major)) probes spaced along the major axis, each at the
// level whose texels are major / N wide: lod = log2(major / N), at least 0.
struct LodChoice {
  float lod = 0.0f;
  int probes = 1;
  glm::vec2 major_axis{0.0f};  // texels of level 0; the probes span it, centred on the lookup
  bool magnified = true;       // the footprint is at most one texel: magFilter applies
};
LodChoice choose_lod(glm::vec2 dx_texels, glm::vec2 dy_texels, int max_anisotropy = kMaxAnisotropy);

// Which texels a filtered lookup reads and with what weights, apart from the
// texels themselves: every texture of the same size read with the same sampler
// at the same UV and footprint reads the same places (a material's base colour,
// metallic-roughness and normal maps usually do), so one plan serves them all.
struct TexelPlan {
  // One nearest or bilinear read of one level: texel indices (y * width + x)
  // of the 2 x 2 corners, top-left, top-right, bottom-left, bottom-right.
  struct Read {
    int level = 0;
    std::array<std::uint32_t, 4> texels{};
    float tx = 0.0f, ty = 0.0f;
    bool nearest = false;
  };
  // A lookup at a continuous level: the finer level's read blended towards the coarser one.
  struct Probe {
    Read sharp, coarse;
    float blend = 0.0f;  // <= 0: the sharp read alone
  };
  bool white = false;  // an image without texels
  int probes = 1;      // > 1: the probes are averaged (anisotropic filtering)
  std::array<Probe, kMaxAnisotropy> probe{};
};

// The mip pyramids of a scene's images, in the colour spaces its material
// slots read them (sRGB for base colour and emissive, raw for the rest).
class TextureSet {
 public:
  explicit TextureSet(const Scene& scene);
  TextureSet(const TextureSet&) = delete;
  TextureSet& operator=(const TextureSet&) = delete;

  // RGBA in [0, 1] (linear when `srgb`) at `uv` (already transformed by
  // KHR_texture_transform, as is `footprint`). White for an image without texels.
  // The same as read(ref, plan(ref, uv, footprint), srgb).
  glm::vec4 sample(const TextureRef& ref, glm::vec2 uv, const UvFootprint& footprint, bool srgb) const;

  TexelPlan plan(const TextureRef& ref, glm::vec2 uv, const UvFootprint& footprint) const;
  // `plan` made for `ref` or for a texture that shares_plan with it.
  glm::vec4 read(const TextureRef& ref, const TexelPlan& plan, bool srgb) const;
  // Whether a and b, looked up at the same UV and footprint, read the same texels:
  // images of one size, the same wrap, filter and mipmap modes, TEXCOORD set and transform.
  bool shares_plan(const TextureRef& a, const TextureRef& b) const;

 private:
  const MipPyramid& pyramid(const TextureRef& ref, bool srgb) const;  // empty (level_count 0) without texels

  std::vector<MipPyramid> srgb_, raw_;  // per image; empty where no slot reads it that way
};

}  // namespace camanim::render
