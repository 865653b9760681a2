// Scene-aware lint on scenes built in code, with answers known in advance: a
// wall crossed between two keys, a key inside a closed box, a camera inside
// closed geometry (and not inside an open ground plane or an inward-facing
// room), near misses against the camera radius, and a view of the sky alone.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "camanim/path/path_file.hpp"
#include "camanim/pipeline/scene_lint.hpp"
#include "camanim/render/ray_tracer.hpp"
#include "camanim/render/scene_geometry.hpp"
#include "camanim/render/scene_probes.hpp"
#include "render/test_scenes.hpp"

using namespace camanim;

namespace {

// A closed box, outward faces wound counter-clockwise seen from outside.
MeshPrimitive make_box(glm::vec3 centre, glm::vec3 half) {
  MeshPrimitive box;
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {1.0f, -1.0f}) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0.0f) std::swap(u, v);  // keeps u x v = n
      const auto base = static_cast<std::uint32_t>(box.positions.size());
      for (const glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        box.positions.push_back(centre + (n + corner.x * u + corner.y * v) * half);
        box.normals.push_back(n);
      }
      box.indices.insert(box.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return box;
}

// A quad at z spanning [x0, x1] x [y0, y1], facing +Z (open: one sheet).
MeshPrimitive make_wall(float x0, float x1, float y0, float y1, float z) {
  MeshPrimitive quad;
  quad.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  quad.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
  quad.indices = {0, 1, 2, 0, 2, 3};
  return quad;
}

// A horizontal quad at y, facing +Y.
MeshPrimitive make_ground(float size, float y) {
  MeshPrimitive quad;
  quad.positions = {{-size, y, size}, {size, y, size}, {size, y, -size}, {-size, y, -size}};
  quad.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
  quad.indices = {0, 1, 2, 0, 2, 3};
  return quad;
}

// Each primitive its own mesh, drawn once, and the BVH over them.
struct TracedScene {
  Scene scene;
  std::unique_ptr<render::SceneGeometry> geometry;
  std::unique_ptr<render::RayTracer> tracer;

  explicit TracedScene(const std::vector<std::pair<std::string, MeshPrimitive>>& meshes) {
    scene.source = "built in code";
    for (const auto& [name, primitive] : meshes) {
      for (const glm::vec3& p : primitive.positions) scene.world_bounds.extend(glm::dvec3(p));
      MeshInstance instance;
      instance.mesh = static_cast<int>(scene.meshes.size());
      instance.node = instance.mesh;
      scene.meshes.push_back({name, {primitive}});
      scene.instances.push_back(instance);
    }
    geometry = std::make_unique<render::SceneGeometry>(scene);
    tracer = std::make_unique<render::RayTracer>(*geometry);
  }
};

// A path (JSON text) shot and checked against a scene.
struct Linted {
  CameraPath path;
  std::unique_ptr<Shot> shot;
  SceneLintReport report;
};

Linted lint_text(const TracedScene& scene, const std::string& text, const SceneLintLimits& limits = {}) {
  Linted linted{parse_path_text(text, "scene_lint.json"), nullptr, {}};
  linted.shot = std::make_unique<Shot>(linted.path);
  linted.report = lint_scene(linted.path, *linted.shot, *scene.tracer, limits);
  return linted;
}

std::vector<SceneFinding> of_check(const SceneLintReport& report, const std::string& check) {
  std::vector<SceneFinding> out;
  for (const SceneFinding& finding : report.findings)
    if (finding.check == check) out.push_back(finding);
  return out;
}

// The report's one finding of `check`, which must span every frame of the shot.
SceneFinding whole_shot_finding(const SceneLintReport& report, const std::string& check, const Shot& shot) {
  const auto found = of_check(report, check);
  REQUIRE(found.size() == 1);
  CHECK(found.front().frames.first == 0);
  CHECK(found.front().frames.last == shot.frame_count() - 1);
  return found.front();
}

void print(const SceneLintReport& report) {
  for (const SceneFinding& finding : report.findings) UNSCOPED_INFO(finding.check << " " << finding.item << ": " << finding.message);
}

}  // namespace

