// FrameCamera: the flat per-frame camera that generates rays and projects points.
// Rendering and overlays both use it, so drawn and rendered geometry agree.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "camanim/anim/camera_track.hpp"

namespace camanim {

enum class Projection { perspective, orthographic };

// Pixel convention: pixel (i, j) covers [i, i+1] x [j, j+1] in continuous
// coordinates, row 0 at the top of the image; pixel centres are at +0.5.
struct FrameCamera {
  Projection projection = Projection::perspective;
  glm::dvec3 origin{0.0};
  glm::dvec3 right{1, 0, 0};    // world direction of camera +X
  glm::dvec3 up{0, 1, 0};       // world direction of camera +Y
  glm::dvec3 forward{0, 0, -1}; // world direction of camera -Z
  int width = 1;
  int height = 1;
  double tan_half_vfov = 0.41421356237309503;  // perspective
  double half_height = 1.0;                    // orthographic, world units
  double aperture_radius = 0.0;                // thin lens; 0 = pinhole
  double focus_distance = 1.0;

  double aspect() const { return static_cast<double>(width) / height; }
};

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit length
};

// Whether every ray this camera generates is finite and well inside what the
// ray tracer accepts (Embree asserts on rays with components beyond ~1.8e19
// in float): finite basis and lens, origin and lens within 1e16 metres.
bool is_renderable(const FrameCamera& camera);

// A camera for `pose` at the given resolution (perspective, pinhole).
FrameCamera make_frame_camera(const CameraPose& pose, int width, int height);

// Orthographic camera looking along `pose.rotation`'s -Z, showing 2*half_height units vertically.
FrameCamera make_orthographic_camera(const glm::dvec3& origin, const Quat& rotation,
                                     double half_height, int width, int height);

// Image-plane point (camera space, at distance 1 for perspective) for continuous pixel coordinates.
glm::dvec2 pixel_to_film(const FrameCamera& camera, glm::dvec2 pixel);

// Ray through continuous pixel coordinates (pinhole; lens sampling is the renderer's).
Ray generate_ray(const FrameCamera& camera, glm::dvec2 pixel);

struct Projected {
  glm::dvec2 pixel;  // continuous pixel coordinates
  double depth;      // distance along the view axis (camera -Z), world units
};

// Projects a world point; nullopt when it lies behind the camera (depth <= near),
// so lines are clipped by the caller, never wrapped around.
std::optional<Projected> project_point(const FrameCamera& camera, const glm::dvec3& world_point,
                                       double near = 1e-6);

}  // namespace camanim
