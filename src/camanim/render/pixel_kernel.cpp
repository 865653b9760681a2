#include "camanim/render/pixel_kernel.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/render/renderer.hpp"

namespace camanim::render {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

FastPinhole::FastPinhole(const FrameCamera& camera)
    : origin(camera.origin), right(camera.right), up(camera.up), forward(camera.forward),
      scale_x(static_cast<float>(2.0 * camera.tan_half_vfov * camera.aspect() / camera.width)),
      scale_y(static_cast<float>(2.0 * camera.tan_half_vfov / camera.height)),
      tan_half(static_cast<float>(camera.tan_half_vfov)), aspect(static_cast<float>(camera.aspect())) {}

CameraRay lens_camera_ray(const FrameCamera& camera, glm::dvec2 pixel, const SampleStream& rng) {
  const Ray ray = generate_ray(camera, pixel);
  glm::dvec3 origin = ray.origin;
  glm::dvec3 direction = ray.direction;
  if (camera.aperture_radius > 0.0 && camera.projection == Projection::perspective) {
    const glm::dvec3 focus = origin + direction * (camera.focus_distance / glm::dot(direction, camera.forward));
    const glm::vec2 lens = sample_disk(rng.lens()) * static_cast<float>(camera.aperture_radius);
    origin += static_cast<double>(lens.x) * camera.right + static_cast<double>(lens.y) * camera.up;
    direction = glm::normalize(focus - origin);
  }
  return {glm::vec3(origin), glm::vec3(direction)};
}

PixelKernel::PixelKernel(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings, int frame,
                         const CameraMotion* motion)
    : scene_(&scene),
      camera_(&camera),
      settings_(&settings),
      frame_(frame),
      pinhole_(camera),
      simple_pinhole_(camera.projection == Projection::perspective && camera.aperture_radius <= 0.0),
      spread_(camera, footprint_scale(settings.samples_per_pixel())),
      motion_(motion) {
  // The frame's own instant within the window (where its header pose is).
  if (motion_ && motion_->shutter().window() > 0.0)
    frame_time_ = static_cast<float>(std::clamp(-motion_->shutter().window_start() / motion_->shutter().window(), 0.0, 1.0));
  if (settings.integrator == Integrator::path && simple_pinhole_ && !motion_ && !scene.geometry().has_movable_instances())
    coverage_ = CameraCoverage(scene.geometry(), camera, FilterSampler::kRadius);
}

CameraRay PixelKernel::sample_ray(glm::dvec2 pixel, const SampleStream& rng, RayFootprint& footprint) const {
  if (!motion_) {
    const CameraRay ray = lens_camera_ray(*camera_, pixel, rng);
    footprint = this->footprint(ray.direction);
    return ray;
  }
  // Rows of a rolling shutter open one after another: the sample's height on the film picks its row.
  const double w = motion_->window_fraction(rng.time(), pixel.y / camera_->height);
  const FrameCamera camera = motion_->camera_at(w);
  CameraRay ray = lens_camera_ray(camera, pixel, rng);
  ray.time = static_cast<float>(w);  // Embree's ray time: animated instances move with the camera's clock
  footprint = CameraSpread(camera, footprint_scale(settings_->samples_per_pixel())).footprint(ray.direction);
  return ray;
}

void PixelKernel::add_samples(int x, int y, int first, int end, SampleSums& sums) const {
  if (!coverage_.may_hit(x, y)) {
    add_sky_samples(x, y, first, end, sums);
    return;
  }
  const PixelSampler pixel(settings_->seed, frame_, x, y);
  for (int s = first; s < end; ++s) {
    SampleStream rng(pixel, s);
    const glm::vec2 offset = filter_.sample(rng.pixel_filter());
    RayFootprint ray_footprint;
    const CameraRay ray =
        simple_pinhole_ && !motion_
            ? CameraRay{pinhole_.origin, pinhole_.direction(static_cast<float>(x) + 0.5f + offset.x,
                                                            static_cast<float>(y) + 0.5f + offset.y)}
            : sample_ray({x + 0.5 + static_cast<double>(offset.x), y + 0.5 + static_cast<double>(offset.y)}, rng, ray_footprint);
    // Without motion the footprint is the frame spread's, computed only if the ray hits.
    const CameraFootprint camera_footprint =
        motion_ ? CameraFootprint(ray_footprint) : CameraFootprint(spread_, ray.direction);
    RadianceResult result;
    switch (settings_->integrator) {
      case Integrator::path: result = radiance_path(*scene_, *settings_, ray, camera_footprint, rng, sums.rays); break;
      case Integrator::ao: result = radiance_ao(*scene_, *settings_, ray, camera_footprint, rng, sums.rays); break;
      case Integrator::preview:   // 4 x 4 blocks: preview_blocks.hpp
      case Integrator::eyelight: break;  // packets: see the eyelight blocks in renderer.cpp
    }
    add_result(result, sums);
  }
}

// Each sample is what radiance_path returns for a camera ray that escapes: the
// environment behind it, all diffuse (0 + x and 1 * x are exact, so the sums match
// to the bit). A uniform environment needs neither random numbers nor directions.
void PixelKernel::add_sky_samples(int x, int y, int first, int end, SampleSums& sums) const {
  const Environment& environment = scene_->environment();
  RadianceResult escaped;
  if (environment.uniform()) {  // one sample's sums, added end - first times
    escaped.radiance = environment.radiance(pinhole_.forward);
    SampleSums one;
    add_result(escaped, one);
    for (int s = first; s < end; ++s) {
      sums.radiance += one.radiance;
      sums.specular += one.specular;
      sums.nonfinite += one.nonfinite;
      ++sums.count;
    }
    return;
  }
  const PixelSampler pixel(settings_->seed, frame_, x, y);
  for (int s = first; s < end; ++s) {
    const SampleStream rng(pixel, s);
    const glm::vec2 offset = filter_.sample(rng.pixel_filter());
    escaped.radiance = environment.radiance(
        pinhole_.direction(static_cast<float>(x) + 0.5f + offset.x, static_cast<float>(y) + 0.5f + offset.y));
    add_result(escaped, sums);
  }
}

void PixelKernel::add_result(RadianceResult result, SampleSums& sums) const {
  if (!result.hit && settings_->transparent_background) result.radiance = glm::vec3(0.0f);
  if (!finite(result.radiance) || !finite(result.specular)) {
    ++sums.nonfinite;
    result.radiance = glm::vec3(0.0f);
    result.specular = glm::vec3(0.0f);
  }
  sums.radiance += result.radiance;
  sums.specular += result.specular;
  sums.covered += result.hit ? 1 : 0;
  ++sums.count;
}

}  // namespace camanim::render