TEST_CASE("scene lint: a wall between two keys is reported at the crossing frames", "[render][lint]") {
  const float wall_z = 0.37f;
  const TracedScene scene({{"wall", make_wall(-5.0f, 5.0f, 0.0f, 4.0f, wall_z)}});
  const CameraPath path = parse_path_text(R"({"fps": 24, "resolution": [320, 180], "keyframes": [
      {"time": 0, "position": [0, 1.7, 5], "look_at": [0, 1.7, -10]},
      {"time": 3, "position": [0, 1.7, -5], "look_at": [0, 1.7, -10]}]})", "wall.json");
  const Shot shot(path);
  // The analytic crossing: the shot time at which the path's z reaches the wall, by bisection on the spline.
  double lower = shot.frame_time(0), upper = shot.frame_time(shot.frame_count() - 1);
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (lower + upper);
    (shot.sample_at_time(middle).pose.position.z > wall_z ? lower : upper) = middle;
  }
  const double crossing_frame = (lower - shot.frame_time(0)) * shot.fps();

  const SceneLintReport report = lint_scene(path, shot, *scene.tracer);
  print(report);
  const auto collisions = of_check(report, kCheckCollision);
  REQUIRE(collisions.size() == 1);
  const SceneFinding& hit = collisions.front();
  INFO("crossing at frame " << crossing_frame << ", reported " << hit.item);
  CHECK(hit.frames.first <= crossing_frame);
  CHECK(hit.frames.last >= crossing_frame);
  CHECK(hit.frames.first >= std::floor(crossing_frame) - 1);
  CHECK(hit.frames.last <= std::ceil(crossing_frame) + 1);
  CHECK(hit.message.find("passes through mesh 'wall' (node 0)") != std::string::npos);
  CHECK(hit.nearest_key == 0);  // the crossing is before the middle of the shot
  CHECK(hit.begin_time == Approx(shot.frame_time(hit.frames.first)));
  // An open sheet: never "inside", and the keys are clear of it.
  CHECK(of_check(report, kCheckInside).empty());
  CHECK(of_check(report, kCheckKeyInside).empty());
  REQUIRE_FALSE(report.colliding.empty());
  CHECK(report.colliding.front().first == hit.frames.first);
}

TEST_CASE("scene lint: a key inside a closed box is reported", "[render][lint]") {
  const TracedScene scene({{"box", make_box({0.0f, 1.7f, 0.0f}, {0.6f, 0.6f, 0.6f})}});
  const CameraPath path = parse_path_text(R"({"fps": 24, "resolution": [320, 180], "keyframes": [
      {"time": 0, "position": [3, 1.7, 8], "look_at": [0, 1.7, 0]},
      {"time": 2, "position": [0, 1.7, 0], "rotation": [0, 0, 0, 1]},
      {"time": 4, "position": [-3, 1.7, -8], "rotation": [0, 0, 0, 1]}]})", "key_in_box.json");
  const Shot shot(path);
  const SceneLintReport report = lint_scene(path, shot, *scene.tracer);
  print(report);
  const auto keys = of_check(report, kCheckKeyInside);
  REQUIRE(keys.size() == 1);
  CHECK(keys.front().item == "keyframes[1]");
  CHECK(keys.front().frames.first == 48);
  CHECK(keys.front().message.find("mesh 'box'") != std::string::npos);
  // The frames round the key are inside too, as one range holding frame 48.
  const auto inside = of_check(report, kCheckInside);
  REQUIRE(inside.size() == 1);
  CHECK(inside.front().frames.first < 48);
  CHECK(inside.front().frames.last > 48);
  CHECK(inside.front().nearest_key == 1);
}

TEST_CASE("scene lint: a camera inside closed geometry, but not in an open mesh or an inward-facing room",
          "[render][lint]") {
  const CameraPath path = parse_path_text(R"({"fps": 12, "resolution": [320, 180], "keyframes": [
      {"time": 0, "position": [-1, 1.5, 0], "look_at": [0, 1.5, -5]},
      {"time": 2, "position": [1, 1.5, 0], "look_at": [0, 1.5, -5]}]})", "inside.json");
  const Shot shot(path);
  SECTION("a solid block round the whole path: one range, every frame") {
    const TracedScene scene({{"block", make_box({0.0f, 1.5f, 0.0f}, {3.0f, 3.0f, 3.0f})}});
    const SceneLintReport report = lint_scene(path, shot, *scene.tracer);
    print(report);
    whole_shot_finding(report, kCheckInside, shot);
    // What a camera inside a solid sees is not reported on top.
    CHECK(of_check(report, kCheckCoverage).empty());
    CHECK(of_check(report, kCheckNearClip).empty());
    CHECK(render::inside_closed_geometry(*scene.tracer, {0.0, 1.5, 0.0}).votes == render::kInsideRays);
  }
  SECTION("an open ground plane under the camera and an inward-facing room are not solids") {
    MeshPrimitive room = testing::make_sphere(10.0f, 16, 32, /*inward=*/true);
    const TracedScene scene({{"ground", make_ground(50.0f, 0.0f)}, {"room", room}});
    const SceneLintReport report = lint_scene(path, shot, *scene.tracer);
    print(report);
    CHECK(report.findings.empty());
    CHECK(render::inside_closed_geometry(*scene.tracer, {0.0, 1.5, 0.0}).votes < render::kInsideVotes);
  }
}

