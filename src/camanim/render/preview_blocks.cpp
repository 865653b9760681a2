#include "camanim/render/preview_blocks.hpp"

#include <algorithm>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "camanim/render/preview_filter.hpp"
#include "camanim/render/preview_parts.hpp"

namespace camanim::render {

namespace {

// Raw pixels of every block that meets [x_begin, x_end) x [y_begin, y_end) (clipped to the frame).
PreviewImage shade_region(const PixelKernel& kernel, int x_begin, int y_begin, int x_end, int y_end, PreviewCounts& counts) {
  const FrameCamera& camera = kernel.camera();
  PreviewImage image;
  image.x0 = std::max(0, x_begin) / kBlockSize * kBlockSize;
  image.y0 = std::max(0, y_begin) / kBlockSize * kBlockSize;
  const int x1 = std::min(camera.width, (std::min(camera.width, x_end) + kBlockSize - 1) / kBlockSize * kBlockSize);
  const int y1 = std::min(camera.height, (std::min(camera.height, y_end) + kBlockSize - 1) / kBlockSize * kBlockSize);
  image.width = x1 - image.x0;
  image.height = y1 - image.y0;
  image.pixels.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), PreviewPixel{});
  for (int by = image.y0; by < y1; by += kBlockSize)
    for (int bx = image.x0; bx < x1; bx += kBlockSize) shade_preview_block(kernel, bx, by, image, counts);
  return image;
}

}  // namespace

PreviewCounts render_preview(const PixelKernel& kernel, FrameBuffer& buffer) {
  const FrameCamera& camera = kernel.camera();
  const int width = camera.width, height = camera.height;
  // Reused between frames (about 100 bytes a pixel): allocating them anew costs page faults every frame.
  // (Named through references: a lambda running on a worker thread would see that thread's own thread_local.)
  thread_local PreviewImage image_storage;
  thread_local std::vector<PreviewTerms> across_storage;
  PreviewImage& image = image_storage;
  std::vector<PreviewTerms>& across = across_storage;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));  // each block resets its pixels
  constexpr int kTile = 16;
  const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
  std::vector<PreviewCounts> tile_counts(static_cast<std::size_t>(tiles_x * tiles_y));
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& range) {
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      const int tx = (tile % tiles_x) * kTile, ty = (tile / tiles_x) * kTile;
      for (int by = ty; by < std::min(ty + kTile, height); by += kBlockSize)
        for (int bx = tx; bx < std::min(tx + kTile, width); bx += kBlockSize)
          shade_preview_block(kernel, bx, by, image, tile_counts[static_cast<std::size_t>(tile)]);
    }
  });
  across.resize(image.pixels.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, height, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < width; ++x)
        if (image.at(x, y).members > 0) across[image.index(x, y)] = filter_preview_row(image, width, height, x, y);
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, height, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < width; ++x) {
        const PreviewPixel& pixel = image.at(x, y);
        PreviewTerms filtered(0.0f);
        if (pixel.members > 0) filtered = filter_preview_column(image, across, width, height, x, y);
        const glm::vec4 rgba = compose_preview(pixel, filtered);
        const std::size_t index = image.index(x, y) * 4;
        for (int c = 0; c < 4; ++c) buffer.rgba[index + static_cast<std::size_t>(c)] = rgba[c];
      }
  });
  PreviewCounts counts;
  for (const PreviewCounts& tile : tile_counts) {
    counts.rays += tile.rays;
    counts.nonfinite += tile.nonfinite;
  }
  return counts;
}

glm::vec4 render_preview_pixel(const PixelKernel& kernel, int x, int y) {
  const FrameCamera& camera = kernel.camera();
  PreviewCounts counts;
  const PreviewImage image = shade_region(kernel, x - kPreviewFilterRadius, y - kPreviewFilterRadius,
                                          x + kPreviewFilterRadius + 1, y + kPreviewFilterRadius + 1, counts);
  const PreviewPixel& pixel = image.at(x, y);
  PreviewTerms filtered(0.0f);
  if (pixel.members > 0) {
    // The column pass reads the row pass at (x, y - r) ... (x, y + r) only.
    std::vector<PreviewTerms> across(image.pixels.size(), PreviewTerms(0.0f, 0.0f, 0.0f, -1.0f));
    for (int ty = std::max(0, y - kPreviewFilterRadius); ty <= std::min(camera.height - 1, y + kPreviewFilterRadius); ++ty)
      across[image.index(x, ty)] = filter_preview_row(image, camera.width, camera.height, x, ty);
    filtered = filter_preview_column(image, across, camera.width, camera.height, x, y);
  }
  return compose_preview(pixel, filtered);
}

}  // namespace camanim::render
