// Overlay drawing. Text goes through OpenImageIO's render_text. Lines, dots
// and boxes use the small coverage rasteriser below instead of OIIO's
// render_line/render_box: those draw 1-pixel aliased lines without width or
// dashes, which are unreadable over a rendered frame at 1280x720 and up.
#include "camanim/image/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "camanim/base/errors.hpp"

namespace camanim {

namespace {


// Premultiplied "over" of an unassociated colour with extra coverage onto one pixel.
void blend_pixel(Canvas& canvas, int x, int y, const Colour& colour, float coverage) {
  const float alpha = colour.a * coverage;
  if (alpha <= 0.0f) return;
  float* p = &canvas.rgba[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(canvas.width) +
                               static_cast<std::size_t>(x))];
  p[0] = colour.r * alpha + (1.0f - alpha) * p[0];
  p[1] = colour.g * alpha + (1.0f - alpha) * p[1];
  p[2] = colour.b * alpha + (1.0f - alpha) * p[2];
  p[3] = alpha + (1.0f - alpha) * p[3];
}

// Integer pixel range [begin, end) covering [lower, upper], clamped to [0, size).
std::pair<int, int> pixel_range(double lower, double upper, int size) {
  const double begin = std::clamp(std::floor(lower), 0.0, static_cast<double>(size));
  const double end = std::clamp(std::ceil(upper), 0.0, static_cast<double>(size));
  return {static_cast<int>(begin), static_cast<int>(end)};
}

// Coverage of a pixel whose centre lies `distance` from the edge of a shape,
// negative inside: a 1-pixel linear ramp centred on the edge.
float edge_coverage(double signed_distance) {
  return static_cast<float>(std::clamp(0.5 - signed_distance, 0.0, 1.0));
}

// Dash factor at arc length s along the stroke: 1 inside a dash, 0 in a gap,
// a 1-pixel ramp at the dash ends.
float dash_coverage(double s, const StrokeStyle& style) {
  if (style.dash <= 0.0 || style.gap <= 0.0) return 1.0f;
  const double period = style.dash + style.gap;
  const double phase = s - period * std::floor(s / period);
  if (phase < style.dash) return edge_coverage(-std::min(phase, style.dash - phase));
  return edge_coverage(std::min(phase - style.dash, period - phase));
}

std::string font_name() { return default_font().string(); }

OIIO::ROI checked_text_size(std::string_view text, int font_size) {
  const OIIO::ROI size = OIIO::ImageBufAlgo::text_size(text, font_size, font_name());
  if (!size.defined()) {
    OIIO::geterror();  // clear OIIO's per-thread message
    throw InputError(located_message(font_name(), "", "cannot load the font for overlay labels (install fonts-dejavu-core)"));
  }
  return size;
}

}  // namespace

Canvas::Canvas(int w, int h)
    : width(w), height(h), rgba(4 * static_cast<std::size_t>(std::max(w, 0)) * static_cast<std::size_t>(std::max(h, 0)), 0.0f) {}

glm::vec4 Canvas::at(int x, int y) const {
  const float* p = &rgba[4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x))];
  return {p[0], p[1], p[2], p[3]};
}

std::filesystem::path default_font() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

