// The path integrator's pixels that no camera ray can hit are resolved as misses
// without tracing: they must be exactly what tracing each sample gives.
#include <catch2/catch.hpp>

#include <cmath>

#include "camanim/camera/look_at.hpp"
#include "camanim/render/integrators.hpp"
#include "camanim/render/pixel_kernel.hpp"
#include "camanim/render/renderer.hpp"
#include "test_scenes.hpp"

using namespace camanim;

namespace {

// Pixel (x, y)'s samples one by one through radiance_path, as PixelKernel traces
// the pixels it cannot rule out (the reference for the ones it does).
render::SampleSums traced_samples(const render::PixelKernel& kernel, int x, int y, bool& any_hit) {
  const RenderSettings& settings = kernel.settings();
  const render::PixelSampler pixel(settings.seed, kernel.frame(), x, y);
  render::SampleSums sums;
  for (int s = 0; s < settings.samples_per_pixel(); ++s) {
    render::SampleStream rng(pixel, s);
    const glm::vec2 offset = kernel.filter().sample(rng.pixel_filter());
    const render::CameraRay ray{kernel.pinhole().origin,
                                kernel.pinhole().direction(static_cast<float>(x) + 0.5f + offset.x,
                                                           static_cast<float>(y) + 0.5f + offset.y)};
    render::TraceHit hit;
    any_hit = any_hit || kernel.scene().tracer().intersect(ray.origin, ray.direction, 0.0f, INFINITY, hit);
    const render::RadianceResult result = radiance_path(kernel.scene(), settings, ray, render::CameraFootprint(kernel.footprint(ray.direction)),
                                                        rng, sums.rays);
    sums.radiance += result.radiance;
    sums.covered += result.hit ? 1 : 0;
    ++sums.count;
  }
  return sums;
}

}  // namespace

TEST_CASE("render: path pixels the camera coverage rules out equal their traced samples, and no ray of theirs hits",
          "[render][coverage]") {
  Material grey;
  grey.base_color_factor = glm::vec4(0.6f, 0.5f, 0.4f, 1.0f);
  grey.roughness_factor = 0.4f;
  const Scene scene = testing::single_mesh_scene(testing::make_sphere(1.0f, 24, 48), grey);
  for (EnvironmentKind kind : {EnvironmentKind::sky, EnvironmentKind::constant}) {
    RenderSettings settings;
    settings.integrator = Integrator::path;
    settings.spp = 8;
    settings.max_bounces = 2;
    settings.lighting.environment.kind = kind;
    settings.lighting.environment.color = glm::vec3(0.7f, 0.8f, 0.9f);
    const RenderScene render_scene(scene, settings.lighting);
    CameraPose pose;
    pose.position = {1.0, 0.5, 6.0};
    pose.rotation = look_at_rotation(pose.position, {0.3, 0.0, 0.0}, {0, 1, 0}, 0.0);
    pose.vfov_degrees = 40.0;
    const FrameCamera camera = make_frame_camera(pose, 64, 40);
    const render::PixelKernel kernel(render_scene, camera, settings, 3);
    const std::size_t sky = kernel.coverage().sky_pixels();
    INFO("environment " << static_cast<int>(kind) << ", " << sky << " sky pixels");
    REQUIRE(sky > 64 * 40 / 2);  // the sphere covers about a fifth of the frame
    REQUIRE(sky < 64 * 40);
    int ruled_out = 0;
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x) {
        render::SampleSums sums;
        kernel.add_samples(x, y, 0, settings.samples_per_pixel(), sums);
        bool any_hit = false;
        const render::SampleSums traced = traced_samples(kernel, x, y, any_hit);
        REQUIRE(sums.radiance == traced.radiance);
        REQUIRE(sums.covered == traced.covered);
        if (!kernel.coverage().may_hit(x, y)) {
          REQUIRE_FALSE(any_hit);
          ++ruled_out;
        }
      }
    REQUIRE(static_cast<std::size_t>(ruled_out) == sky);
  }
}
