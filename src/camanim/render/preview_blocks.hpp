// The preview integrator, rendered 4 x 4 pixels at a time with 16-wide packets:
// camera rays per sample, every sample shaded at its own hit, and the shadow,
// occlusion and emitter rays of the whole block traced as packets.
// Internal to the render module.
//
// Per sample: emission, the sky's ambient and glossy reflection, one
// ambient-occlusion ray and one emitter sample. Per punctual light, the samples
// of a pixel that hit the same surface (instance, primitive) share one shadow
// ray, cast from the first of them; each still weighs the light with its own
// BSDF and normal. So textures and edges stay antialiased by their samples
// while a light costs one shadow ray per surface and pixel, not per sample;
// only a shadow boundary inside a pixel is resolved by that one ray.
#pragma once

#include <array>

#include "camanim/render/pixel_kernel.hpp"
#include "camanim/render/ray_tracer.hpp"

namespace camanim::render {

inline constexpr int kBlockSize = 4;  // block edge in pixels: 16 lanes

// Renders every sample of the block whose top-left pixel is (x0, y0) into one
// SampleSums per lane (lane = (y - y0) * 4 + (x - x0); lanes outside the frame stay empty).
void shade_preview_block(const PixelKernel& kernel, int x0, int y0, std::array<SampleSums, kPacketSize>& sums);

}  // namespace camanim::render
