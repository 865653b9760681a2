// The light tree: a proper distribution over the lights for every receiver, that
// sample() and pmf() agree on, whose node bounds hold what their lights send,
// that never misses a light that can light the point, whose estimates agree with
// power sampling's, and that renders the power-sampled image, deterministically.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "camanim/camera/look_at.hpp"
#include "camanim/render/light_tree.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/render/sampling.hpp"
#include "camanim/scene/gltf_loader.hpp"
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

TEST_CASE("light tree: pmf() sums to one over the lights for a receiver that all of them reach", "[unit]") {
  // Omnidirectional point lights above a floor point facing up: no cluster's bound
  // is zero, so every descent ends at a light.
  std::vector<LightBounds> lights;
  Pcg32 rng(5, 9);
  for (int i = 0; i < 200; ++i) {
    LightBounds light;
    light.lower = light.upper = glm::vec3(20.0f * rng.next_float() - 10.0f, 0.5f + 5.0f * rng.next_float(), 20.0f * rng.next_float() - 10.0f);
    light.cos_theta_o = -1.0f;
    light.intensity = 0.1f + 10.0f * rng.next_float();
    lights.push_back(light);
  }
  const LightTree tree(lights);
  for (const glm::vec3 point : {glm::vec3(0.0f), glm::vec3(9.0f, 0.0f, -9.0f), glm::vec3(-3.0f, 0.2f, 4.0f)}) {
    double sum = 0.0;
    for (std::uint32_t i = 0; i < lights.size(); ++i) sum += tree.pmf(point, glm::vec3(0.0f, 1.0f, 0.0f), i);
    REQUIRE(sum == Approx(1.0).epsilon(1e-4));
    REQUIRE(tree.estimate(point, glm::vec3(0.0f, 1.0f, 0.0f)) > 0.0f);
  }
}

TEST_CASE("light tree: a light's bound holds what it sends, and no light that reaches a receiver has probability 0",
          "[unit]") {
  const std::vector<LightBounds> lights = random_lights(120);
  const LightTree tree(lights);
  Pcg32 rng(13, 17);
  int checked = 0;
  for (std::uint32_t i = 0; i < lights.size(); ++i) {
    const LightBounds& light = lights[i];
    const LightTree alone(std::span<const LightBounds>(&light, 1));  // the root is the light's own leaf
    const glm::vec3 centre = 0.5f * (light.lower + light.upper);
    const float radius = 0.5f * glm::length(light.upper - light.lower);
    for (int r = 0; r < 20; ++r) {
      const glm::vec3 point = 24.0f * glm::vec3(rng.next_float(), rng.next_float(), rng.next_float()) - 12.0f;
      const glm::vec3 normal = sample_sphere(rng.next_2d());
      if (glm::length(point - centre) < 2.0f * radius + 0.01f) continue;
      // The angular part of what the light sends from a point of its box to the
      // receiver: intensity x emission cosine (or spot/omni factor) x receiving cosine.
      // The node's importance times the squared distance to its centre must hold it.
      float most = 0.0f;
      for (int k = 0; k < 16; ++k) {
        const glm::vec3 on = light.lower + (light.upper - light.lower) * glm::vec3(rng.next_float(), rng.next_float(), rng.next_float());
        const glm::vec3 w = glm::normalize(point - on);
        const float receive = -glm::dot(normal, w);
        float emit = 1.0f;
        if (light.cos_theta_o > -1.0f) {
          const float cos_w = light.two_sided ? std::abs(glm::dot(light.axis, w)) : glm::dot(light.axis, w);
          if (light.cos_theta_o >= 1.0f) emit = std::max(0.0f, cos_w);  // a diffuse emitter
          else {  // a spot light: glTF's falloff from the inner cone (theta_o) to the outer (theta_o + theta_e)
            const float cos_outer = std::cos(std::acos(light.cos_theta_o) + std::acos(light.cos_theta_e));
            const float t = std::clamp((cos_w - cos_outer) / (light.cos_theta_o - cos_outer), 0.0f, 1.0f);
            emit = t * t;
          }
        }
        most = std::max(most, light.intensity * emit * std::max(0.0f, receive));
      }
      const float bound = alone.importance(0, point, normal) * glm::dot(point - centre, point - centre);
      INFO("light " << i << " (kind " << i % 4 << ")");
      REQUIRE(bound >= most * (1.0f - 1e-3f) - 1e-6f);
      if (most > 0.0f) {
        REQUIRE(tree.pmf(point, normal, i) > 0.0f);
        ++checked;
      }
    }
  }
  REQUIRE(checked > 500);
}

