// Overlay geometry: projection to pixels (perspective and orthographic),
// near-plane clipping, and visibility by Embree rays on a scene built in code.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "camanim/camera/look_at.hpp"
#include "camanim/overlay/overview.hpp"
#include "camanim/overlay/projection.hpp"
#include "camanim/render/ray_tracer.hpp"
#include "camanim/render/scene_geometry.hpp"

using namespace camanim;

namespace {

// A camera at `position` looking down -Z (+Y up, +X right).
FrameCamera looking_down_minus_z(const glm::dvec3& position, double vfov_degrees, int width, int height) {
  CameraPose pose;
  pose.position = position;
  pose.rotation = Quat(1.0, 0.0, 0.0, 0.0);
  pose.vfov_degrees = vfov_degrees;
  return make_frame_camera(pose, width, height);
}

void check_pixel(const std::optional<Projected>& projected, glm::dvec2 expected) {
  REQUIRE(projected);
  INFO("projected (" << projected->pixel.x << ", " << projected->pixel.y << "), expected (" << expected.x << ", " << expected.y << ")");
  CHECK(std::abs(projected->pixel.x - expected.x) <= 0.5);
  CHECK(std::abs(projected->pixel.y - expected.y) <= 0.5);
}

// One quad (two triangles) spanning [x0, x1] x [y0, y1] at depth z, facing +Z.
Scene wall_scene(double x0, double x1, double y0, double y1, double z) {
  Scene scene;
  scene.source = "wall (built in code)";
  MeshPrimitive quad;
  quad.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  quad.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
  quad.indices = {0, 1, 2, 0, 2, 3};
  scene.meshes.push_back({"wall", {quad}});
  MeshInstance instance;
  instance.mesh = 0;
  instance.node = 0;
  scene.instances.push_back(instance);
  for (const glm::vec3& p : quad.positions) scene.world_bounds.extend(glm::dvec3(p));
  return scene;
}

}  // namespace

TEST_CASE("overlay: a known point projects to the expected pixel (perspective)", "[render]") {
  // vfov 90 degrees: tan(45) = 1; 200x100 gives aspect 2.
  const FrameCamera camera = looking_down_minus_z({0.0, 0.0, 0.0}, 90.0, 200, 100);
  check_pixel(project_point(camera, {0.0, 0.0, -5.0}), {100.0, 50.0});
  // x/z = 0.5 -> ndc 0.25 -> (1.25 / 2) * 200; y/z = 0.25 -> ndc 0.25 -> (0.75 / 2) * 100.
  check_pixel(project_point(camera, {1.0, 0.5, -2.0}), {125.0, 37.5});
  check_pixel(project_point(camera, {-4.0, -2.0, -2.0}), {0.0, 100.0});  // the bottom-left corner
  // Round trip with ray generation: the pixel a ray leaves through is where its points project.
  const glm::dvec2 pixel(37.3, 81.9);
  const Ray ray = generate_ray(camera, pixel);
  const auto back = project_point(camera, ray.origin + 7.0 * ray.direction);
  REQUIRE(back);
  CHECK(glm::length(back->pixel - pixel) < 1e-9);
}

TEST_CASE("overlay: a known point projects to the expected pixel (orthographic overview)", "[render]") {
  // Framed points 20 x 10 units in x/z: the top view looks down -Y with +X right and -Z up,
  // half height max(5, 10 / aspect 2) = 5 with no margin.
  const std::vector<glm::dvec3> framed = {{-10.0, 0.0, -5.0}, {10.0, 0.0, 5.0}};
  const FrameCamera top = frame_overview(OverviewView::top, framed, 200, 100, 0.0);
  REQUIRE(top.projection == Projection::orthographic);
  CHECK(top.half_height == Approx(5.0));
  check_pixel(project_point(top, {0.0, 0.0, 0.0}), {100.0, 50.0});
  check_pixel(project_point(top, {10.0, 0.0, 5.0}), {200.0, 100.0});
  check_pixel(project_point(top, {5.0, 3.0, -2.5}), {150.0, 25.0});  // height does not move a point in a plan
  // Round trip: an orthographic ray through a pixel, any distance along it, projects back there.
  const glm::dvec2 pixel(12.25, 77.75);
  const Ray ray = generate_ray(top, pixel);
  const auto back = project_point(top, ray.origin + 3.5 * ray.direction);
  REQUIRE(back);
  CHECK(glm::length(back->pixel - pixel) < 1e-9);
  // Everything framed lies in front of the orthographic camera.
  for (const glm::dvec3& p : framed) CHECK(glm::dot(p - top.origin, top.forward) > 0.0);
}

TEST_CASE("overlay: automatic overviews frame every point inside the image", "[render]") {
  const std::vector<glm::dvec3> framed = {{-3.0, 0.0, -18.0}, {4.0, 6.0, 16.0}, {0.5, 1.7, 2.0}};
  for (const OverviewViewInfo& info : kOverviewViews) {
    INFO(info.name);
    const FrameCamera camera = frame_overview(info.value, framed, 320, 180, 0.05);
    for (const glm::dvec3& corner : box_corners(Bounds{{-3.0, 0.0, -18.0}, {4.0, 6.0, 16.0}})) {
      const auto p = project_point(camera, corner);
      REQUIRE(p);
      CHECK(p->pixel.x >= 320 * 0.05 - 0.5);
      CHECK(p->pixel.x <= 320 * 0.95 + 0.5);
      CHECK(p->pixel.y >= 180 * 0.05 - 0.5);
      CHECK(p->pixel.y <= 180 * 0.95 + 0.5);
    }
  }
}

