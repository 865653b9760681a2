// The milk truck's wheel animation (Cesium's glTF 1.0 sample in Debian's
// assimp test models, converted to glTF 2.0 in a temporary folder: Debian has no 2.0
// copy that keeps the animation). Its wheels' rotation channel evaluates to its
// keys, the wheels turn between two scene times and the body does not move.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "camanim/base/files.hpp"
#include "camanim/pipeline/shot_session.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "scene/milk_truck.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;
using camanim::testing::kTruckFolder;

namespace {

bool truck_available() {
  if (fs::exists(kTruckFolder / "CesiumMilkTruck.gltf")) return true;
  if (std::getenv("CI")) FAIL("the milk truck is missing under CI: " << kTruckFolder);
  WARN("assimp-testmodels not installed; test skipped");
  return false;
}

}  // namespace

TEST_CASE("milk truck: the wheels' rotation channel evaluates to its keys and moves only the wheels", "[render][animation]") {
  if (!truck_available()) return;
  const TempFolder folder("milk_truck");
  GltfLoadOptions options;
  options.allow_outside_uris = true;  // the resources are symlinks to the system's copy
  const Scene scene = load_gltf(testing::convert_milk_truck(folder.path), options);
  REQUIRE(scene.animation.clips.size() == 2);
  const SceneAnimator animator(scene, choose_clips(scene, "all", "--animation"));
  // The two wheel instances (node "Wheels" and "Wheels__2_") move; the body does not.
  std::vector<std::string> moving;
  for (int instance : animator.animated_instances())
    moving.push_back(scene.animation.nodes[static_cast<std::size_t>(scene.instances[static_cast<std::size_t>(instance)].node)].name);
  std::sort(moving.begin(), moving.end());
  CHECK(moving == std::vector<std::string>{"Wheels", "Wheels__2_"});
  const NodeChannel& channel = scene.animation.clips[0].channels.at(0);
  REQUIRE(channel.property == NodeProperty::rotation);
  REQUIRE(channel.sampler.times.size() == 31);
  for (const std::size_t key : {std::size_t{0}, std::size_t{7}, std::size_t{15}, std::size_t{30}}) {
    INFO("key " << key);
    const double* q = &channel.sampler.values[4 * key];
    const glm::dmat3 expected = glm::mat3_cast(glm::normalize(glm::dquat(q[3], q[0], q[1], q[2])));
    const glm::dmat3 evaluated(animator.local_from_node(channel.node, channel.sampler.times[key]));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) CHECK(evaluated[c][r] == Approx(expected[c][r]).margin(1e-6));
  }
  // Between two scene times the wheel turns about its axle (z) and stays in place:
  // the centre of its geometry does not move in the world.
  const glm::dmat4 early = animator.local_from_node(channel.node, 0.1), late = animator.local_from_node(channel.node, 0.6);
  for (const int instance : animator.animated_instances()) {
    const MeshInstance& wheel = scene.instances[static_cast<std::size_t>(instance)];
    glm::dvec3 lower(1e300), upper(-1e300);
    for (const MeshPrimitive& primitive : scene.meshes[static_cast<std::size_t>(wheel.mesh)].primitives)
      for (const glm::vec3& p : primitive.positions) {
        lower = glm::min(lower, glm::dvec3(p));
        upper = glm::max(upper, glm::dvec3(p));
      }
    const glm::dvec4 centre(0.5 * (lower + upper), 1.0);
    const glm::dvec3 before(animator.world_from_object(instance, 0.1) * centre);
    const glm::dvec3 after(animator.world_from_object(instance, 0.6) * centre);
    CHECK(glm::length(after - before) < 0.01 * glm::length(upper - lower));
  }
  const double turned = std::acos(std::clamp(glm::dot(glm::dvec3(early[0]), glm::dvec3(late[0])), -1.0, 1.0));
  CHECK(turned > glm::radians(90.0));
  CHECK(std::abs(glm::dvec3(late[2]).z - 1.0) < 1e-9);  // the axle stays put
}

TEST_CASE("milk truck: rendered at two scene times, the wheels' pixels change and the body's do not", "[render][animation]") {
  if (!truck_available()) return;
  const TempFolder folder("milk_truck_render");
  const fs::path scene = testing::convert_milk_truck(folder.path);
  // From the side (the truck runs along x, up +Y), 4.5 m out on +z.
  const fs::path path = folder / "side.json";
  write_file_atomically(path, R"({"fps": 24, "resolution": [160, 80], "vfov": 40, "keyframes": [
    {"time": 0, "position": [0, 1.2, 6.5], "rotation": [0, 0, 0, 1]},
    {"time": 1, "position": [0, 1.2, 6.5], "rotation": [0, 0, 0, 1]}]})");
  ShotSpec spec;
  spec.scene_file = scene;
  spec.path_file = path;
  spec.allow_outside_uris = true;
  spec.settings.integrator = Integrator::eyelight;
  spec.settings.aov_albedo = true;  // the texture at each pixel's centre hit: no secondary rays
  SceneLibrary library;
  std::ostringstream log;
  const ShotSession session(ShotPlan(spec), library, log);
  const RenderedFrame first = session.render(0);
  const std::vector<float> albedo_then = first.image.albedo;
  const RenderedFrame later = session.render(10);  // 0.42 s later: the wheels turned about 120 degrees
  // Where the wheels can project: their world bounds at rest (a turning wheel keeps them), 1 px wider.
  std::size_t wheel_changes = 0, body_changes = 0;
  const FrameCamera& camera = first.camera;
  std::vector<bool> wheel(static_cast<std::size_t>(camera.width * camera.height), false);
  for (const MeshInstance& instance : session.scene().scene->instances) {
    const std::string& name = session.scene().scene->animation.nodes[static_cast<std::size_t>(instance.node)].name;
    if (name.rfind("Wheels", 0) != 0) continue;
    Bounds bounds;
    for (const MeshPrimitive& primitive : session.scene().scene->meshes[static_cast<std::size_t>(instance.mesh)].primitives)
      for (const glm::vec3& p : primitive.positions) bounds.extend(glm::dvec3(instance.world_from_object * glm::dvec4(glm::dvec3(p), 1.0)));
    glm::dvec2 low(1e30), high(-1e30);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p(corner & 1 ? bounds.upper.x : bounds.lower.x, corner & 2 ? bounds.upper.y : bounds.lower.y,
                         corner & 4 ? bounds.upper.z : bounds.lower.z);
      const std::optional<Projected> projected = project_point(camera, p);
      REQUIRE(projected);
      low = glm::min(low, projected->pixel);
      high = glm::max(high, projected->pixel);
    }
    for (int y = std::max(0, static_cast<int>(low.y) - 1); y <= std::min(camera.height - 1, static_cast<int>(high.y) + 1); ++y)
      for (int x = std::max(0, static_cast<int>(low.x) - 1); x <= std::min(camera.width - 1, static_cast<int>(high.x) + 1); ++x)
        wheel[static_cast<std::size_t>(y * camera.width + x)] = true;
  }
  for (std::size_t i = 0; i < wheel.size(); ++i) {
    bool changed = false;
    for (int c = 0; c < 3; ++c) changed = changed || later.image.albedo[3 * i + static_cast<std::size_t>(c)] != albedo_then[3 * i + static_cast<std::size_t>(c)];
    if (!changed) continue;
    (wheel[i] ? wheel_changes : body_changes)++;
  }
  INFO(wheel_changes << " wheel pixels and " << body_changes << " others changed");
  CHECK(wheel_changes > 30);
  CHECK(body_changes == 0);
}
