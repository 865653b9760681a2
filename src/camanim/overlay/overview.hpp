// Overview viewpoints of a shot: top, side and three-quarter views framed
// automatically around the path and the scene, or a camera the user gives.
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
    {OverviewView::top, "top", "orthographic, looking straight down (-Y), +X to the right"},
    {OverviewView::side, "side", "orthographic, looking horizontally across the path's longer extent"},
    {OverviewView::three_quarter, "three_quarter", "perspective, from above and to the side"},
}};

std::string_view to_string(OverviewView view);
std::optional<OverviewView> parse_overview_view(std::string_view name);

// A camera of the given view whose image holds every point of `framed` with a
// margin (fraction of the image, per side). Degenerate extents (a single point)
// get a minimum size of `min_extent` world units.
FrameCamera frame_overview(OverviewView view, std::span<const glm::dvec3> framed, int width, int height,
                           double margin = 0.06, double min_extent = 1.0);

// A perspective camera at `from` looking at `target` (+Y up) with the given vertical fov.
// Throws InputError when from == target or the view is vertical (roll undefined).
FrameCamera look_at_camera(const glm::dvec3& from, const glm::dvec3& target, double vfov_degrees, int width, int height);

// The glTF camera's view (perspective yfov or orthographic ymag) at the given resolution.
FrameCamera scene_camera_view(const SceneCamera& camera, int width, int height);

// The 8 corners of a bounding box (for framing).
std::array<glm::dvec3, 8> box_corners(const Bounds& bounds);

}  // namespace camanim
