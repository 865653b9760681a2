// What an overview shows besides the path: the caption, the colour legend, a
// scale bar and an axis marker, all sized from the image so they read the same
// at 320x180 and at 1920x1080. Each returns the box it covers, so labels can
// avoid it; with a null canvas it only measures (for framing before drawing).
#pragma once

#include <string>
#include <vector>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/image/canvas.hpp"
#include "camanim/overlay/display_units.hpp"
#include "camanim/overlay/path_plot.hpp"

namespace camanim {

// Sizes of an overlay's text and strokes, from the image height.
struct OverlayMetrics {
  int font_size = 12;
  double gap = 8.0;            // between annotations and the image edge, pixels
  double path_width = 2.5;     // pixels
  double marker_radius = 4.0;  // key markers, pixels
};

// font_size and path_width > 0 override the automatic sizes.
OverlayMetrics overlay_metrics(int height, int font_size = 0, double path_width = 0.0);

// The caption items joined by "  |  " into lines no wider than `max_width`
// pixels; while that takes more than `max_lines` lines, the first item left
// is dropped (so put file names first, the view and the numbers last).
std::vector<std::string> pack_caption(const std::vector<std::string>& items, int font_size, double max_width, int max_lines);

// The caption lines at the top left.
TextBox draw_caption(Canvas* canvas, const std::vector<std::string>& lines, const OverlayMetrics& metrics);

// The legend at the bottom right: the colour scale (speed in `unit`/s or
// time in s) and the line styles; `flagged` adds the flagged-stretch style.
TextBox draw_legend(Canvas* canvas, int width, int height, const PathPlot& plot, ColourBy by, const LengthUnit& unit,
                    bool flagged, const OverlayMetrics& metrics);

// For orthographic views: a scale bar of a round length (1, 2 or 5 x 10^n
// scene units, at most a fifth of the image width) above an axis marker with
// the world axes that lie in the image plane (+X and -Z on a top view), at the
// bottom left. Returns an empty box for perspective views (their scale varies).
TextBox draw_scale_and_axes(Canvas* canvas, const FrameCamera& view, const LengthUnit& unit, const OverlayMetrics& metrics);

// The scale bar's length for a view, in scene units (0 for perspective views).
double scale_bar_length(const FrameCamera& view);

}  // namespace camanim
