// The preview integrator, rendered 4 x 4 pixels at a time with 16-wide packets,
// then a geometry-aware filter of its ambient-occlusion and emitter terms.
// Internal to the render module.
//
// Visibility is supersampled, lighting is not: every camera sample resolves its
// own surface (so textures and edges stay antialiased), and the samples of a
// pixel that land on one surface (same primitive, nearly the same plane) form a
// group that is lit once, with the group's mean material and normal. Per group:
// emission, the sky's ambient and glossy reflection, one ambient-occlusion ray,
// one emitter sample, and one shadow ray per strong punctual light plus one for
// the weak rest. For each pixel's principal group (most samples) the occlusion
// ray (and on rough dielectrics the emitter and weak-light rays) is traced on a
// checkerboard (one stratified 8-point set per block) and averaged over
// neighbouring pixels of the same surface (a separable 7-tap cross-bilateral
// filter on position and normal), so a pixel sees about as many of those rays
// as its neighbourhood. docs/rendering.md has the details.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "camanim/image/frame_buffer.hpp"
#include "camanim/render/pixel_kernel.hpp"

namespace camanim::render {

inline constexpr int kBlockSize = 4;  // block edge in pixels: 16 lanes

struct PreviewCounts {
  std::uint64_t rays = 0;
  std::uint64_t nonfinite = 0;
};

// Renders the preview integrator's colour and alpha into buffer.rgba (sized by the caller).
PreviewCounts render_preview(const PixelKernel& kernel, FrameBuffer& buffer);

// One pixel exactly as render_preview() computes it (renders its filter's neighbourhood).
glm::vec4 render_preview_pixel(const PixelKernel& kernel, int x, int y);

}  // namespace camanim::render
