// Filtered texture lookups over a footprint: the level of detail from the UV
// derivatives, trilinear mip filtering and up to kMaxAnisotropy probes along
// the footprint's major axis, with the glTF sampler's wrap, minFilter and
// magFilter. Mip pyramids are built once per scene (image/mip_pyramid.hpp).
// Internal to the render module.
#pragma once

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

// The mip pyramids of a scene's images, in the colour spaces its material
// slots read them (sRGB for base colour and emissive, raw for the rest).
class TextureSet {
 public:
  explicit TextureSet(const Scene& scene);
  TextureSet(const TextureSet&) = delete;
  TextureSet& operator=(const TextureSet&) = delete;

  // RGBA in [0, 1] (linear when `srgb`) at `uv` (already transformed by
  // KHR_texture_transform, as is `footprint`). White for an image without texels.
  glm::vec4 sample(const TextureRef& ref, glm::vec2 uv, const UvFootprint& footprint, bool srgb) const;

 private:
  std::vector<MipPyramid> srgb_, raw_;  // per image; empty where no slot reads it that way
};

}  // namespace camanim::render
