#include "camanim/overlay/contact_sheet.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/base/errors.hpp"
#include "camanim/overlay/path_overlay.hpp"

namespace camanim {

std::vector<int> contact_sheet_frames(int frame_count, int every, int target_tiles) {
  std::vector<int> frames;
  if (frame_count <= 0) return frames;
  const int step = every > 0 ? every : std::max(1, static_cast<int>(std::ceil(frame_count / static_cast<double>(std::max(1, target_tiles)))));
  for (int frame = 0; frame < frame_count; frame += step) frames.push_back(frame);
  if (frames.back() != frame_count - 1 && every <= 0) frames.push_back(frame_count - 1);
  return frames;
}

ContactSheet build_contact_sheet(const std::vector<int>& frames, const std::function<FrameBuffer(int)>& render_thumbnail,
                                 const std::function<double(int)>& frame_time, const ContactSheetLayout& layout,
                                 const std::vector<std::string>& caption) {
  const int columns = std::max(1, std::min(layout.columns, static_cast<int>(frames.size())));
  const int rows = static_cast<int>((frames.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns));
  const int header = layout.header_height > 0 ? layout.header_height
                                              : static_cast<int>(caption.size()) * layout.font_size * 3 / 2 + 3 * layout.gap;
  ContactSheet sheet;
  FrameBuffer& image = sheet.image;
  image.width = columns * layout.tile_width + (columns + 1) * layout.gap;
  image.height = header + rows * layout.tile_height + (rows + 1) * layout.gap;
  image.rgba.assign(4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), 0.0f);
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
    image.rgba[p] = image.rgba[p + 1] = image.rgba[p + 2] = 0.012f;  // dark grey, linear
    image.rgba[p + 3] = 1.0f;
  }
  sheet.labels = Canvas(image.width, image.height);

  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int column = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    const int x0 = layout.gap + column * (layout.tile_width + layout.gap);
    const int y0 = header + layout.gap + row * (layout.tile_height + layout.gap);
    const FrameBuffer tile = render_thumbnail(frames[i]);
    if (tile.width != layout.tile_width || tile.height != layout.tile_height)
      throw InternalError("build_contact_sheet: thumbnail size differs from the layout");
    for (int y = 0; y < tile.height; ++y) {
      for (int x = 0; x < tile.width; ++x) {
        const float* in = &tile.rgba[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(tile.width) + static_cast<std::size_t>(x))];
        float* out = &image.rgba[4 * (static_cast<std::size_t>(y0 + y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x0 + x))];
        const float keep = 1.0f - std::clamp(in[3], 0.0f, 1.0f);  // premultiplied over the background
        for (int c = 0; c < 3; ++c) out[c] = in[c] + keep * out[c];
      }
    }
    const std::string label = "frame " + std::to_string(frames[i]) + "   " + format_fixed(frame_time(frames[i]), 2) + " s";
    draw_label(sheet.labels, label, layout.font_size, {x0 + 4.0, y0 + layout.tile_height - 4.0}, TextAnchor::bottom_left);
  }
  std::string text;
  for (const std::string& line : caption) text += (text.empty() ? "" : "\n") + line;
  if (!text.empty())
    draw_label(sheet.labels, text, layout.font_size, {static_cast<double>(layout.gap), static_cast<double>(layout.gap)},
               TextAnchor::top_left, Colour(1.0f), Colour(0.0f, 0.0f, 0.0f, 0.0f));
  return sheet;
}

}  // namespace camanim
