// The light tree: a proper distribution over the lights for every receiver, that
// sample() and pmf() agree on, that never picks what cannot light the point,
// and that an image rendered with it converges to the power-sampled one.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "camanim/camera/look_at.hpp"
#include "camanim/render/light_tree.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/render/sampling.hpp"
#include "test_scenes.hpp"

using namespace camanim;
using namespace camanim::render;

namespace {

// A mix of small one- and two-sided triangles, point lights and spot lights in a 20 m box.
std::vector<LightBounds> random_lights(int count) {
  Pcg32 rng(7, 11);
  std::vector<LightBounds> lights;
  for (int i = 0; i < count; ++i) {
    LightBounds light;
    const glm::vec3 p = 20.0f * glm::vec3(rng.next_float(), rng.next_float(), rng.next_float()) - 10.0f;
    light.intensity = 0.1f + 10.0f * rng.next_float();
    switch (i % 4) {
      case 0:
      case 1:  // a triangle about 0.2 m across
        light.lower = p;
        light.upper = p + 0.2f * glm::vec3(rng.next_float(), rng.next_float(), rng.next_float());
        light.axis = sample_sphere(rng.next_2d());
        light.cos_theta_o = 1.0f;
        light.cos_theta_e = 0.0f;
        light.two_sided = i % 4 == 1;
        break;
      case 2:  // point light
        light.lower = light.upper = p;
        light.cos_theta_o = -1.0f;
        light.cos_theta_e = 0.0f;
        break;
      default:  // spot light
        light.lower = light.upper = p;
        light.axis = sample_sphere(rng.next_2d());
        light.cos_theta_o = std::cos(0.3f);
        light.cos_theta_e = std::cos(0.4f);
        break;
    }
    lights.push_back(light);
  }
  return lights;
}

}  // namespace

TEST_CASE("light tree: sample() reports pmf(), and fails exactly as often as the probabilities fall short of one",
          "[unit]") {
  // Descent stops (no light) where both children's bounds are zero although their
  // parent's was not: that mass belongs to lights that cannot reach the point.
  const std::vector<LightBounds> lights = random_lights(300);
  const LightTree tree(lights);
  REQUIRE(tree.node_count() > 2 * 300 / LightTree::kLeafSize);
  Pcg32 rng(3, 5);
  int lit_receivers = 0;
  double mean_sum = 0.0;
  for (int r = 0; r < 40; ++r) {
    const glm::vec3 point = 24.0f * glm::vec3(rng.next_float(), rng.next_float(), rng.next_float()) - 12.0f;
    const glm::vec3 normal = sample_sphere(rng.next_2d());
    double sum = 0.0;
    for (std::uint32_t i = 0; i < lights.size(); ++i) sum += tree.pmf(point, normal, i);
    REQUIRE(sum <= 1.0 + 1e-4);
    constexpr int kSamples = 4096;
    int chosen = 0;
    for (int k = 0; k < kSamples; ++k) {
      const float u = (static_cast<float>(k) + 0.5f) / kSamples;
      const LightTree::Choice choice = tree.sample(point, normal, u);
      if (!(choice.pmf > 0.0f)) continue;
      ++chosen;
      REQUIRE(choice.pmf == Approx(tree.pmf(point, normal, choice.light)).epsilon(1e-4));
    }
    REQUIRE(static_cast<double>(chosen) / kSamples == Approx(sum).margin(0.005));
    if (sum > 0.0) ++lit_receivers;
    mean_sum += sum / 40.0;
  }
  REQUIRE(lit_receivers > 30);
  REQUIRE(mean_sum > 0.6);  // most descents find a light, though many random receivers face away from most lights
}

TEST_CASE("light tree: sampling frequencies follow pmf() and favour the near light", "[unit]") {
  const std::vector<LightBounds> lights = random_lights(64);
  const LightTree tree(lights);
  const glm::vec3 point = glm::vec3(lights[10].lower) + glm::vec3(0.0f, 0.5f, 0.0f);  // just above a point light
  const glm::vec3 normal(0.0f, -1.0f, 0.0f);
  constexpr int kSamples = 1 << 16;
  std::vector<int> hits(lights.size(), 0);
  for (int k = 0; k < kSamples; ++k) {
    const LightTree::Choice choice = tree.sample(point, normal, (static_cast<float>(k) + 0.5f) / kSamples);
    if (choice.pmf > 0.0f) ++hits[choice.light];
  }
  for (std::uint32_t i = 0; i < lights.size(); ++i)
    REQUIRE(static_cast<double>(hits[i]) / kSamples == Approx(tree.pmf(point, normal, i)).margin(2e-3));
  // The light 0.5 m away, one of 64 in a 20 m box, takes many times its uniform share
  // (the clusters above it hold the point inside their bounds, which caps their distance term).
  REQUIRE(static_cast<double>(hits[10]) / kSamples > 8.0 / 64.0);
}