TEST_CASE("overlay: points behind the camera are clipped, not wrapped", "[render]") {
  const FrameCamera camera = looking_down_minus_z({0.0, 0.0, 0.0}, 90.0, 200, 100);
  CHECK_FALSE(project_point(camera, {0.0, 0.0, 3.0}));
  CHECK_FALSE(project_segment(camera, {0.0, 0.0, 1.0}, {2.0, 1.0, 5.0}));  // wholly behind
  CHECK_FALSE(in_view(camera, {0.0, 0.0, 3.0}));

  // A segment from in front, at x = +1, to behind the camera. Projecting the
  // behind end naively would wrap it to the left (x / z < 0); clipped, the
  // segment runs off to the right, the side it is on.
  const auto segment = project_segment(camera, {1.0, 0.0, -1.0}, {1.0, 0.0, 1.0});
  REQUIRE(segment);
  check_pixel(project_point(camera, {1.0, 0.0, -1.0}), segment->first);
  CHECK(segment->second.x > 200.0);
  CHECK(std::isfinite(segment->second.x));
  CHECK(segment->second.y == Approx(50.0));

  // The same from the other direction keeps its order.
  const auto reversed = project_segment(camera, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0});
  REQUIRE(reversed);
  CHECK(reversed->first.x > 200.0);
  CHECK(reversed->second.x == Approx(150.0));

  // The clip point lies on the near plane.
  const auto world = clip_to_near(camera, {1.0, 0.0, -1.0}, {1.0, 0.0, 1.0}, 0.25);
  REQUIRE(world);
  CHECK(-world->second.z == Approx(0.25).epsilon(1e-5));

  // Orthographic views clip nothing (their origin is outside what they frame).
  const FrameCamera ortho = make_orthographic_camera({0.0, 0.0, 10.0}, Quat(1.0, 0.0, 0.0, 0.0), 5.0, 200, 100);
  CHECK(clip_to_near(ortho, {0.0, 0.0, 20.0}, {0.0, 0.0, 30.0}));
}

TEST_CASE("overlay: exactly the path samples behind a wall are classified hidden", "[render]") {
  // A 2 x 2 wall at z = 0 between the view (z = +10) and a row of samples at z = -5.
  const Scene scene = wall_scene(-1.0, 1.0, -1.0, 1.0, 0.0);
  const render::SceneGeometry geometry(scene);
  const render::RayTracer tracer(geometry);
  std::vector<glm::dvec3> samples;
  for (int i = -7; i <= 7; ++i) samples.push_back({0.4 * i, 0.0, -5.0});
  samples.push_back({0.0, 0.0, 2.0});   // in front of the wall
  samples.push_back({0.0, 0.0, -0.01});  // just behind the wall: hidden
  samples.push_back({0.0, 0.0, 0.0});   // on the wall: visible (clearance)

  SECTION("perspective: rays from the camera centre") {
    // The ray to (x, 0, -5) crosses z = 0 at 2x/3: hidden when |x| < 1.5, i.e. |i| <= 3.
    const FrameCamera view = looking_down_minus_z({0.0, 0.0, 10.0}, 60.0, 160, 90);
    const std::vector<bool> hidden = classify_hidden(tracer, view, samples);
    REQUIRE(hidden.size() == samples.size());
    for (int i = -7; i <= 7; ++i) {
      INFO("sample x = " << 0.4 * i);
      CHECK(hidden[static_cast<std::size_t>(i + 7)] == (std::abs(i) <= 3));
    }
    CHECK_FALSE(hidden[15]);
    CHECK(hidden[16]);
    CHECK_FALSE(hidden[17]);
  }
  SECTION("orthographic: parallel rays from the image plane") {
    // Parallel rays: hidden when |x| < 1, i.e. |i| <= 2.
    const FrameCamera view = make_orthographic_camera({0.0, 0.0, 10.0}, Quat(1.0, 0.0, 0.0, 0.0), 4.0, 160, 90);
    const std::vector<bool> hidden = classify_hidden(tracer, view, samples);
    for (int i = -7; i <= 7; ++i) {
      INFO("sample x = " << 0.4 * i);
      CHECK(hidden[static_cast<std::size_t>(i + 7)] == (std::abs(i) <= 2));
    }
    CHECK_FALSE(hidden[15]);
    CHECK(hidden[16]);
  }
  SECTION("points behind a perspective camera are not classified (they are clipped)") {
    const FrameCamera view = looking_down_minus_z({0.0, 0.0, -10.0}, 60.0, 160, 90);
    const std::vector<glm::dvec3> behind = {{0.0, 0.0, 5.0}};
    CHECK_FALSE(classify_hidden(tracer, view, behind)[0]);
  }
}
