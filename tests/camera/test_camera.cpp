// Cameras by round trip: pixel -> ray -> projected pixel, for both projections.
#include <catch2/catch.hpp>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/camera/look_at.hpp"

using namespace camanim;

namespace {

CameraPose test_pose() {
  CameraPose pose;
  pose.position = {1.0, 2.0, 3.0};
  pose.rotation = look_at_rotation(pose.position, {-2.0, 0.5, -4.0}, {0, 1, 0}, 12.0);
  pose.vfov_degrees = 55.0;
  return pose;
}

}  // namespace

TEST_CASE("camera: pixel -> ray -> projection returns the same pixel (perspective)", "[unit][camera]") {
  const FrameCamera camera = make_frame_camera(test_pose(), 640, 360);
  for (double x : {0.0, 0.5, 100.25, 320.0, 639.5, 640.0}) {
    for (double y : {0.0, 0.5, 180.0, 359.75}) {
      const Ray ray = generate_ray(camera, {x, y});
      REQUIRE(glm::length(ray.direction) == Approx(1.0));
      const auto projected = project_point(camera, ray.origin + 7.3 * ray.direction);
      REQUIRE(projected.has_value());
      REQUIRE(std::abs(projected->pixel.x - x) < 1e-6);
      REQUIRE(std::abs(projected->pixel.y - y) < 1e-6);
    }
  }
}

TEST_CASE("camera: pixel -> ray -> projection returns the same pixel (orthographic)", "[unit][camera]") {
  const CameraPose pose = test_pose();
  const FrameCamera camera = make_orthographic_camera(pose.position, pose.rotation, 4.0, 300, 200);
  for (double x : {0.0, 37.5, 299.0}) {
    for (double y : {0.0, 150.5}) {
      const Ray ray = generate_ray(camera, {x, y});
      const auto projected = project_point(camera, ray.origin + 2.0 * ray.direction);
      REQUIRE(projected.has_value());
      REQUIRE(std::abs(projected->pixel.x - x) < 1e-6);
      REQUIRE(std::abs(projected->pixel.y - y) < 1e-6);
      REQUIRE(projected->depth == Approx(2.0));
    }
  }
}

TEST_CASE("camera: the centre pixel looks forward and the vfov spans the height", "[unit][camera]") {
  CameraPose pose;
  pose.vfov_degrees = 90.0;
  const FrameCamera camera = make_frame_camera(pose, 200, 100);
  REQUIRE(glm::length(generate_ray(camera, {100, 50}).direction - glm::dvec3(0, 0, -1)) < 1e-12);
  // With 90 degrees vertical the top edge centre is 45 degrees up; +Y up, row 0 at the top.
  const glm::dvec3 top = generate_ray(camera, {100, 0}).direction;
  REQUIRE(glm::degrees(std::atan2(top.y, -top.z)) == Approx(45.0));
  const glm::dvec3 right = generate_ray(camera, {200, 50}).direction;
  REQUIRE(right.x > 0.0);
  REQUIRE(glm::degrees(std::atan2(right.x, -right.z)) == Approx(glm::degrees(std::atan(2.0))));
}

TEST_CASE("camera: points behind the camera are clipped, not wrapped", "[unit][camera]") {
  const FrameCamera camera = make_frame_camera(test_pose(), 640, 360);
  REQUIRE_FALSE(project_point(camera, camera.origin - 3.0 * camera.forward).has_value());
  REQUIRE_FALSE(project_point(camera, camera.origin + camera.right).has_value());
  REQUIRE(project_point(camera, camera.origin + 0.5 * camera.forward).has_value());
}
