#include "camanim/overlay/overview.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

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

// The framed points plus the extent's corners (which carry the minimum size).
std::vector<glm::dvec3> with_corners(std::span<const glm::dvec3> points, const Extent& extent) {
  std::vector<glm::dvec3> all(points.begin(), points.end());
  for (const glm::dvec3& corner : box_corners(Bounds{extent.lower, extent.upper})) all.push_back(corner);
  return all;
}

// The window inside the margins in normalised image coordinates: x from -1
// (left edge) to 1, y from -1 (bottom) to 1.
struct Window {
  double x0, x1, y0, y1;
};

Window margin_window(const FrameMargins& m) {
  const auto fraction = [](double f) { return std::clamp(f, 0.0, 0.45); };
  return {2.0 * fraction(m.left) - 1.0, 1.0 - 2.0 * fraction(m.right), 2.0 * fraction(m.bottom) - 1.0, 1.0 - 2.0 * fraction(m.top)};
}

// Orthographic: the points' film extent scaled into the window and centred on it.
FrameCamera fit_orthographic(const Quat& rotation, std::span<const glm::dvec3> points, int width, int height,
                             const FrameMargins& margins) {
  FrameCamera probe = make_orthographic_camera(glm::dvec3(0.0), rotation, 1.0, width, height);
  glm::dvec2 lower(std::numeric_limits<double>::infinity()), upper(-std::numeric_limits<double>::infinity());
  double nearest = std::numeric_limits<double>::infinity();
  glm::dvec3 world_lower(std::numeric_limits<double>::infinity()), world_upper(-std::numeric_limits<double>::infinity());
  for (const glm::dvec3& p : points) {
    const glm::dvec2 film(glm::dot(p, probe.right), glm::dot(p, probe.up));
    lower = glm::min(lower, film);
    upper = glm::max(upper, film);
    nearest = std::min(nearest, glm::dot(p, probe.forward));
    world_lower = glm::min(world_lower, p);
    world_upper = glm::max(world_upper, p);
  }
  const Window window = margin_window(margins);
  // Normalised x spans aspect * half_height world units per unit, y half_height.
  const double half_height = std::max((upper.x - lower.x) / ((window.x1 - window.x0) * probe.aspect()),
                                      (upper.y - lower.y) / (window.y1 - window.y0));
  const glm::dvec2 centre = 0.5 * (lower + upper);
  // The window's centre, in world units from the image centre.
  const glm::dvec2 shift(0.5 * (window.x0 + window.x1) * probe.aspect() * half_height, 0.5 * (window.y0 + window.y1) * half_height);
  const double diagonal = glm::length(world_upper - world_lower);
  // On the image plane, well in front of everything framed.
  const glm::dvec3 origin = (centre.x - shift.x) * probe.right + (centre.y - shift.y) * probe.up + (nearest - diagonal) * probe.forward;
  return make_orthographic_camera(origin, rotation, half_height, width, height);
}

// The lateral camera offset along one image axis that puts every point inside
// [lo, hi] (tangent units) at distance `distance` back from the centre, if any:
// a point at offset a and depth z from the centre maps to (a - o) / ((distance + z) t).
std::optional<double> lateral_offset(std::span<const glm::dvec2> offset_depth, double distance, double t, double lo, double hi) {
  double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
  for (const glm::dvec2& p : offset_depth) {
    const double depth = distance + p.y;
    if (depth <= 0.0) return std::nullopt;
    low = std::max(low, p.x - hi * depth * t);
    high = std::min(high, p.x - lo * depth * t);
  }
  if (low > high) return std::nullopt;
  return 0.5 * (low + high);
}

// Perspective: looking along `forward`, backed off (by bisection) and shifted
// sideways until every point lies inside the window.
FrameCamera fit_perspective(const glm::dvec3& forward, std::span<const glm::dvec3> points, double vfov_degrees,
                            int width, int height, const FrameMargins& margins) {
  Bounds bounds;
  for (const glm::dvec3& p : points) bounds.extend(p);
  const glm::dvec3 centre = 0.5 * (bounds.lower + bounds.upper);
  CameraPose pose;
  pose.position = centre - forward;
  pose.rotation = look_at_rotation(pose.position, centre, {0.0, 1.0, 0.0}, 0.0);
  pose.vfov_degrees = vfov_degrees;
  FrameCamera camera = make_frame_camera(pose, width, height);
  std::vector<glm::dvec2> across, vertical;  // (offset, depth) from the centre
  for (const glm::dvec3& p : points) {
    const glm::dvec3 offset = p - centre;
    const double z = glm::dot(offset, camera.forward);
    across.push_back({glm::dot(offset, camera.right), z});
    vertical.push_back({glm::dot(offset, camera.up), z});
  }
  const Window window = margin_window(margins);
  const double tan_y = camera.tan_half_vfov, tan_x = tan_y * camera.aspect();
  const auto fits = [&](double distance) {
    return lateral_offset(across, distance, tan_x, window.x0, window.x1) &&
           lateral_offset(vertical, distance, tan_y, window.y0, window.y1);
  };
  const double size = std::max(glm::length(bounds.upper - bounds.lower), 1e-9);
  double near = 0.0, far = size;
  while (!fits(far) && far < 1e6 * size) far *= 2.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double middle = 0.5 * (near + far);
    (fits(middle) ? far : near) = middle;
  }
  const double shift_x = *lateral_offset(across, far, tan_x, window.x0, window.x1);
  const double shift_y = *lateral_offset(vertical, far, tan_y, window.y0, window.y1);
  camera.origin = centre - camera.forward * far + shift_x * camera.right + shift_y * camera.up;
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

