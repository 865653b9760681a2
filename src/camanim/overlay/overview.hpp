// Overview viewpoints of a shot: top, side and three-quarter views framed
// automatically around the path and the scene, or a camera the user gives.
// The top view is a fixed north-up plan (+X right, -Z up), whatever the shot.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include <glm/glm.hpp>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim {

enum class OverviewView { top, side, three_quarter };

struct OverviewViewInfo {
  OverviewView value;
  std::string_view name;  // also the file name part: overview_<name>.png
  std::string_view help;
};

inline constexpr std::array<OverviewViewInfo, 3> kOverviewViews{{
    {OverviewView::top, "top", "orthographic plan, looking straight down (-Y), +X to the right and -Z (north) up"},
    {OverviewView::side, "side", "orthographic, looking horizontally across the path's longer extent"},
    {OverviewView::three_quarter, "three_quarter", "perspective, from above and to the side"},
}};

std::string_view to_string(OverviewView view);
std::optional<OverviewView> parse_overview_view(std::string_view name);

// Parts of an overview image kept free of framed geometry, as fractions of
// the image width (left, right) and height (top, bottom): room for the caption
// above and the legend below.
struct FrameMargins {
  double left = 0.06, right = 0.06, top = 0.06, bottom = 0.06;
};

// A camera of the given view whose image holds every point of `framed` inside
// the margins. Degenerate extents (a single point) get a minimum size of
// `min_extent` world units. The top view never turns to fit: +X is always to
// the right and -Z up, so every top view of a scene reads the same way.
FrameCamera frame_overview(OverviewView view, std::span<const glm::dvec3> framed, int width, int height,
                           const FrameMargins& margins, double min_extent = 1.0);
inline FrameCamera frame_overview(OverviewView view, std::span<const glm::dvec3> framed, int width, int height,
                                  double margin = 0.06, double min_extent = 1.0) {
  return frame_overview(view, framed, width, height, FrameMargins{margin, margin, margin, margin}, min_extent);
}

// What an overview should show of the scene: its bounds, unless a few huge
// triangles (a ground plane, a sky dome) stretch them far beyond where the
// geometry is. Then the box of the 2nd to 98th percentile of the triangle
// centres per axis, which ignores them. Empty for a scene without triangles.
Bounds subject_bounds(const Scene& scene);

// A perspective camera at `from` looking at `target` (+Y up) with the given vertical fov.
// Throws InputError when from == target or the view is vertical (roll undefined).
FrameCamera look_at_camera(const glm::dvec3& from, const glm::dvec3& target, double vfov_degrees, int width, int height);

// The glTF camera's view (perspective yfov or orthographic ymag) at the given resolution.
FrameCamera scene_camera_view(const SceneCamera& camera, int width, int height);

// The 8 corners of a bounding box (for framing).
std::array<glm::dvec3, 8> box_corners(const Bounds& bounds);

}  // namespace camanim
