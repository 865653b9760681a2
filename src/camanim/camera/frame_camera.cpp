#include "camanim/camera/frame_camera.hpp"

#include <cmath>

#include "camanim/camera/look_at.hpp"

namespace camanim {

namespace {

FrameCamera oriented_camera(const glm::dvec3& origin, const Quat& rotation, int width, int height) {
  FrameCamera camera;
  camera.origin = origin;
  camera.right = camera_right(rotation);
  camera.up = camera_up(rotation);
  camera.forward = camera_forward(rotation);
  camera.width = width;
  camera.height = height;
  return camera;
}

}  // namespace

bool is_renderable(const FrameCamera& camera) {
  constexpr double kMaxExtent = 1e16;
  const auto finite = [](const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
  if (!finite(camera.origin) || !finite(camera.right) || !finite(camera.up) || !finite(camera.forward)) return false;
  if (!(glm::length(camera.forward) > 0.5)) return false;  // a basis, not a degenerate one
  const double reach = glm::length(camera.origin) + camera.aperture_radius;
  return reach <= kMaxExtent && std::isfinite(camera.tan_half_vfov) && camera.tan_half_vfov > 0.0 &&
         std::isfinite(camera.half_height) && std::isfinite(camera.aperture_radius) && camera.aperture_radius >= 0.0 &&
         std::isfinite(camera.focus_distance) && (camera.aperture_radius == 0.0 || camera.focus_distance > 0.0);
}

FrameCamera make_frame_camera(const CameraPose& pose, int width, int height) {
  FrameCamera camera = oriented_camera(pose.position, pose.rotation, width, height);
  camera.projection = Projection::perspective;
  camera.tan_half_vfov = std::tan(glm::radians(pose.vfov_degrees) * 0.5);
  return camera;
}

FrameCamera make_orthographic_camera(const glm::dvec3& origin, const Quat& rotation,
                                     double half_height, int width, int height) {
  FrameCamera camera = oriented_camera(origin, rotation, width, height);
  camera.projection = Projection::orthographic;
  camera.half_height = half_height;
  return camera;
}

glm::dvec2 pixel_to_film(const FrameCamera& camera, glm::dvec2 pixel) {
  const double ndc_x = 2.0 * pixel.x / camera.width - 1.0;
  const double ndc_y = 1.0 - 2.0 * pixel.y / camera.height;
  const double half = camera.projection == Projection::perspective ? camera.tan_half_vfov : camera.half_height;
  return {ndc_x * half * camera.aspect(), ndc_y * half};
}

Ray generate_ray(const FrameCamera& camera, glm::dvec2 pixel) {
  const glm::dvec2 film = pixel_to_film(camera, pixel);
  if (camera.projection == Projection::orthographic)
    return {camera.origin + film.x * camera.right + film.y * camera.up, camera.forward};
  const glm::dvec3 direction = film.x * camera.right + film.y * camera.up + camera.forward;
  return {camera.origin, glm::normalize(direction)};
}

std::optional<Projected> project_point(const FrameCamera& camera, const glm::dvec3& world_point, double near) {
  const glm::dvec3 offset = world_point - camera.origin;
  const double depth = glm::dot(offset, camera.forward);
  const double x = glm::dot(offset, camera.right);
  const double y = glm::dot(offset, camera.up);
  double film_x = x;
  double film_y = y;
  double half = camera.half_height;
  if (camera.projection == Projection::perspective) {
    if (depth <= near) return std::nullopt;
    film_x = x / depth;
    film_y = y / depth;
    half = camera.tan_half_vfov;
  }
  const double ndc_x = film_x / (half * camera.aspect());
  const double ndc_y = film_y / half;
  return Projected{{(ndc_x + 1.0) * 0.5 * camera.width, (1.0 - ndc_y) * 0.5 * camera.height}, depth};
}

}  // namespace camanim
