// Overlay geometry in a view: world segments clipped at the near plane and
// projected with FrameCamera (the code that generates the rendered rays), and
// which path samples the scene hides from the view, decided by Embree rays.
#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/camera/frame_camera.hpp"

namespace camanim {

namespace render {
class RayTracer;
}

// Distance in front of a perspective camera below which overlay geometry is
// clipped (world units). Orthographic views clip nothing: their origin sits
// outside what they frame.
inline constexpr double kOverlayNear = 1e-3;

// The part of the world segment a-b in front of the camera's near plane
// (depth > near), or nullopt when it lies wholly behind. A segment crossing
// the plane is cut at the crossing, never wrapped through infinity.
std::optional<std::pair<glm::dvec3, glm::dvec3>> clip_to_near(const FrameCamera& camera, const glm::dvec3& a,
                                                              const glm::dvec3& b, double near = kOverlayNear);

// The clipped segment in continuous pixel coordinates (see FrameCamera).
std::optional<std::pair<glm::dvec2, glm::dvec2>> project_segment(const FrameCamera& camera, const glm::dvec3& a,
                                                                 const glm::dvec3& b, double near = kOverlayNear);

// True where a world point projects inside the image (and in front of the camera).
bool in_view(const FrameCamera& camera, const glm::dvec3& point, double near = kOverlayNear);

// For each point: true when scene geometry lies between the view and the
// point, i.e. on the camera ray through the point's pixel, strictly before the
// point. Perspective rays start at the camera origin, orthographic rays on the
// image plane (origin + film offset) along the view axis. Points behind the
// camera are reported as not hidden (they are clipped when drawn). `clearance`
// (world units) is left free just before the point, so a point lying on a
// surface counts as visible.
std::vector<bool> classify_hidden(const render::RayTracer& tracer, const FrameCamera& camera,
                                  std::span<const glm::dvec3> points, double clearance = 1e-3);

}  // namespace camanim
