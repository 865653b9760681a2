#include "camanim/overlay/overview_annotations.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/overlay/path_overlay.hpp"

namespace camanim {

namespace {

const Colour kOutline(0.0f, 0.0f, 0.0f, 0.6f);
const Colour kPanel(0.0f, 0.0f, 0.0f, 0.6f);
const Colour kText(1.0f);
const Colour kFlagged(1.0f, 0.1f, 0.1f, 1.0f);

// The text's own size, without the label padding.
glm::dvec2 text_size(const std::string& text, int font_size) {
  const TextBox box = measure_label(text, font_size, {0.0, 0.0}, TextAnchor::top_left);
  return box.corner1 - box.corner0 - glm::dvec2(2.0 * label_padding(font_size));
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

// Decimals that show `value` (a round length) exactly: 0 for 1 and above, 1 for 0.5, 2 for 0.02.
int decimals_of(double value) { return value >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(value) - 1e-9)); }

}  // namespace

OverlayMetrics overlay_metrics(int height, int font_size, double path_width) {
  OverlayMetrics metrics;
  // About 42 lines of text fit the height; below 8 pixels DejaVu Sans stops being legible.
  metrics.font_size = font_size > 0 ? font_size : std::max(8, static_cast<int>(std::lround(height / 42.0)));
  metrics.gap = std::max(3.0, 0.6 * metrics.font_size);
  metrics.path_width = path_width > 0.0 ? path_width : std::max(1.5, height / 240.0);
  metrics.marker_radius = std::max(3.0, metrics.font_size * 0.38);
  return metrics;
}

std::vector<std::string> pack_caption(const std::vector<std::string>& items, int font_size, double max_width, int max_lines) {
  for (std::size_t first = 0; first < items.size(); ++first) {
    std::vector<std::string> lines;
    for (std::size_t i = first; i < items.size(); ++i) {
      const std::string longer = lines.empty() ? items[i] : lines.back() + "  |  " + items[i];
      if (!lines.empty() && text_size(longer, font_size).x <= max_width) lines.back() = longer;
      else lines.push_back(items[i]);
    }
    if (static_cast<int>(lines.size()) <= max_lines || first + 1 == items.size()) return lines;
  }
  return {};
}

TextBox draw_caption(Canvas* canvas, const std::vector<std::string>& lines, const OverlayMetrics& metrics) {
  if (lines.empty()) return {};
  const glm::dvec2 corner(metrics.gap, metrics.gap);
  if (!canvas) return measure_label(join(lines), metrics.font_size, corner, TextAnchor::top_left);
  return draw_label(*canvas, join(lines), metrics.font_size, corner, TextAnchor::top_left);
}

TextBox draw_legend(Canvas* canvas, int width, int height, const PathPlot& plot, ColourBy by, const LengthUnit& unit,
                    bool flagged, const OverlayMetrics& metrics) {
  const int font = metrics.font_size;
  const double pad = 0.6 * font, line = 1.35 * font, swatch = 2.5 * font;
  const bool by_speed = by == ColourBy::speed;
  const double top_value = by_speed ? plot.max_speed : plot.duration;
  const int decimals = top_value >= 100.0 ? 0 : top_value >= 10.0 ? 1 : 2;
  const std::string title = by_speed ? "speed (" + speed_unit(unit) + ")" : "time (s)";
  const std::string low = "0", high = format_fixed(top_value, decimals);
  const std::vector<std::pair<std::string, int>> styles = {{"visible", 0}, {"hidden", 1}};
  // Widths of each row, measured: the box fits its longest row.
  const double bar = 8.0 * font;
  const double swatch_gap = 0.5 * font + metrics.path_width;  // the outline's round cap reaches past the swatch
  const double bar_row = text_size(low, font).x + pad + bar + pad + text_size(high, font).x;
  double style_row = 0.0;
  for (const auto& [name, kind] : styles) style_row += swatch + swatch_gap + text_size(name, font).x + font;
  const double flag_row = flagged ? swatch + swatch_gap + text_size("flagged", font).x : 0.0;
  const double inner = std::max({text_size(title, font).x, bar_row, style_row - font, flag_row});
  const int rows = flagged ? 4 : 3;
  const glm::dvec2 size(inner + 2 * pad, rows * line + 2 * pad - (line - font));
  const glm::dvec2 corner1(width - metrics.gap, height - metrics.gap);
  const glm::dvec2 corner0 = glm::round(corner1 - size);
  const TextBox box{corner0, corner0 + size};
  if (!canvas) return box;

  fill_rect(*canvas, box.corner0, box.corner1, kPanel);
  const double x = corner0.x + pad;
  double baseline = corner0.y + pad + 0.8 * font;  // the first row's baseline
  draw_text(*canvas, title, font, {x, baseline}, kText);
  baseline += line;
  // The colour bar between its end values.
  const double low_width = text_size(low, font).x;
  draw_text(*canvas, low, font, {x, baseline}, kText);
  const double bar_x = x + low_width + pad;
  const double bar_top = baseline - 0.75 * font, bar_bottom = baseline;
  for (int i = 0; i < static_cast<int>(std::ceil(bar)); ++i)
    fill_rect(*canvas, {bar_x + i, bar_top}, {std::min(bar_x + i + 1, bar_x + bar), bar_bottom}, scale_colour(i / bar));
  draw_text(*canvas, high, font, {bar_x + bar + pad, baseline}, kText);
  baseline += line;
  // Line styles, as the path draws them.
  const double middle = baseline - 0.3 * font;
  double style_x = x;
  for (const auto& [name, kind] : styles) {
    const glm::dvec2 a(style_x, middle), b(style_x + swatch, middle);
    if (kind == 0) {
      draw_line(*canvas, a, b, kOutline, StrokeStyle{metrics.path_width + 3.0});
      draw_line(*canvas, a, b, scale_colour(0.5), StrokeStyle{metrics.path_width});
    } else {
      Colour faded = scale_colour(0.5);
      faded.a = 0.6f;
      draw_line(*canvas, a, b, faded, StrokeStyle{metrics.path_width * 0.8, metrics.path_width * 2.5, metrics.path_width * 2.0});
    }
    draw_text(*canvas, name, font, {b.x + swatch_gap, baseline}, kText);
    style_x = b.x + swatch_gap + text_size(name, font).x + font;
  }
  if (flagged) {
    baseline += line;
    const glm::dvec2 a(x, baseline - 0.3 * font), b(x + swatch, baseline - 0.3 * font);
    draw_line(*canvas, a, b, kFlagged, StrokeStyle{metrics.path_width * 2.4});
    draw_text(*canvas, "flagged", font, {b.x + swatch_gap, baseline}, kText);
  }
  return box;
}