TEST_CASE("light tree: clusters behind the receiver or facing away from it are never chosen", "[unit]") {
  // Leaves hold up to kLeafSize lights chosen by intensity, so the clusters here are
  // one leaf each: ceiling panels shining down, and bright point lights under the floor.
  std::vector<LightBounds> lights;
  for (int i = 0; i < static_cast<int>(LightTree::kLeafSize); ++i) {
    const float x = 0.5f * static_cast<float>(i);
    LightBounds panel;
    panel.lower = glm::vec3(x - 0.1f, 1.0f, -0.1f);
    panel.upper = glm::vec3(x + 0.1f, 1.0f, 0.1f);
    panel.axis = glm::vec3(0.0f, -1.0f, 0.0f);
    panel.intensity = 1.0f;
    lights.push_back(panel);
    LightBounds bulb;
    bulb.lower = bulb.upper = glm::vec3(x, -1.0f, 0.0f);
    bulb.cos_theta_o = -1.0f;
    bulb.intensity = 100.0f;
    lights.push_back(bulb);
  }
  const LightTree tree(lights);
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  double panels = 0.0, bulbs = 0.0, panels_from_above = 0.0;
  for (std::uint32_t i = 0; i < lights.size(); ++i) {
    (i % 2 ? bulbs : panels) += tree.pmf(glm::vec3(0.0f), up, i);
    if (i % 2 == 0) panels_from_above += tree.pmf(glm::vec3(0.0f, 2.0f, 0.0f), -up, i);
  }
  REQUIRE(panels == Approx(1.0));
  REQUIRE(bulbs == 0.0);
  // Above the panels, which face away, only the bulbs below can reach a surface facing down.
  REQUIRE(panels_from_above == 0.0);
  for (int k = 0; k < 16; ++k) {
    const float u = (static_cast<float>(k) + 0.5f) / 16.0f;
    REQUIRE(tree.sample(glm::vec3(0.0f), up, u).light % 2 == 0);
    REQUIRE(tree.sample(glm::vec3(0.0f, 2.0f, 0.0f), up, u).pmf == 0.0f);
  }
}

TEST_CASE("render: the light tree converges to the image of power sampling", "[render]") {
  // A grey floor lit by a row of small emissive spheres at different heights and a point light.
  Scene scene;
  scene.source = "test";
  Material floor;
  floor.base_color_factor = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
  floor.metallic_factor = 0.0f;
  floor.roughness_factor = 0.8f;
  floor.double_sided = true;
  Material glow = floor;
  glow.emissive_factor = glm::vec3(1.0f, 0.8f, 0.5f);
  glow.emissive_strength = 20.0f;
  scene.materials = {floor, glow};
  MeshPrimitive plane;
  plane.positions = {{-4.0f, 0.0f, -4.0f}, {4.0f, 0.0f, -4.0f}, {4.0f, 0.0f, 4.0f}, {-4.0f, 0.0f, 4.0f}};
  plane.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
  plane.indices = {0, 2, 1, 0, 3, 2};
  plane.material = 0;
  MeshPrimitive bulb = testing::make_sphere(0.1f, 6, 12);
  bulb.material = 1;
  Mesh floor_mesh, bulb_mesh;
  floor_mesh.primitives.push_back(plane);
  bulb_mesh.primitives.push_back(bulb);
  scene.meshes = {floor_mesh, bulb_mesh};
  MeshInstance floor_instance;
  floor_instance.mesh = 0;
  scene.instances.push_back(floor_instance);
  for (int i = 0; i < 6; ++i) {
    MeshInstance instance;
    instance.mesh = 1;
    instance.world_from_object = glm::translate(glm::dmat4(1.0), glm::dvec3(-3.0 + 1.2 * i, 0.3 + 0.4 * (i % 3), -1.0 + 0.5 * i));
    scene.instances.push_back(instance);
  }
  PunctualLight lamp;
  lamp.position = {0.0, 2.0, 0.0};
  lamp.intensity = 3.0f;
  scene.lights.push_back(lamp);
  scene.world_bounds.extend(glm::dvec3(-4.0, 0.0, -4.0));
  scene.world_bounds.extend(glm::dvec3(4.0, 2.0, 4.0));

  RenderSettings settings;
  settings.lighting.environment.kind = EnvironmentKind::constant;
  settings.lighting.environment.color = glm::vec3(0.0f);
  settings.clamp_indirect = 0.0f;
  settings.max_bounces = 2;
  settings.spp = 64;
  CameraPose pose;
  pose.position = {0.0, 5.0, 6.0};
  pose.rotation = look_at_rotation(pose.position, glm::dvec3(0.0), {0, 1, 0}, 0.0);
  pose.vfov_degrees = 50.0;
  const FrameCamera camera = make_frame_camera(pose, 24, 16);

  const auto mean_of = [&](bool light_tree) {
    settings.lighting.light_tree = light_tree;
    const RenderScene render_scene(scene, settings.lighting);
    const FrameBuffer image = render_frame(render_scene, camera, settings, 0);
    double sum = 0.0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) sum += image.rgba[i] + image.rgba[i + 1] + image.rgba[i + 2];
    return sum / static_cast<double>(image.rgba.size() / 4);
  };
  const double power = mean_of(false);
  const double tree = mean_of(true);
  REQUIRE(power > 0.05);
  REQUIRE(tree == Approx(power).epsilon(0.03));
}
