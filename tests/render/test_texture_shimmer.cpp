// Textures in motion: a fine checker floor seen at grazing angles, rendered at
// low spp while the camera creeps forward. Mip-mapped lookups over the ray
// footprint must flicker far less between frames than unfiltered (bilinear
// level-0) lookups, without drifting from a supersampled reference's mean.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "camanim/camera/look_at.hpp"
#include "camanim/render/renderer.hpp"
#include "test_scenes.hpp"

using namespace camanim;

namespace {

constexpr int kWidth = 128, kHeight = 72, kFrames = 4;

// A 200 m floor at y = 0, its texture repeating every metre: a 64-texel checker
// of 4-texel squares, so 16 checks per metre, far finer than a pixel beyond a few metres.
Scene checker_floor(MipmapMode mipmap) {
  TextureImage checker;
  checker.width = checker.height = 64;
  checker.name = "checker";
  checker.rgba.resize(64 * 64 * 4);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::uint8_t value = ((x / 4 + y / 4) % 2) ? 255 : 0;
      std::uint8_t* texel = &checker.rgba[static_cast<std::size_t>((y * 64 + x) * 4)];
      texel[0] = texel[1] = texel[2] = value;
      texel[3] = 255;
    }
  Material material;
  material.metallic_factor = 0.0f;
  material.roughness_factor = 1.0f;
  material.base_color_texture.image = 0;
  material.base_color_texture.mipmap = mipmap;
  MeshPrimitive floor;
  const float half = 100.0f;
  floor.positions = {{-half, 0.0f, -half}, {-half, 0.0f, half}, {half, 0.0f, half}, {half, 0.0f, -half}};
  floor.normals.assign(4, glm::vec3(0.0f, 1.0f, 0.0f));
  for (const glm::vec3& p : floor.positions) floor.texcoords0.emplace_back(p.x, p.z);
  floor.indices = {0, 1, 2, 0, 2, 3};
  Scene scene = testing::single_mesh_scene(std::move(floor), material);
  scene.images.push_back(std::move(checker));
  return scene;
}

RenderSettings lit_by_white_sky(int spp) {
  RenderSettings settings;
  settings.integrator = Integrator::preview;
  settings.spp = spp;
  settings.lighting.environment.kind = EnvironmentKind::constant;
  settings.lighting.environment.color = glm::vec3(1.0f);
  settings.lighting.default_sun = false;
  return settings;
}

// Frame f: 1.5 m above the floor, 10 degrees down, 3.7 cm further forward each frame.
FrameCamera camera_at(int frame) {
  CameraPose pose;
  pose.position = {0.0, 1.5, -0.037 * frame};
  pose.rotation = look_at_rotation(pose.position, pose.position + glm::dvec3(0.0, -0.18, -1.0), {0, 1, 0}, 0.0);
  pose.vfov_degrees = 40.0;
  return make_frame_camera(pose, kWidth, kHeight);
}

std::vector<std::vector<float>> render_shot(const Scene& scene, int spp) {
  const RenderSettings settings = lit_by_white_sky(spp);
  const RenderScene render_scene(scene, settings.lighting);
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < kFrames; ++f) {
    const FrameBuffer buffer = render_frame(render_scene, camera_at(f), settings, f);
    std::vector<float> red;
    for (std::size_t i = 0; i < buffer.rgba.size(); i += 4) red.push_back(buffer.rgba[i]);
    frames.push_back(std::move(red));
  }
  return frames;
}

struct ShimmerStats {
  double flicker = 0.0;  // mean |change of the error against the reference| between consecutive frames
  double error = 0.0;    // mean |frame - reference|
  double bias = 0.0;     // mean(frames) - mean(references)
};

ShimmerStats compare(const std::vector<std::vector<float>>& frames, const std::vector<std::vector<float>>& references) {
  ShimmerStats stats;
  const double pixels = static_cast<double>(frames[0].size());
  for (int f = 0; f < kFrames; ++f) {
    const auto k = static_cast<std::size_t>(f);
    for (std::size_t i = 0; i < frames[k].size(); ++i) {
      const double error = frames[k][i] - references[k][i];
      stats.error += std::abs(error) / (pixels * kFrames);
      stats.bias += error / (pixels * kFrames);
      if (f > 0) stats.flicker += std::abs(error - (frames[k - 1][i] - references[k - 1][i])) / (pixels * (kFrames - 1));
    }
  }
  return stats;
}

}  // namespace

TEST_CASE("texture lod: a grazing checker floor shimmers far less with mip-mapped lookups", "[render][slow][texture]") {
  // The reference: 64 samples a pixel of the unfiltered texture, the pixel filter's own answer.
  const auto references = render_shot(checker_floor(MipmapMode::none), 64);
  // Measured: 4.0x less flicker at 1 spp and 3.2x at 4 spp (docs/rendering.md).
  for (const auto& [spp, factor] : {std::pair{1, 3.0}, std::pair{4, 2.5}}) {
    const ShimmerStats unfiltered = compare(render_shot(checker_floor(MipmapMode::none), spp), references);
    const ShimmerStats filtered = compare(render_shot(checker_floor(MipmapMode::linear), spp), references);
    INFO("spp " << spp << ": flicker " << unfiltered.flicker << " -> " << filtered.flicker << ", error "
                << unfiltered.error << " -> " << filtered.error << ", bias " << unfiltered.bias << " -> " << filtered.bias);
    CHECK(filtered.flicker * factor < unfiltered.flicker);
    CHECK(filtered.error < unfiltered.error);
    CHECK(std::abs(filtered.bias) < 0.01);  // of a mean near 0.5: no over-blur drift
  }
}
