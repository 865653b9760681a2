// Canvas: a display-referred RGBA layer for overlays (paths, markers, labels),
// composited over a frame after its display transform (write_frame's overload).
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace camanim {

// Colours on a canvas are display-referred (sRGB-encoded, as they will look in
// the written file), unassociated RGBA in [0, 1].
using Colour = glm::vec4;

// Row 0 at the top. rgba is associated ("premultiplied") display-referred
// colour, 4 floats per pixel; transparent black where nothing is drawn.
// Pixel (i, j) covers [i, i+1] x [j, j+1], as for FrameCamera.
struct Canvas {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;

  Canvas() = default;
  Canvas(int width, int height);
  glm::vec4 at(int x, int y) const;  // premultiplied
};

// The font used for every label: DejaVu Sans (Debian's fonts-dejavu-core).
std::filesystem::path default_font();

struct StrokeStyle {
  double width = 2.0;  // pixels
  double dash = 0.0;   // pixels of each dash; 0 = solid
  double gap = 0.0;    // pixels between dashes
};

// Draws an anti-aliased polyline through `points` (continuous pixel
// coordinates); segment i (points[i] -> points[i+1]) has colour
// segment_colours[i] (so segment_colours.size() == points.size() - 1, or one
// colour for all). The stroke is one coverage mask, so joints and overlaps are
// not blended twice and a translucent stroke stays even. Dashes follow the
// polyline's length. A single point draws a round dot of the stroke width.
void draw_polyline(Canvas& canvas, std::span<const glm::dvec2> points, std::span<const Colour> segment_colours,
                   const StrokeStyle& style);
void draw_line(Canvas& canvas, glm::dvec2 a, glm::dvec2 b, const Colour& colour, const StrokeStyle& style);

void fill_circle(Canvas& canvas, glm::dvec2 centre, double radius, const Colour& colour);
void stroke_circle(Canvas& canvas, glm::dvec2 centre, double radius, const Colour& colour, double width);
// Axis-aligned box [x0, x1] x [y0, y1] in continuous pixel coordinates, anti-aliased edges.
void fill_rect(Canvas& canvas, glm::dvec2 corner0, glm::dvec2 corner1, const Colour& colour);

enum class TextAnchor { top_left, top_right, bottom_left, bottom_right, centre_left };

struct TextBox {
  glm::dvec2 corner0{0.0};  // top left, pixels
  glm::dvec2 corner1{0.0};  // bottom right
};

// Pixels between a label's text and its box edge: a quarter of the font size, at least 2.
int label_padding(int font_size);

// The box a label drawn with draw_label() would cover (text plus padding).
TextBox measure_label(std::string_view text, int font_size, glm::dvec2 anchor_point, TextAnchor anchor);

// Draws `text` (UTF-8, '\n' starts a new line) with OpenImageIO's render_text
// on a translucent dark box so it reads over any background, anchored at
// `anchor_point`. Returns the box covered. Throws InputError when the font
// cannot be loaded (install fonts-dejavu-core).
TextBox draw_label(Canvas& canvas, std::string_view text, int font_size, glm::dvec2 anchor_point, TextAnchor anchor,
                   const Colour& text_colour = Colour(1.0f), const Colour& box_colour = Colour(0.0f, 0.0f, 0.0f, 0.6f));

// Text alone, no box: baseline-left at `origin`.
void draw_text(Canvas& canvas, std::string_view text, int font_size, glm::dvec2 origin, const Colour& colour);

// Composites `top` over `bottom` (both premultiplied, same size): bottom = top + (1 - top.a) bottom.
void composite_over(Canvas& bottom, const Canvas& top);

}  // namespace camanim
