// animation_cost: what an animated scene costs per frame before rendering: the
// animation evaluated and the time steps chosen for each moved instance, and
// Embree's instance update plus top-level commit (RenderScene::pose), against
// an eyelight frame of the same scene, side by side in one run (bench/README.md).
//
//   animation_cost truck          the milk truck (converted from Debian's glTF 1.0 copy)
//   animation_cost grid N         N spinning boxes on their own nodes, generated in memory
#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "camanim/camera/look_at.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "scene/milk_truck.hpp"

namespace {

using namespace camanim;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double load_average() {
  std::ifstream in("/proc/loadavg");
  double value = 0.0;
  in >> value;
  return value;
}

// n x n boxes of 12 triangles on a grid, each on its own node turning about +Y
// at its own rate (LINEAR keys every quarter turn), one clip.
Scene spinning_grid(int n) {
  Scene scene;
  scene.source = "grid";
  Material material;
  material.metallic_factor = 0.0f;
  scene.materials.push_back(material);
  Mesh mesh;
  MeshPrimitive box;
  for (int c = 0; c < 8; ++c) box.positions.emplace_back(c & 1 ? 0.3f : -0.3f, c & 2 ? 0.3f : -0.3f, c & 4 ? 0.1f : -0.1f);
  box.normals.assign(8, glm::vec3(0, 1, 0));
  box.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
  box.material = 0;
  mesh.primitives.push_back(box);
  scene.meshes.push_back(mesh);
  AnimationClip clip;
  clip.name = "spin";
  for (int i = 0; i < n * n; ++i) {
    SceneNode node;
    node.translation = {(i % n) - 0.5 * n, 0.0, (i / n) - 0.5 * n};
    scene.animation.nodes.push_back(node);
    MeshInstance instance;
    instance.mesh = 0;
    instance.node = i;
    instance.world_from_object = glm::translate(glm::dmat4(1.0), node.translation);
    scene.instances.push_back(instance);
    NodeChannel channel;
    channel.node = i;
    channel.property = NodeProperty::rotation;
    channel.sampler.components = 4;
    const double period = 1.0 + 0.01 * i;
    for (int k = 0; k <= 4; ++k) {
      channel.sampler.times.push_back(0.25 * period * k);
      const double half = 0.25 * 3.14159265358979323846 * k;
      for (double v : {0.0, std::sin(half), 0.0, std::cos(half)}) channel.sampler.values.push_back(v);
    }
    clip.channels.push_back(channel);
  }
  clip.end = 5.0;
  scene.animation.clips.push_back(clip);
  for (const MeshInstance& instance : scene.instances)
    for (const glm::vec3& p : box.positions) scene.world_bounds.extend(glm::dvec3(instance.world_from_object * glm::dvec4(glm::dvec3(p), 1.0)));
  return scene;
}

void measure(const Scene& scene, const glm::dvec3& eye, const glm::dvec3& target, int frames) {
  RenderSettings settings;
  settings.integrator = Integrator::eyelight;
  const auto build_start = Clock::now();
  RenderScene render_scene(scene, settings.lighting);
  std::printf("build_seconds %.4f\n", seconds_since(build_start));
  const SceneAnimator animator(scene, choose_clips(scene, "all", "bench"));
  std::printf("animated_instances %zu\n", animator.animated_instances().size());
  const FrameCamera camera = make_frame_camera({eye, look_at_rotation(eye, target, glm::dvec3(0, 1, 0), 0.0), 50.0}, 640, 360);
  double instant = 0.0, shutter = 0.0, evaluation = 0.0, commit = 0.0, render = 0.0;
  std::size_t steps = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 24.0;
    auto start = Clock::now();
    render_scene.pose(animator, t, t, true);
    instant += seconds_since(start);
    start = Clock::now();
    const render::MotionUpdateStats stats = render_scene.pose(animator, t - 0.25 / 24.0, t + 0.25 / 24.0, false);
    shutter += seconds_since(start);
    evaluation += stats.evaluation_seconds;
    commit += stats.seconds;
    steps += stats.time_steps;
    start = Clock::now();
    render_frame(render_scene, camera, settings, f);
    render += seconds_since(start);
  }
  const double n = frames;
  std::printf("pose_instant_seconds %.6f\n", instant / n);
  std::printf("pose_shutter_seconds %.6f\n", shutter / n);
  std::printf("pose_shutter_evaluation_seconds %.6f\n", evaluation / n);
  std::printf("pose_shutter_update_commit_seconds %.6f\n", commit / n);
  std::printf("time_steps_per_instance %.2f\n", static_cast<double>(steps) / n / static_cast<double>(std::max<std::size_t>(1, animator.animated_instances().size())));
  std::printf("eyelight_640x360_seconds %.6f\n", render / n);
  std::printf("shutter_pose_over_eyelight_frame %.4f\n", shutter / render);
  std::printf("load_average %.2f\n", load_average());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cost of scene animation per frame (posing and committing the animated instances)"};
  int frames = 24;
  app.add_option("--frames", frames, "frames measured")->capture_default_str();
  CLI::App* truck = app.add_subcommand("truck", "the milk truck");
  std::string folder = "/tmp/camanim-animation-cost";
  truck->add_option("--folder", folder, "where the converted truck is written")->capture_default_str();
  CLI::App* grid = app.add_subcommand("grid", "n x n spinning boxes");
  int n = 32;
  grid->add_option("N", n, "boxes per side")->capture_default_str();
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  if (truck->parsed()) {
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    GltfLoadOptions options;
    options.allow_outside_uris = true;
    const Scene scene = load_gltf(camanim::testing::convert_milk_truck(folder), options);
    measure(scene, {0.0, 1.2, 6.5}, {0.0, 1.0, 0.0}, frames);
  } else {
    const Scene scene = spinning_grid(n);
    std::printf("instances %zu\n", scene.instances.size());
    measure(scene, {0.0, 0.6 * n, 0.6 * n}, {0.0, 0.0, 0.0}, frames);
  }
  return 0;
}
