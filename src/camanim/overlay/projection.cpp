#include "camanim/overlay/projection.hpp"

#include "camanim/render/ray_tracer.hpp"

namespace camanim {

namespace {

double view_depth(const FrameCamera& camera, const glm::dvec3& point) {
  return glm::dot(point - camera.origin, camera.forward);
}

}  // namespace

std::optional<std::pair<glm::dvec3, glm::dvec3>> clip_to_near(const FrameCamera& camera, const glm::dvec3& a,
                                                              const glm::dvec3& b, double near) {
  if (camera.projection == Projection::orthographic) return std::pair{a, b};
  const double depth_a = view_depth(camera, a), depth_b = view_depth(camera, b);
  if (depth_a <= near && depth_b <= near) return std::nullopt;
  if (depth_a > near && depth_b > near) return std::pair{a, b};
  // Exactly one end is behind: cut where depth == near (a little in front, so
  // project_point's depth <= near test never rejects the cut point).
  const double u = (near - depth_a) / (depth_b - depth_a);
  const glm::dvec3 cut = a + u * (b - a);
  const glm::dvec3 nudged = cut + camera.forward * (near * 1e-6 + 1e-12);
  return depth_a > near ? std::pair{a, nudged} : std::pair{nudged, b};
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> project_segment(const FrameCamera& camera, const glm::dvec3& a,
                                                                 const glm::dvec3& b, double near) {
  const auto clipped = clip_to_near(camera, a, b, near);
  if (!clipped) return std::nullopt;
  const auto pa = project_point(camera, clipped->first, near * 0.5);
  const auto pb = project_point(camera, clipped->second, near * 0.5);
  if (!pa || !pb) return std::nullopt;
  return std::pair{pa->pixel, pb->pixel};
}

bool in_view(const FrameCamera& camera, const glm::dvec3& point, double near) {
  const auto projected = project_point(camera, point, near);
  if (!projected) return false;
  return projected->pixel.x >= 0.0 && projected->pixel.x <= camera.width && projected->pixel.y >= 0.0 &&
         projected->pixel.y <= camera.height;
}

std::vector<bool> classify_hidden(const render::RayTracer& tracer, const FrameCamera& camera,
                                  std::span<const glm::dvec3> points, double clearance) {
  std::vector<bool> hidden(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3& point = points[i];
    glm::dvec3 origin = camera.origin;
    glm::dvec3 direction = camera.forward;
    double distance = view_depth(camera, point);
    if (camera.projection == Projection::perspective) {
      const glm::dvec3 offset = point - camera.origin;
      distance = glm::length(offset);
      if (view_depth(camera, point) <= 0.0 || distance <= 0.0) continue;
      direction = offset / distance;
    } else {
      // The orthographic ray through the point's pixel starts on the image plane.
      const glm::dvec3 offset = point - camera.origin;
      origin = camera.origin + glm::dot(offset, camera.right) * camera.right + glm::dot(offset, camera.up) * camera.up;
      if (distance <= 0.0) continue;
    }
    const double reach = distance - clearance;
    if (reach <= 0.0) continue;
    hidden[i] = tracer.occluded(glm::vec3(origin), glm::vec3(direction), 0.0f, static_cast<float>(reach));
  }
  return hidden;
}

}  // namespace camanim