FrameCamera frame_overview(OverviewView view, std::span<const glm::dvec3> framed, int width, int height,
                           const FrameMargins& margins, double min_extent) {
  const Extent extent = extent_of(framed, min_extent);
  const std::vector<glm::dvec3> points = with_corners(framed, extent);
  const glm::dvec3 size = extent.upper - extent.lower;
  // The side and three-quarter views look across the longer horizontal extent.
  const bool long_along_z = size.z >= size.x;
  switch (view) {
    case OverviewView::top:
      // Image +X = world +X, image up = world -Z: a plan with -Z ("north") at the top, always.
      return fit_orthographic(rotation_from_axes({1, 0, 0}, {0, 0, -1}), points, width, height, margins);
    case OverviewView::side: {
      const glm::dvec3 right = long_along_z ? glm::dvec3(0, 0, -1) : glm::dvec3(1, 0, 0);
      return fit_orthographic(rotation_from_axes(right, {0, 1, 0}), points, width, height, margins);
    }
    case OverviewView::three_quarter: {
      // From 55 degrees above the horizon (high enough to see over walls), 35 degrees round from the side view.
      const double elevation = glm::radians(55.0), azimuth = glm::radians(35.0);
      const glm::dvec3 across = long_along_z ? glm::dvec3(-1, 0, 0) : glm::dvec3(0, 0, -1);  // side view's forward
      const glm::dvec3 along = long_along_z ? glm::dvec3(0, 0, -1) : glm::dvec3(1, 0, 0);
      const glm::dvec3 horizontal = std::cos(azimuth) * across + std::sin(azimuth) * along;
      const glm::dvec3 forward = std::cos(elevation) * horizontal - std::sin(elevation) * glm::dvec3(0, 1, 0);
      return fit_perspective(forward, points, 40.0, width, height, margins);
    }
  }
  return FrameCamera{};
}

Bounds subject_bounds(const Scene& scene) {
  if (scene.world_bounds.empty()) return {};
  // Triangle centres, thinned to at most about kSamples of them (a stride, so deterministic).
  constexpr std::size_t kSamples = 200000;
  const std::size_t stride = std::max<std::size_t>(1, scene.instanced_triangle_count() / kSamples);
  std::array<std::vector<double>, 3> axes;
  std::size_t index = 0;
  for (const MeshInstance& instance : scene.instances) {
    if (instance.mesh < 0) continue;
    for (const MeshPrimitive& primitive : scene.meshes[static_cast<std::size_t>(instance.mesh)].primitives) {
      for (std::size_t t = 0; t + 2 < primitive.indices.size(); t += 3, ++index) {
        if (index % stride != 0) continue;
        glm::dvec3 sum(0.0);
        for (std::size_t corner = 0; corner < 3; ++corner)
          sum += glm::dvec3(primitive.positions[primitive.indices[t + corner]]);
        const glm::dvec3 centre(instance.world_from_object * glm::dvec4(sum / 3.0, 1.0));
        for (int axis = 0; axis < 3; ++axis) axes[static_cast<std::size_t>(axis)].push_back(centre[axis]);
      }
    }
  }
  if (axes[0].empty()) return scene.world_bounds;
  Bounds robust;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double>& values = axes[static_cast<std::size_t>(axis)];
    const auto at = [&](double fraction) {
      const auto n = static_cast<std::ptrdiff_t>(std::lround(fraction * static_cast<double>(values.size() - 1)));
      std::nth_element(values.begin(), values.begin() + n, values.end());
      return values[static_cast<std::size_t>(n)];
    };
    robust.lower[axis] = at(0.02);
    robust.upper[axis] = at(0.98);
  }
  // An ordinary object: its bounds are barely larger than the bulk of its triangles.
  const double full = glm::length(scene.world_bounds.upper - scene.world_bounds.lower);
  const double bulk = glm::length(robust.upper - robust.lower);
  return full <= 2.0 * bulk ? scene.world_bounds : robust;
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