double scale_bar_length(const FrameCamera& view) {
  if (view.projection != Projection::orthographic) return 0.0;
  const double units_per_pixel = 2.0 * view.half_height / view.height;
  return round_length_below(0.2 * view.width * units_per_pixel);
}

TextBox draw_scale_and_axes(Canvas* canvas, const FrameCamera& view, const LengthUnit& unit, const OverlayMetrics& metrics) {
  if (view.projection != Projection::orthographic) return {};
  const int font = metrics.font_size;
  const double units_per_pixel = 2.0 * view.half_height / view.height;
  const double length = scale_bar_length(view);
  const double bar = length / units_per_pixel;
  const std::string label = format_length(length, decimals_of(length), unit);
  const double arrow = 2.2 * font;

  // World axes lying in the image plane, each pointing right or up on screen.
  struct Axis {
    glm::dvec2 direction;  // screen pixels, y down
    std::string name;
  };
  std::vector<Axis> axes;
  const char* const names[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 world(0.0);
    world[i] = 1.0;
    glm::dvec2 screen(glm::dot(world, view.right), -glm::dot(world, view.up));
    if (glm::length(screen) < 0.5) continue;  // (nearly) along the view axis
    const bool flip = std::abs(screen.x) >= std::abs(screen.y) ? screen.x < 0.0 : screen.y > 0.0;
    if (flip) screen = -screen;
    axes.push_back({glm::normalize(screen), std::string(flip ? "-" : "+") + names[i]});
  }
  const double label_width = text_size("+X", font).x;
  const double axes_width = arrow + label_width + 0.3 * font, axes_height = arrow + font;
  const double pad = 0.5 * font;
  const glm::dvec2 size(std::max(bar, axes_width) + 2 * pad + label_width, axes_height + 1.6 * font + 2 * pad);
  const glm::dvec2 corner0 = glm::round(glm::dvec2(metrics.gap, view.height - metrics.gap - size.y));
  const TextBox box{corner0, corner0 + size};
  if (!canvas) return box;

  fill_rect(*canvas, box.corner0, box.corner1, kPanel);
  // The scale bar: a white bar with end ticks, its length above it.
  const double x = corner0.x + pad;
  const double bar_y = corner0.y + pad + 1.25 * font;
  draw_text(*canvas, label, font, {x, corner0.y + pad + 0.8 * font}, kText);
  const double thick = std::max(1.5, font / 6.0);
  draw_line(*canvas, {x, bar_y}, {x + bar, bar_y}, kText, StrokeStyle{thick});
  for (const double end : {x, x + bar})
    draw_line(*canvas, {end, bar_y - 0.3 * font}, {end, bar_y + 0.3 * font}, kText, StrokeStyle{thick});
  // The axis marker: arrows from a common origin at the panel's bottom left.
  const glm::dvec2 origin(x + 0.2 * font, corner0.y + size.y - pad - 0.2 * font);
  for (const Axis& axis : axes) {
    const glm::dvec2 tip = origin + arrow * axis.direction;
    const glm::dvec2 side(-axis.direction.y, axis.direction.x);
    const Colour colour = axis.name.back() == 'X' ? Colour(1.0f, 0.4f, 0.35f, 1.0f)
                          : axis.name.back() == 'Y' ? Colour(0.45f, 1.0f, 0.45f, 1.0f)
                                                    : Colour(0.45f, 0.65f, 1.0f, 1.0f);
    draw_line(*canvas, origin, tip, colour, StrokeStyle{thick});
    draw_line(*canvas, tip, tip - 0.35 * font * axis.direction + 0.25 * font * side, colour, StrokeStyle{thick});
    draw_line(*canvas, tip, tip - 0.35 * font * axis.direction - 0.25 * font * side, colour, StrokeStyle{thick});
    // Beyond the tip of a rightward arrow; right of the tip of an upward one.
    const glm::dvec2 text_at = axis.direction.x > 0.5 ? tip + glm::dvec2(0.3 * font, 0.35 * font)
                                                      : tip + glm::dvec2(0.45 * font, 0.75 * font);
    draw_text(*canvas, axis.name, font, text_at, colour);
  }
  return box;
}

}  // namespace camanim
