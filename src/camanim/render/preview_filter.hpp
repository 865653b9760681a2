// The preview's geometry-aware filter: a separable 7-tap cross-bilateral filter of
// each principal group's occlusion and sampled light over the pixels of the same
// surface, and the final colour from the raw sums and the filtered terms.
// Internal to the render module.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "camanim/render/preview_parts.hpp"

namespace camanim::render {

inline constexpr int kPreviewFilterRadius = 3;  // taps on each side, in each of the two passes

// Occlusion (w) and demodulated sampled light (xyz) of a principal group; w < 0
// marks them missing (no rays traced there, or no tap to filter from).
using PreviewTerms = glm::vec4;

// The first pass at (x, y): the raw terms of the row's taps (the frame's edge
// clips them; they must lie in `image`).
PreviewTerms filter_preview_row(const PreviewImage& image, int frame_width, int frame_height, int x, int y);

// The second pass at (x, y): `across` (the first pass, laid out as image.pixels)
// of the column's taps.
PreviewTerms filter_preview_column(const PreviewImage& image, const std::vector<PreviewTerms>& across, int frame_width,
                                   int frame_height, int x, int y);

// The pixel's colour and alpha from its raw sums and its principal group's filtered terms.
glm::vec4 compose_preview(const PreviewPixel& pixel, const PreviewTerms& filtered);

}  // namespace camanim::render