void draw_polyline(Canvas& canvas, std::span<const glm::dvec2> points, std::span<const Colour> segment_colours,
                   const StrokeStyle& style) {
  if (points.empty() || segment_colours.empty()) return;
  const double radius = std::max(style.width, 1.0) * 0.5;
  // A lone point is a zero-length segment: a round dot.
  const std::vector<glm::dvec2> path =
      points.size() == 1 ? std::vector<glm::dvec2>{points[0], points[0]} : std::vector<glm::dvec2>(points.begin(), points.end());
  const std::size_t segments = path.size() - 1;

  glm::dvec2 lower(std::numeric_limits<double>::infinity()), upper(-std::numeric_limits<double>::infinity());
  for (const glm::dvec2& p : path) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
  }
  const auto [x_begin, x_end] = pixel_range(lower.x - radius - 1.0, upper.x + radius + 1.0, canvas.width);
  const auto [y_begin, y_end] = pixel_range(lower.y - radius - 1.0, upper.y + radius + 1.0, canvas.height);
  if (x_begin >= x_end || y_begin >= y_end) return;

  // One coverage mask for the whole stroke (max over segments), then one blend per pixel.
  const int mask_width = x_end - x_begin;
  std::vector<float> coverage(static_cast<std::size_t>(mask_width) * static_cast<std::size_t>(y_end - y_begin), 0.0f);
  std::vector<std::uint32_t> owner(coverage.size(), 0);
  double arc_length = 0.0;
  for (std::size_t i = 0; i < segments; ++i) {
    const glm::dvec2 a = path[i], b = path[i + 1];
    const glm::dvec2 ab = b - a;
    const double length_squared = glm::dot(ab, ab);
    const auto [sx0, sx1] = pixel_range(std::min(a.x, b.x) - radius - 1.0, std::max(a.x, b.x) + radius + 1.0, canvas.width);
    const auto [sy0, sy1] = pixel_range(std::min(a.y, b.y) - radius - 1.0, std::max(a.y, b.y) + radius + 1.0, canvas.height);
    for (int y = sy0; y < sy1; ++y) {
      for (int x = sx0; x < sx1; ++x) {
        const glm::dvec2 centre(x + 0.5, y + 0.5);
        const double u = length_squared > 0.0 ? std::clamp(glm::dot(centre - a, ab) / length_squared, 0.0, 1.0) : 0.0;
        const double distance = glm::length(centre - (a + u * ab));
        float c = edge_coverage(distance - radius);
        if (c <= 0.0f) continue;
        c *= dash_coverage(arc_length + u * std::sqrt(length_squared), style);
        const std::size_t m = static_cast<std::size_t>(y - y_begin) * static_cast<std::size_t>(mask_width) +
                              static_cast<std::size_t>(x - x_begin);
        if (c > coverage[m]) {
          coverage[m] = c;
          owner[m] = static_cast<std::uint32_t>(i);
        }
      }
    }
    arc_length += std::sqrt(length_squared);
  }
  for (int y = y_begin; y < y_end; ++y) {
    for (int x = x_begin; x < x_end; ++x) {
      const std::size_t m = static_cast<std::size_t>(y - y_begin) * static_cast<std::size_t>(mask_width) +
                            static_cast<std::size_t>(x - x_begin);
      if (coverage[m] <= 0.0f) continue;
      const std::size_t colour_index = segment_colours.size() == 1 ? 0 : std::min<std::size_t>(owner[m], segment_colours.size() - 1);
      blend_pixel(canvas, x, y, segment_colours[colour_index], coverage[m]);
    }
  }
}

void draw_line(Canvas& canvas, glm::dvec2 a, glm::dvec2 b, const Colour& colour, const StrokeStyle& style) {
  const glm::dvec2 points[] = {a, b};
  draw_polyline(canvas, points, std::span<const Colour>(&colour, 1), style);
}

void fill_circle(Canvas& canvas, glm::dvec2 centre, double radius, const Colour& colour) {
  const auto [x0, x1] = pixel_range(centre.x - radius - 1.0, centre.x + radius + 1.0, canvas.width);
  const auto [y0, y1] = pixel_range(centre.y - radius - 1.0, centre.y + radius + 1.0, canvas.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      blend_pixel(canvas, x, y, colour, edge_coverage(glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre) - radius));
}

void stroke_circle(Canvas& canvas, glm::dvec2 centre, double radius, const Colour& colour, double width) {
  const double outer = radius + width * 0.5;
  const auto [x0, x1] = pixel_range(centre.x - outer - 1.0, centre.x + outer + 1.0, canvas.width);
  const auto [y0, y1] = pixel_range(centre.y - outer - 1.0, centre.y + outer + 1.0, canvas.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const double distance = std::abs(glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre) - radius);
      blend_pixel(canvas, x, y, colour, edge_coverage(distance - width * 0.5));
    }
}

void fill_rect(Canvas& canvas, glm::dvec2 corner0, glm::dvec2 corner1, const Colour& colour) {
  const glm::dvec2 lower = glm::min(corner0, corner1), upper = glm::max(corner0, corner1);
  const auto [x0, x1] = pixel_range(lower.x - 1.0, upper.x + 1.0, canvas.width);
  const auto [y0, y1] = pixel_range(lower.y - 1.0, upper.y + 1.0, canvas.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      // Exact area of the pixel inside the box (separable).
      const double cover_x = std::clamp(std::min(upper.x, x + 1.0) - std::max(lower.x, double(x)), 0.0, 1.0);
      const double cover_y = std::clamp(std::min(upper.y, y + 1.0) - std::max(lower.y, double(y)), 0.0, 1.0);
      blend_pixel(canvas, x, y, colour, static_cast<float>(cover_x * cover_y));
    }
}

