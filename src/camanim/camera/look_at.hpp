// Orientation from a look-at target, following glTF: the camera looks down its
// local -Z with +Y up; the result is the camera-to-world rotation.
#pragma once

#include <glm/glm.hpp>

#include "camanim/anim/quat_math.hpp"

namespace camanim {

// Camera-to-world rotation for a camera at `position` looking at `target`, with
// its +Y as close to `up` as possible, then rolled by `roll_degrees` about its
// own +Z (right-handed: positive roll turns the image clockwise on screen).
// Requires target != position and up not parallel to the view direction.
Quat look_at_rotation(const glm::dvec3& position, const glm::dvec3& target,
                      const glm::dvec3& up, double roll_degrees);

// Angle in degrees between `up` and the line of sight (0 or 180 = parallel).
double up_view_angle_degrees(const glm::dvec3& position, const glm::dvec3& target, const glm::dvec3& up);

// The camera's world-space axes for a camera-to-world rotation.
glm::dvec3 camera_forward(const Quat& world_from_camera);  // local -Z
glm::dvec3 camera_up(const Quat& world_from_camera);       // local +Y
glm::dvec3 camera_right(const Quat& world_from_camera);    // local +X

}  // namespace camanim