TEST_CASE("light tree: irradiance estimated with the tree agrees with power sampling (statistical)", "[unit]") {
  // 60 small emissive squares (two triangles each) over a receiver; irradiance
  // E = sum over triangles of the integral of L cos_light cos_receiver / d^2 dA,
  // estimated with N samples picked by the tree and by power. Both are unbiased:
  // their means must agree within 4 standard errors of the difference (a false
  // failure about once in 16,000 runs; the seeds are fixed, so it is reproducible).
  struct Emitter {
    glm::vec3 p0, p1, p2;
    float radiance;
  };
  std::vector<Emitter> emitters;
  std::vector<LightBounds> bounds;
  Pcg32 rng(21, 23);
  for (int i = 0; i < 60; ++i) {
    const glm::vec3 corner(8.0f * rng.next_float() - 4.0f, 1.0f + 2.0f * rng.next_float(), 8.0f * rng.next_float() - 4.0f);
    const float radiance = 1.0f + 9.0f * rng.next_float();
    const glm::vec3 dx(0.3f, 0.0f, 0.0f), dz(0.0f, 0.0f, 0.3f);
    emitters.push_back({corner, corner + dx, corner + dx + dz, radiance});  // both face -Y
    emitters.push_back({corner, corner + dx + dz, corner + dz, radiance});
  }
  std::vector<double> cdf{0.0};
  for (const Emitter& e : emitters) {
    LightBounds light;
    light.lower = glm::min(e.p0, glm::min(e.p1, e.p2));
    light.upper = glm::max(e.p0, glm::max(e.p1, e.p2));
    light.axis = glm::vec3(0.0f, -1.0f, 0.0f);
    light.intensity = e.radiance * 0.045f;  // radiance x area
    bounds.push_back(light);
    cdf.push_back(cdf.back() + light.intensity);
  }
  const LightTree tree(bounds);
  const glm::vec3 point(0.5f, 0.0f, -0.5f), normal(0.0f, 1.0f, 0.0f);
  const auto estimate = [&](const Emitter& e, float pmf, glm::vec2 u) {
    const glm::vec2 b = sample_triangle(u);
    const glm::vec3 on = (1.0f - b.x - b.y) * e.p0 + b.x * e.p1 + b.y * e.p2;
    const glm::vec3 to = on - point;
    const float d2 = glm::dot(to, to);
    const glm::vec3 w = to / std::sqrt(d2);
    const float cos_light = w.y, cos_receiver = glm::dot(normal, w);  // the light faces -Y
    if (cos_light <= 0.0f || cos_receiver <= 0.0f) return 0.0;
    return static_cast<double>(e.radiance * cos_light * cos_receiver / d2 * 0.045f / pmf);
  };
  constexpr int kSamples = 200000;
  double tree_sum = 0.0, tree_sq = 0.0, power_sum = 0.0, power_sq = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const LightTree::Choice choice = tree.sample(point, normal, rng.next_float());
    const double t = choice.pmf > 0.0f ? estimate(emitters[choice.light], choice.pmf, rng.next_2d()) : 0.0;
    tree_sum += t;
    tree_sq += t * t;
    const double u = rng.next_float() * cdf.back();
    const auto index = static_cast<std::size_t>(std::upper_bound(cdf.begin() + 1, cdf.end(), u) - cdf.begin() - 1);
    const double p = estimate(emitters[index], static_cast<float>((cdf[index + 1] - cdf[index]) / cdf.back()), rng.next_2d());
    power_sum += p;
    power_sq += p * p;
  }
  const double tree_mean = tree_sum / kSamples, power_mean = power_sum / kSamples;
  const double tree_var = tree_sq / kSamples - tree_mean * tree_mean;
  const double power_var = power_sq / kSamples - power_mean * power_mean;
  const double standard_error = std::sqrt((tree_var + power_var) / kSamples);
  REQUIRE(power_mean > 0.1);
  REQUIRE(std::abs(tree_mean - power_mean) < 4.0 * standard_error);
  REQUIRE(tree_var < power_var);  // and the tree is the better estimator here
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

TEST_CASE("render: with the light tree, pixels are identical for 1 and 2 threads, and render_pixel reproduces them",
          "[render][determinism]") {
  const Scene scene = load_gltf(std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb");
  RenderSettings settings;
  settings.spp = 2;
  settings.lighting.light_tree = true;
  const RenderScene render_scene(scene, settings.lighting);
  CameraPose pose;
  pose.position = {0.0, 2.0, -8.0};
  pose.rotation = look_at_rotation(pose.position, {0.0, 1.2, -15.5}, {0, 1, 0}, 0.0);  // the braziers and lanterns
  pose.vfov_degrees = 50.0;
  const FrameCamera camera = make_frame_camera(pose, 64, 36);
  std::vector<FrameBuffer> frames;
  for (const int threads : {1, 2}) {
    const ThreadLimit limit(threads);
    frames.push_back(render_frame(render_scene, camera, settings, 3));
  }
  const FrameBuffer& one = frames[0];
  const FrameBuffer& two = frames[1];
  REQUIRE(one.rgba.size() == two.rgba.size());
  REQUIRE(std::memcmp(one.rgba.data(), two.rgba.data(), one.rgba.size() * sizeof(float)) == 0);
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{31, 20}, std::pair{63, 35}}) {
    const glm::vec4 pixel = render_pixel(render_scene, camera, settings, 3, x, y);
    const std::size_t index = (static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x)) * 4;
    REQUIRE(pixel.r == one.rgba[index]);
    REQUIRE(pixel.g == one.rgba[index + 1]);
  }
}
