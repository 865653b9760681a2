// Renders with known answers: furnace, silhouette area, thread-count independence.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "camanim/camera/look_at.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "test_scenes.hpp"

using namespace camanim;

namespace {

FrameCamera looking_at_origin(double distance, double vfov, int width, int height) {
  CameraPose pose;
  pose.position = {0.0, 0.0, distance};
  pose.rotation = look_at_rotation(pose.position, glm::dvec3(0.0), {0, 1, 0}, 0.0);
  pose.vfov_degrees = vfov;
  return make_frame_camera(pose, width, height);
}

RenderSettings furnace_settings() {
  RenderSettings settings;
  settings.lighting.environment.kind = EnvironmentKind::constant;
  settings.lighting.environment.color = glm::vec3(1.0f);
  settings.lighting.default_sun = false;
  settings.clamp_indirect = 0.0f;
  settings.max_bounces = 8;
  return settings;
}

// Mean radiance over pixels fully covered by geometry.
double covered_mean(const FrameBuffer& buffer, int channel) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < buffer.rgba.size(); i += 4) {
    if (buffer.rgba[i + 3] < 1.0f) continue;
    sum += buffer.rgba[i + static_cast<std::size_t>(channel)];
    ++count;
  }
  return count ? sum / count : -1.0;
}

}  // namespace

TEST_CASE("render: white furnace: a white diffuse sphere under uniform light nearly vanishes", "[render]") {
  Material white;
  white.base_color_factor = glm::vec4(1.0f);
  white.metallic_factor = 0.0f;
  white.roughness_factor = 1.0f;
  const Scene scene = testing::single_mesh_scene(testing::make_sphere(1.0f), white);
  RenderSettings settings = furnace_settings();
  settings.spp = 64;
  const RenderScene render_scene(scene, settings.lighting);
  const FrameBuffer frame = render_frame(render_scene, looking_at_origin(4.0, 40.0, 64, 64), settings, 0);
  // Convex, so no interreflection: the mean is the BRDF's directional albedo (about 0.97,
  // the rest lost by single-scattering GGX), never more than the light it receives.
  const double mean = covered_mean(frame, 0);
  REQUIRE(mean > 0.93);
  REQUIRE(mean < 1.005);
  REQUIRE(frame.rgba[0] == Approx(1.0f));  // the background is the environment itself
}

TEST_CASE("render: furnace with albedo 0.5 reflects half the light", "[render]") {
  Material grey;
  grey.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  grey.metallic_factor = 0.0f;
  grey.roughness_factor = 1.0f;
  const Scene scene = testing::single_mesh_scene(testing::make_sphere(1.0f), grey);
  RenderSettings settings = furnace_settings();
  settings.spp = 64;
  const RenderScene render_scene(scene, settings.lighting);
  const double mean = covered_mean(render_frame(render_scene, looking_at_origin(4.0, 40.0, 64, 64), settings, 0), 1);
  // (1 - F) * 0.5 from the diffuse lobe plus the 4% specular layer: between 0.5 and 0.56.
  REQUIRE(mean > 0.49);
  REQUIRE(mean < 0.57);
}

TEST_CASE("render: inside a closed emissive sphere radiance adds up bounce by bounce", "[render]") {
  // Emission E and a black-and-specular-free interior: with base colour 0 only the
  // 4% specular layer reflects, so L = E (1 + a + a^2 ...) stays within [E, 1.1 E].
  Material glowing;
  glowing.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  glowing.metallic_factor = 0.0f;
  glowing.roughness_factor = 1.0f;
  glowing.emissive_factor = glm::vec3(0.5f);
  const Scene scene = testing::single_mesh_scene(testing::make_sphere(5.0f, 24, 48, true), glowing);
  RenderSettings settings = furnace_settings();
  settings.lighting.environment.color = glm::vec3(0.0f);
  settings.spp = 16;
  const RenderScene render_scene(scene, settings.lighting);
  const double mean = covered_mean(render_frame(render_scene, looking_at_origin(0.5, 60.0, 32, 32), settings, 0), 0);
  REQUIRE(mean >= 0.5);
  REQUIRE(mean < 0.55);
}

TEST_CASE("render: a sphere's silhouette covers the analytic projected area", "[render]") {
  Material white;
  const Scene scene = testing::single_mesh_scene(testing::make_sphere(1.0f, 96, 192), white);
  RenderSettings settings = furnace_settings();
  settings.integrator = Integrator::eyelight;
  settings.spp = 16;
  const RenderScene render_scene(scene, settings.lighting);
  const double distance = 5.0, vfov = 30.0;
  const FrameBuffer frame = render_frame(render_scene, looking_at_origin(distance, vfov, 128, 128), settings, 0);
  double coverage = 0.0;
  for (std::size_t i = 3; i < frame.rgba.size(); i += 4) coverage += frame.rgba[i];
  // A centred sphere projects to a disk of radius f tan(asin(R / D)), f = (H/2) / tan(vfov/2).
  const double focal = 64.0 / std::tan(glm::radians(vfov) / 2.0);
  const double radius = focal * std::tan(std::asin(1.0 / distance));
  REQUIRE(coverage == Approx(3.14159265358979 * radius * radius).epsilon(0.01));
}

TEST_CASE("render: pixels are identical for 1 and 2 threads, and render_pixel reproduces them", "[render][determinism]") {
  const Scene scene = load_gltf(std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb");
  for (Integrator integrator : {Integrator::path, Integrator::preview, Integrator::eyelight}) {
    RenderSettings settings;
    settings.integrator = integrator;
    settings.spp = 2;
    const RenderScene render_scene(scene, settings.lighting);
    CameraPose pose;
    pose.position = {0.0, 1.7, 12.0};
    pose.rotation = look_at_rotation(pose.position, {0.0, 1.5, 0.0}, {0, 1, 0}, 0.0);
    pose.vfov_degrees = 50.0;
    const FrameCamera camera = make_frame_camera(pose, 96, 54);
    FrameBuffer one, two;
    {
      const ThreadLimit limit(1);
      one = render_frame(render_scene, camera, settings, 7);
    }
    {
      const ThreadLimit limit(2);
      two = render_frame(render_scene, camera, settings, 7);
    }
    INFO("integrator " << to_string(integrator));
    REQUIRE(one.rgba.size() == two.rgba.size());
    REQUIRE(std::memcmp(one.rgba.data(), two.rgba.data(), one.rgba.size() * sizeof(float)) == 0);
    double sum = 0.0;
    for (float v : one.rgba) sum += v;
    REQUIRE(sum > 0.0);  // not an empty frame
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{47, 30}, std::pair{95, 53}}) {
      const glm::vec4 pixel = render_pixel(render_scene, camera, settings, 7, x, y);
      const std::size_t index = (static_cast<std::size_t>(y) * 96 + static_cast<std::size_t>(x)) * 4;
      REQUIRE(pixel.r == one.rgba[index]);
      REQUIRE(pixel.a == one.rgba[index + 3]);
    }
    // A different frame number draws different random numbers.
    if (integrator == Integrator::path) {
      const FrameBuffer other = render_frame(render_scene, camera, settings, 8);
      REQUIRE(std::memcmp(one.rgba.data(), other.rgba.data(), one.rgba.size() * sizeof(float)) != 0);
    }
  }
}
