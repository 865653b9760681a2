// Drawing a shot over a rendered view: the path coloured by speed or time,
// keyframes, camera frusta, look-at targets, hidden parts dashed, a legend and
// a caption (overviews); or the upcoming path, next keys and a frame stamp
// (frame overlays). Everything is projected with the view's FrameCamera.
#pragma once

#include <string>
#include <vector>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/image/canvas.hpp"
#include "camanim/overlay/display_units.hpp"
#include "camanim/overlay/label_layout.hpp"
#include "camanim/overlay/overview.hpp"
#include "camanim/overlay/path_plot.hpp"
#include "camanim/sequence/lint.hpp"

namespace camanim {

namespace render {
class RayTracer;
}

// Which plot samples and keys the scene hides from a view (empty = all visible).
struct PathVisibility {
  std::vector<bool> samples_hidden;  // one per PathPlot sample
  std::vector<bool> keys_hidden;     // one per PathPlot key
};

// Rays from the view to every sample and key of the plot (classify_hidden).
PathVisibility path_visibility(const render::RayTracer& tracer, const FrameCamera& view, const PathPlot& plot);

// Frames first to last, inclusive (as scene-aware lint reports them).
using FrameRange = FrameSpan;

struct OverviewOverlayOptions {
  ColourBy colour_by = ColourBy::speed;
  int frustum_every = 24;     // frames between the extra frusta drawn besides the keys'; 0 = keys only
  double frustum_depth = 1.0;  // world units from a frustum's apex to its far rectangle
  int font_size = 0;          // pixels; 0 = from the image height
  double path_width = 0.0;    // pixels; 0 = from the image height
  // Caption items in reading order, file names first: packed into at most two
  // lines (three from 400 pixels high) that fit the image, dropping from the front.
  std::vector<std::string> caption;
  LengthUnit unit = kMetres;        // of the scene: lengths, speeds and the scale bar
  std::vector<FrameRange> flagged;  // stretches of the path drawn red (e.g. where it collides)
};

// Room an overview must leave free round the framed geometry for what
// draw_overview_overlay puts at the edges: caption above, legend (and for
// orthographic views the scale bar) below.
FrameMargins overview_margins(int width, int height, Projection projection, const PathPlot& plot,
                              const OverviewOverlayOptions& options);

// The overview overlay of `plot` (whole shot) in `view`. Frusta use the path's
// resolution for their aspect and each frame's vfov; the extra frusta are
// thinned so that no two apexes lie closer than about three text heights on
// screen. Key labels are placed by LabelLayout; `layout` (optional) receives
// every label's box and the boxes they avoided.
Canvas draw_overview_overlay(const FrameCamera& view, const CameraPath& path, const Shot& shot, const PathPlot& plot,
                             const PathVisibility& visibility, const OverviewOverlayOptions& options,
                             OverlayLayout* layout = nullptr);

struct FrameOverlayOptions {
  double lookahead = 3.0;  // seconds of upcoming path drawn
  int next_keys = 3;       // upcoming keys marked
  int font_size = 0;       // 0 = from the image height
};

// The overlay of one frame seen from its own camera: the next `lookahead`
// seconds of the path (dashed where the scene hides it, when `tracer` is
// given), the next keys with the time until they are reached, and a
// frame/time stamp. Key markers shrink with distance (the nearest marked key
// full size, farther ones in proportion, down to 40%); labels are laid out
// as in overviews.
Canvas draw_frame_overlay(const FrameCamera& camera, const CameraPath& path, const Shot& shot, int frame,
                          const render::RayTracer* tracer, const FrameOverlayOptions& options = {},
                          OverlayLayout* layout = nullptr);

// The caption items of an overview: scene, path, frames, duration, length, speed.
std::vector<std::string> describe_shot(const std::string& scene_name, const std::string& path_name, const Shot& shot,
                                       const PathPlot& plot, const LengthUnit& unit = kMetres);

// Text helpers shared with the contact sheet: "4.60 s", "12.3 m/s".
std::string format_fixed(double value, int decimals);

}  // namespace camanim
