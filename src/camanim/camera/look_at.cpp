#include "camanim/camera/look_at.hpp"

#include <cmath>

namespace camanim {

Quat look_at_rotation(const glm::dvec3& position, const glm::dvec3& target,
                      const glm::dvec3& up, double roll_degrees) {
  const glm::dvec3 backward = glm::normalize(position - target);  // camera +Z
  const glm::dvec3 right = glm::normalize(glm::cross(up, backward));
  const glm::dvec3 true_up = glm::cross(backward, right);
  const glm::dmat3 world_from_camera(right, true_up, backward);
  const Quat look = glm::normalize(glm::quat_cast(world_from_camera));
  const Quat roll = glm::angleAxis(glm::radians(roll_degrees), glm::dvec3(0.0, 0.0, 1.0));
  return glm::normalize(look * roll);
}

double up_view_angle_degrees(const glm::dvec3& position, const glm::dvec3& target, const glm::dvec3& up) {
  const glm::dvec3 view = glm::normalize(target - position);
  const glm::dvec3 up_unit = glm::normalize(up);
  // atan2 keeps precision for nearly parallel vectors, where acos(dot) does not.
  return glm::degrees(std::atan2(glm::length(glm::cross(view, up_unit)), glm::dot(view, up_unit)));
}

glm::dvec3 camera_forward(const Quat& world_from_camera) { return world_from_camera * glm::dvec3(0, 0, -1); }
glm::dvec3 camera_up(const Quat& world_from_camera) { return world_from_camera * glm::dvec3(0, 1, 0); }
glm::dvec3 camera_right(const Quat& world_from_camera) { return world_from_camera * glm::dvec3(1, 0, 0); }

}  // namespace camanim
