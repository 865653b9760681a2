#include "camanim/overlay/overview.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "camanim/base/errors.hpp"
#include "camanim/base/name_table.hpp"
#include "camanim/camera/look_at.hpp"

namespace camanim {

std::string_view to_string(OverviewView view) { return name_in(kOverviewViews, view); }

std::optional<OverviewView> parse_overview_view(std::string_view name) { return value_in(kOverviewViews, name); }

namespace {

struct Extent {
  glm::dvec3 lower{std::numeric_limits<double>::infinity()};
  glm::dvec3 upper{-std::numeric_limits<double>::infinity()};
};

Extent extent_of(std::span<const glm::dvec3> points, double min_extent) {
  Extent extent;
  for (const glm::dvec3& p : points) {
    extent.lower = glm::min(extent.lower, p);
    extent.upper = glm::max(extent.upper, p);
  }
  if (points.empty()) extent = {glm::dvec3(0.0), glm::dvec3(0.0)};
  const glm::dvec3 centre = 0.5 * (extent.lower + extent.upper);
  const glm::dvec3 half = glm::max(0.5 * (extent.upper - extent.lower), glm::dvec3(0.5 * min_extent));
  return {centre - half, centre + half};
}

// A camera-to-world rotation with the given world axes for camera +X and +Y (camera looks down -Z).
Quat rotation_from_axes(const glm::dvec3& right, const glm::dvec3& up) {
  const glm::dvec3 back = glm::cross(right, up);
  return glm::normalize(glm::quat_cast(glm::dmat3(right, up, back)));
}

// Orthographic: centred on the points' extent in the image plane, half height to fit.
FrameCamera fit_orthographic(const Quat& rotation, std::span<const glm::dvec3> points, const Extent& extent,
                             int width, int height, double margin) {
  FrameCamera probe = make_orthographic_camera(glm::dvec3(0.0), rotation, 1.0, width, height);
  glm::dvec2 lower(std::numeric_limits<double>::infinity()), upper(-std::numeric_limits<double>::infinity());
  double nearest = std::numeric_limits<double>::infinity();
  auto add = [&](const glm::dvec3& p) {
    const glm::dvec2 film(glm::dot(p, probe.right), glm::dot(p, probe.up));
    lower = glm::min(lower, film);
    upper = glm::max(upper, film);
    nearest = std::min(nearest, glm::dot(p, probe.forward));
  };
  for (const glm::dvec3& p : points) add(p);
  add(extent.lower);
  add(extent.upper);
  const glm::dvec2 centre = 0.5 * (lower + upper);
  const glm::dvec2 half = 0.5 * (upper - lower);
  const double scale = 1.0 / (1.0 - 2.0 * margin);
  const double half_height = std::max(half.y, half.x / probe.aspect()) * scale;
  const double diagonal = glm::length(extent.upper - extent.lower);
  // On the image plane's centre, well in front of everything framed.
  const glm::dvec3 origin = centre.x * probe.right + centre.y * probe.up + (nearest - diagonal) * probe.forward;
  return make_orthographic_camera(origin, rotation, half_height, width, height);
}

// Perspective: looking at the extent's centre along `forward`, backed off until every point fits.
FrameCamera fit_perspective(const glm::dvec3& forward, std::span<const glm::dvec3> points, const Extent& extent,
                            double vfov_degrees, int width, int height, double margin) {
  const glm::dvec3 centre = 0.5 * (extent.lower + extent.upper);
  CameraPose pose;
  pose.position = centre - forward;
  pose.rotation = look_at_rotation(pose.position, centre, {0.0, 1.0, 0.0}, 0.0);
  pose.vfov_degrees = vfov_degrees;
  FrameCamera camera = make_frame_camera(pose, width, height);
  const double tan_y = camera.tan_half_vfov * (1.0 - 2.0 * margin);
  const double tan_x = tan_y * camera.aspect();
  // A point at camera-plane offset (x, y) and depth z from the centre fits when d + z >= |x| / tan_x and |y| / tan_y.
  double distance = 0.0;
  auto add = [&](const glm::dvec3& p) {
    const glm::dvec3 offset = p - centre;
    const double x = glm::dot(offset, camera.right), y = glm::dot(offset, camera.up), z = glm::dot(offset, camera.forward);
    distance = std::max({distance, std::abs(x) / tan_x - z, std::abs(y) / tan_y - z});
  };
  for (const glm::dvec3& p : points) add(p);
  for (const glm::dvec3& corner : box_corners(Bounds{extent.lower, extent.upper})) add(corner);
  camera.origin = centre - camera.forward * distance;
  return camera;
}

}  // namespace

std::array<glm::dvec3, 8> box_corners(const Bounds& bounds) {
  std::array<glm::dvec3, 8> corners;
  for (int i = 0; i < 8; ++i)
    corners[static_cast<std::size_t>(i)] = {(i & 1) ? bounds.upper.x : bounds.lower.x,
                                            (i & 2) ? bounds.upper.y : bounds.lower.y,
                                            (i & 4) ? bounds.upper.z : bounds.lower.z};
  return corners;
}

FrameCamera frame_overview(OverviewView view, std::span<const glm::dvec3> framed, int width, int height, double margin,
                           double min_extent) {
  const Extent extent = extent_of(framed, min_extent);
  const glm::dvec3 size = extent.upper - extent.lower;
  // The side and three-quarter views look across the longer horizontal extent.
  const bool long_along_z = size.z >= size.x;
  switch (view) {
    case OverviewView::top: {
      // Image +X = world +X, image up = world -Z, so the map reads like a plan: -Z ("north") at the top.
      // A scene long along Z is turned a quarter so it fills a landscape image.
      const glm::dvec3 right = long_along_z ? glm::dvec3(0, 0, -1) : glm::dvec3(1, 0, 0);
      const glm::dvec3 up = long_along_z ? glm::dvec3(-1, 0, 0) : glm::dvec3(0, 0, -1);
      return fit_orthographic(rotation_from_axes(right, up), framed, extent, width, height, margin);
    }
    case OverviewView::side: {
      const glm::dvec3 right = long_along_z ? glm::dvec3(0, 0, -1) : glm::dvec3(1, 0, 0);
      return fit_orthographic(rotation_from_axes(right, {0, 1, 0}), framed, extent, width, height, margin);
    }
    case OverviewView::three_quarter: {
      // From 55 degrees above the horizon (high enough to see over walls), 35 degrees round from the side view.
      const double elevation = glm::radians(55.0), azimuth = glm::radians(35.0);
      const glm::dvec3 across = long_along_z ? glm::dvec3(-1, 0, 0) : glm::dvec3(0, 0, -1);  // side view's forward
      const glm::dvec3 along = long_along_z ? glm::dvec3(0, 0, -1) : glm::dvec3(1, 0, 0);
      const glm::dvec3 horizontal = std::cos(azimuth) * across + std::sin(azimuth) * along;
      const glm::dvec3 forward = std::cos(elevation) * horizontal - std::sin(elevation) * glm::dvec3(0, 1, 0);
      return fit_perspective(forward, framed, extent, 40.0, width, height, margin);
    }
  }
  return FrameCamera{};
}

FrameCamera look_at_camera(const glm::dvec3& from, const glm::dvec3& target, double vfov_degrees, int width, int height) {
  if (glm::length(target - from) <= 1e-9)
    throw InputError(located_message("", "--look-at", "must differ from --from"));
  if (up_view_angle_degrees(from, target, {0.0, 1.0, 0.0}) < 0.01 ||
      up_view_angle_degrees(from, target, {0.0, 1.0, 0.0}) > 179.99)
    throw InputError(located_message("", "--look-at", "looks straight up or down, so the camera's roll is undefined"));
  CameraPose pose;
  pose.position = from;
  pose.rotation = look_at_rotation(from, target, {0.0, 1.0, 0.0}, 0.0);
  pose.vfov_degrees = vfov_degrees;
  return make_frame_camera(pose, width, height);
}

FrameCamera scene_camera_view(const SceneCamera& camera, int width, int height) {
  const glm::dmat4& m = camera.world_from_camera;
  const glm::dvec3 origin(m[3]);
  const glm::dvec3 right = glm::normalize(glm::dvec3(m[0]));
  const glm::dvec3 up = glm::normalize(glm::dvec3(m[1]));
  const Quat rotation = rotation_from_axes(right, glm::normalize(up - glm::dot(up, right) * right));
  if (!camera.perspective) return make_orthographic_camera(origin, rotation, camera.ymag, width, height);
  CameraPose pose;
  pose.position = origin;
  pose.rotation = rotation;
  pose.vfov_degrees = glm::degrees(camera.yfov);
  return make_frame_camera(pose, width, height);
}

}  // namespace camanim