int label_padding(int font_size) { return std::max(2, font_size / 4); }

TextBox measure_label(std::string_view text, int font_size, glm::dvec2 anchor_point, TextAnchor anchor) {
  const OIIO::ROI size = checked_text_size(text, font_size);
  const int padding = label_padding(font_size);
  const glm::dvec2 extent(size.width() + 2 * padding, size.height() + 2 * padding);
  glm::dvec2 corner = anchor_point;
  switch (anchor) {
    case TextAnchor::top_left: break;
    case TextAnchor::top_right: corner.x -= extent.x; break;
    case TextAnchor::bottom_left: corner.y -= extent.y; break;
    case TextAnchor::bottom_right: corner -= extent; break;
    case TextAnchor::centre_left: corner.y -= extent.y * 0.5; break;
  }
  corner = glm::round(corner);
  return {corner, corner + extent};
}

TextBox draw_label(Canvas& canvas, std::string_view text, int font_size, glm::dvec2 anchor_point, TextAnchor anchor,
                   const Colour& text_colour, const Colour& box_colour) {
  const TextBox box = measure_label(text, font_size, anchor_point, anchor);
  fill_rect(canvas, box.corner0, box.corner1, box_colour);
  const OIIO::ROI size = checked_text_size(text, font_size);
  // text_size() is relative to the first baseline's left end.
  draw_text(canvas, text, font_size,
            box.corner0 + glm::dvec2(label_padding(font_size) - size.xbegin, label_padding(font_size) - size.ybegin), text_colour);
  return box;
}

void draw_text(Canvas& canvas, std::string_view text, int font_size, glm::dvec2 origin, const Colour& colour) {
  if (canvas.width <= 0 || canvas.height <= 0) return;
  const OIIO::ROI size = checked_text_size(text, font_size);  // a missing font fails with our message, not OIIO's
  // Text wholly or partly off the canvas is clipped here: OIIO 2.4 asserts
  // when a glyph's rows fall outside a wrapped buffer.
  const int x = static_cast<int>(std::lround(origin.x)), y = static_cast<int>(std::lround(origin.y));
  if (x + size.xbegin < 0 || y + size.ybegin < 0 || x + size.xend > canvas.width || y + size.yend > canvas.height) {
    Canvas scratch(canvas.width + 2 * size.width() + 2, canvas.height + 2 * size.height() + 2);
    const int pad_x = size.width() + 1, pad_y = size.height() + 1;
    if (x + size.xend <= 0 || y + size.yend <= 0 || x + size.xbegin >= canvas.width || y + size.ybegin >= canvas.height) return;
    draw_text(scratch, text, font_size, {x + pad_x, y + pad_y}, colour);
    Canvas visible(canvas.width, canvas.height);
    for (int row = 0; row < canvas.height; ++row)
      std::copy_n(&scratch.rgba[4 * (static_cast<std::size_t>(row + pad_y) * static_cast<std::size_t>(scratch.width) + static_cast<std::size_t>(pad_x))],
                  4 * static_cast<std::size_t>(canvas.width),
                  &visible.rgba[4 * static_cast<std::size_t>(row) * static_cast<std::size_t>(canvas.width)]);
    composite_over(canvas, visible);
    return;
  }
  // Wraps the canvas memory: render_text does an "over" of the glyph coverage
  // times the colour, which on premultiplied RGBA is exactly premultiplied over.
  const OIIO::ImageSpec spec(canvas.width, canvas.height, 4, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buffer(spec, canvas.rgba.data());
  const float colour_values[4] = {colour.r, colour.g, colour.b, colour.a};
  if (!OIIO::ImageBufAlgo::render_text(buffer, x, y, text, font_size, font_name(), colour_values)) {
    const std::string message = buffer.geterror();
    throw InputError(located_message(font_name(), "", "cannot draw text: " + message));
  }
}

void composite_over(Canvas& bottom, const Canvas& top) {
  if (bottom.rgba.size() != top.rgba.size()) throw InternalError("composite_over: canvas sizes differ");
  for (std::size_t p = 0; p < bottom.rgba.size(); p += 4) {
    const float keep = 1.0f - top.rgba[p + 3];
    for (std::size_t c = 0; c < 4; ++c) bottom.rgba[p + c] = top.rgba[p + c] + keep * bottom.rgba[p + c];
  }
}

}  // namespace camanim