TEST_CASE("scene lint: the camera radius decides a near miss", "[render][lint]") {
  // The path runs 0.08 units beside a wall, parallel to it.
  const TracedScene scene({{"wall", make_wall(-5.0f, 5.0f, 0.0f, 4.0f, -0.08f)}});
  const CameraPath path = parse_path_text(R"({"fps": 12, "resolution": [320, 180], "keyframes": [
      {"time": 0, "position": [-2, 1.5, 0], "look_at": [-2, 1.5, 10]},
      {"time": 2, "position": [2, 1.5, 0], "look_at": [2, 1.5, 10]}]})", "beside.json");
  const Shot shot(path);
  SceneLintLimits limits;
  limits.camera_radius = 0.1;
  const SceneLintReport wide = lint_scene(path, shot, *scene.tracer, limits);
  print(wide);
  CHECK(whole_shot_finding(wide, kCheckCollision, shot).message.find("comes closer than its radius") != std::string::npos);
  limits.camera_radius = 0.05;
  CHECK(of_check(lint_scene(path, shot, *scene.tracer, limits), kCheckCollision).empty());
}

TEST_CASE("scene lint: a view of the sky alone is flagged, as one range", "[render][lint]") {
  const TracedScene scene({{"ground", make_ground(50.0f, 0.0f)}});
  const Linted sky = lint_text(scene, R"({"fps": 12, "resolution": [320, 180], "keyframes": [
      {"time": 0, "position": [0, 2, 0], "look_at": [0, 12, -10]},
      {"time": 2, "position": [2, 2, 0], "look_at": [2, 13, -10]}]})");
  print(sky.report);
  CHECK(whole_shot_finding(sky.report, kCheckCoverage, *sky.shot).message.find("covers at most 0%") != std::string::npos);
  CHECK(sky.report.findings.size() == 1);

  // Looking down at the ground from above: clean.
  const Linted ground = lint_text(scene, R"({"fps": 12, "resolution": [320, 180], "keyframes": [
      {"time": 0, "position": [0, 2, 0], "look_at": [0, 0, -6]},
      {"time": 2, "position": [2, 2, 0], "look_at": [2, 0, -6]}]})");
  print(ground.report);
  CHECK(ground.report.findings.empty());
}

TEST_CASE("scene lint: geometry in view closer than the near clearance", "[render][lint]") {
  // The camera stops 0.15 in front of a wall it faces.
  const TracedScene scene({{"wall", make_wall(-5.0f, 5.0f, 0.0f, 4.0f, -3.15f)}});
  const CameraPath path = parse_path_text(R"({"fps": 12, "resolution": [320, 180], "keyframes": [
      {"time": 0, "position": [0, 1.5, 0], "rotation": [0, 0, 0, 1]},
      {"time": 2, "position": [0, 1.5, -3], "rotation": [0, 0, 0, 1]}]})", "near.json");
  const Shot shot(path);
  const SceneLintReport report = lint_scene(path, shot, *scene.tracer);
  print(report);
  const auto near = of_check(report, kCheckNearClip);
  REQUIRE(near.size() == 1);
  CHECK(near.front().frames.last == shot.frame_count() - 1);
  CHECK(near.front().nearest_key == 1);
  CHECK(of_check(report, kCheckCollision).empty());  // 0.15 clear of a 0.1 camera
}

TEST_CASE("scene lint: bad limits are refused naming the option", "[unit][lint]") {
  SceneLintLimits limits;
  CHECK_NOTHROW(check_scene_lint_limits(limits));
  limits.camera_radius = -1.0;
  CHECK_THROWS_WITH(check_scene_lint_limits(limits), Catch::Matchers::Contains("--camera-radius"));
  limits = {};
  limits.min_coverage = 1.5;
  CHECK_THROWS_WITH(check_scene_lint_limits(limits), Catch::Matchers::Contains("--min-coverage"));
  limits = {};
  limits.near_clearance = std::nan("");
  CHECK_THROWS_WITH(check_scene_lint_limits(limits), Catch::Matchers::Contains("--near-clearance"));
}
