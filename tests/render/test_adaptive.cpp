// Adaptive sampling: the error estimate, pixels that stop where the image is
// converged and sample on where it is noisy, the same pixels for any thread
// count, and the same image as fixed sampling in expectation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "camanim/camera/look_at.hpp"
#include "camanim/render/adaptive_sampling.hpp"
#include "camanim/render/renderer.hpp"
#include "test_scenes.hpp"

using namespace camanim;

namespace {

// A rough grey sphere under a white sky: the sky converges at once, the sphere's
// rim and its soft self-shadowing stay noisy for longer.
struct SphereShot {
  Scene scene;
  RenderScene render_scene;
  FrameCamera camera;
  RenderSettings settings;

  static Material grey() {
    Material material;
    material.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    material.metallic_factor = 0.0f;
    material.roughness_factor = 0.6f;
    return material;
  }
  static RenderSettings adaptive_settings() {
    RenderSettings settings;
    settings.lighting.environment.kind = EnvironmentKind::sky;
    settings.lighting.default_sun = true;
    settings.spp = 256;
    settings.adaptive.enabled = true;
    settings.adaptive.noise_threshold = 0.02;
    return settings;
  }
  static FrameCamera make_camera() {
    CameraPose pose;
    pose.position = {0.0, 0.0, 4.0};
    pose.rotation = look_at_rotation(pose.position, glm::dvec3(0.0), {0, 1, 0}, 0.0);
    pose.vfov_degrees = 40.0;
    return make_frame_camera(pose, 48, 32);
  }
  SphereShot()
      : scene(testing::single_mesh_scene(testing::make_sphere(1.0f), grey())),
        render_scene(scene, adaptive_settings().lighting),
        camera(make_camera()),
        settings(adaptive_settings()) {}
};

float at(const std::vector<float>& values, int width, int x, int y) {
  return values[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
}

}  // namespace

TEST_CASE("adaptive: the error estimate is the halves' spread relative to the mean", "[unit][adaptive]") {
  CHECK(render::adaptive_error(glm::vec3(4.0f), glm::vec3(4.0f), 4) == 0.0f);
  // Halves with means 1 and 0.5 in every channel: spread 0.25 x 3 over 0.75 x 3 + 0.3.
  CHECK(render::adaptive_error(glm::vec3(4.0f), glm::vec3(2.0f), 4) == Approx(0.75 / 2.55));
  // Black pixels do not sample for ever: the floor bounds the relative error of tiny values.
  CHECK(render::adaptive_error(glm::vec3(0.0f), glm::vec3(0.004f), 4) < 0.01f);
}

TEST_CASE("adaptive: converged pixels stop early and noisy ones keep sampling", "[render][adaptive]") {
  const SphereShot shot;
  const FrameBuffer frame = render_frame(shot.render_scene, shot.camera, shot.settings, 3);
  REQUIRE(frame.samples.size() == 48u * 32u);
  const int first = adaptive_min_spp(shot.settings);
  CHECK(first == 16);
  CHECK(at(frame.samples, 48, 0, 0) == 16.0f);                 // sky in the corner: done after the first round
  const float most = *std::max_element(frame.samples.begin(), frame.samples.end());
  CHECK(most == 256.0f);                                        // somewhere on the sphere the noise lasts
  for (const float count : frame.samples) {
    CHECK(count >= 16.0f);
    CHECK(count <= 256.0f);
    CHECK(std::exp2(std::round(std::log2(count))) == count);  // rounds double the count
  }
  double total = 0.0;
  for (const float count : frame.samples) total += count;
  CHECK(total < 0.7 * 256.0 * 48.0 * 32.0);  // far fewer samples than fixed sampling
}

TEST_CASE("adaptive: pixels are identical for 1 and 2 threads, and --pixel reproduces them", "[render][adaptive][determinism]") {
  const SphereShot shot;
  FrameBuffer one, two;
  {
    const ThreadLimit limit(1);
    one = render_frame(shot.render_scene, shot.camera, shot.settings, 7);
  }
  {
    const ThreadLimit limit(2);
    two = render_frame(shot.render_scene, shot.camera, shot.settings, 7);
  }
  CHECK(one.rgba == two.rgba);
  CHECK(one.samples == two.samples);
  const glm::vec4 pixel = render_pixel(shot.render_scene, shot.camera, shot.settings, 7, 24, 16);
  const std::size_t index = (16u * 48u + 24u) * 4u;
  CHECK(pixel.r == one.rgba[index]);
  CHECK(pixel.a == one.rgba[index + 3]);
}

TEST_CASE("adaptive: the image agrees with fixed sampling within its own noise", "[render][adaptive]") {
  SphereShot shot;
  shot.settings.adaptive.noise_threshold = 0.005;
  const FrameBuffer adaptive = render_frame(shot.render_scene, shot.camera, shot.settings, 1);
  RenderSettings fixed = shot.settings;
  fixed.adaptive.enabled = false;
  fixed.spp = 1024;
  const FrameBuffer reference = render_frame(shot.render_scene, shot.camera, fixed, 2);
  double difference = 0.0, level = 0.0;
  for (std::size_t i = 0; i < adaptive.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    difference += adaptive.rgba[i] - reference.rgba[i];
    level += reference.rgba[i];
  }
  CHECK(std::abs(difference) / level < 0.005);  // no bias from stopping where the image is bright or dark
}

TEST_CASE("adaptive: progress within the frame climbs over the rounds and ends at the last round's tiles", "[render][adaptive]") {
  const SphereShot shot;
  std::mutex mutex;
  int calls = 0, highest = 0, total_seen = 0;
  bool within = true;
  const TileProgress progress = [&](int done, int total) {
    const std::lock_guard<std::mutex> lock(mutex);
    ++calls;
    highest = std::max(highest, done);
    within = within && done >= 0 && done <= total;
    total_seen = total;
  };
  const FrameBuffer frame = render_frame(shot.render_scene, shot.camera, shot.settings, 3, nullptr, nullptr, progress);
  // 16 to 256 samples is 5 rounds of 3x2 tiles of 16x16 pixels at most; the sphere keeps all 5.
  CHECK(total_seen == 5 * 6);
  CHECK(within);
  CHECK(calls >= 5);
  CHECK(highest == total_seen);
  CHECK(frame.samples.size() == 48u * 32u);
}
