#include "camanim/render/renderer.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "camanim/render/bsdf.hpp"
#include "camanim/render/integrators.hpp"
#include "camanim/render/surface.hpp"

namespace camanim {

using render::CameraRay;
using render::FilterSampler;
using render::SampleStream;

RenderScene::RenderScene(const Scene& scene, const LightingSettings& lighting, FloatImage environment_map)
    : scene_(&scene),
      geometry_(scene),
      tracer_(geometry_),
      lights_(geometry_, lighting),
      environment_(lighting.environment, std::move(environment_map)) {
  render::prepare_bsdf_tables();
  if (!scene.world_bounds.empty()) diagonal_ = static_cast<float>(glm::length(scene.world_bounds.upper - scene.world_bounds.lower));
  if (!(diagonal_ > 0.0f)) diagonal_ = 1.0f;
}

namespace {

constexpr int kTileSize = 16;
constexpr int kBlock = 4;  // packets cover 4 x 4 pixels
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Pinhole camera rays in float: the same formula as generate_ray() without doubles,
// for the hot loops (lens and orthographic cameras take camera_ray()).
struct FastPinhole {
  glm::vec3 origin, right, up, forward;
  float scale_x, scale_y;  // film extent per pixel
  float tan_half, aspect;
  explicit FastPinhole(const FrameCamera& camera)
      : origin(camera.origin), right(camera.right), up(camera.up), forward(camera.forward),
        scale_x(static_cast<float>(2.0 * camera.tan_half_vfov * camera.aspect() / camera.width)),
        scale_y(static_cast<float>(2.0 * camera.tan_half_vfov / camera.height)),
        tan_half(static_cast<float>(camera.tan_half_vfov)), aspect(static_cast<float>(camera.aspect())) {}
  glm::vec3 direction(float px, float py) const {
    const float film_x = px * scale_x - tan_half * aspect;
    const float film_y = tan_half - py * scale_y;
    return glm::normalize(film_x * right + film_y * up + forward);
  }
};

CameraRay camera_ray(const FrameCamera& camera, glm::dvec2 pixel, SampleStream& rng) {
  const Ray ray = generate_ray(camera, pixel);
  glm::dvec3 origin = ray.origin;
  glm::dvec3 direction = ray.direction;
  if (camera.aperture_radius > 0.0 && camera.projection == Projection::perspective) {
    const glm::dvec3 focus = origin + direction * (camera.focus_distance / glm::dot(direction, camera.forward));
    const glm::vec2 lens = render::sample_disk(rng.next_2d()) * static_cast<float>(camera.aperture_radius);
    origin += static_cast<double>(lens.x) * camera.right + static_cast<double>(lens.y) * camera.up;
    direction = glm::normalize(focus - origin);
  }
  return {glm::vec3(origin), glm::vec3(direction)};
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct PixelValue {
  glm::vec4 rgba{0.0f};
  std::uint64_t rays = 0;
  std::uint64_t nonfinite = 0;
};

// All samples of one pixel for the single-ray integrators.
PixelValue shade_pixel(const RenderScene& scene, const FrameCamera& camera, const FastPinhole& fast,
                       const RenderSettings& settings, const FilterSampler& filter, int frame, int x, int y) {
  PixelValue value;
  const int spp = settings.samples_per_pixel();
  const bool pinhole = camera.projection == Projection::perspective && camera.aperture_radius <= 0.0;
  const render::PixelScrambles scrambles(settings.seed, frame, x, y);
  glm::vec3 sum(0.0f);
  int covered = 0;
  for (int s = 0; s < spp; ++s) {
    SampleStream rng(settings.seed, frame, x, y, s, scrambles);
    const glm::vec2 offset = filter.sample(rng.next_2d());
    const CameraRay ray =
        pinhole ? CameraRay{fast.origin, fast.direction(static_cast<float>(x) + 0.5f + offset.x,
                                                        static_cast<float>(y) + 0.5f + offset.y)}
                : camera_ray(camera, {x + 0.5 + static_cast<double>(offset.x), y + 0.5 + static_cast<double>(offset.y)}, rng);
    render::RadianceResult result;
    switch (settings.integrator) {
      case Integrator::path: result = render::radiance_path(scene, settings, ray, rng, value.rays); break;
      case Integrator::preview: result = render::radiance_preview(scene, settings, ray, rng, value.rays); break;
      case Integrator::ao: result = render::radiance_ao(scene, settings, ray, rng, value.rays); break;
      case Integrator::eyelight: break;  // packets: see shade_eyelight_block
    }
    if (!result.hit && settings.transparent_background) result.radiance = glm::vec3(0.0f);
    if (!finite(result.radiance)) {
      ++value.nonfinite;
      result.radiance = glm::vec3(0.0f);
    }
    sum += result.radiance;
    covered += result.hit ? 1 : 0;
  }
  value.rgba = glm::vec4(sum / static_cast<float>(spp), static_cast<float>(covered) / static_cast<float>(spp));
  return value;
}

// Eyelight for a block of up to 4 x 4 pixels with 16-wide packets; `only` restricts it to one pixel.
void shade_eyelight_block(const RenderScene& scene, const FrameCamera& camera, const FastPinhole& pinhole,
                          const RenderSettings& settings, const FilterSampler& filter, int frame, int x0, int y0,
                          int only_x, int only_y, glm::vec4* out, std::uint64_t& rays) {
  const int spp = settings.samples_per_pixel();
  const bool simple = spp == 1 && camera.projection == Projection::perspective && camera.aperture_radius <= 0.0;
  std::array<glm::vec4, render::kPacketSize> sums{};
  render::RayPacket packet;
  render::HitPacket hits;
  // Per-pixel scramble seeds, once per block rather than once per sample.
  std::array<std::optional<render::PixelScrambles>, render::kPacketSize> scrambles;
  if (!simple)
    for (int lane = 0; lane < render::kPacketSize; ++lane)
      scrambles[static_cast<std::size_t>(lane)].emplace(settings.seed, frame, x0 + lane % kBlock, y0 + lane / kBlock);
  for (int s = 0; s < spp; ++s) {
    for (int lane = 0; lane < render::kPacketSize; ++lane) {
      const auto k = static_cast<std::size_t>(lane);
      const int x = x0 + lane % kBlock, y = y0 + lane / kBlock;
      const bool active = x < camera.width && y < camera.height && (only_x < 0 || (x == only_x && y == only_y));
      packet.valid[k] = active ? -1 : 0;
      if (!active) {
        packet.dir_x[k] = 0.0f; packet.dir_y[k] = 0.0f; packet.dir_z[k] = 1.0f;
        packet.org_x[k] = packet.org_y[k] = packet.org_z[k] = 0.0f;
        packet.tfar[k] = 0.0f;
        continue;
      }
      CameraRay ray;
      if (simple) {
        ray = {pinhole.origin, pinhole.direction(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f)};
      } else {
        SampleStream rng(settings.seed, frame, x, y, s, *scrambles[k]);
        const glm::vec2 offset = spp > 1 ? filter.sample(rng.next_2d()) : glm::vec2(0.0f);
        ray = camera_ray(camera, {x + 0.5 + offset.x, y + 0.5 + offset.y}, rng);
      }
      packet.org_x[k] = ray.origin.x; packet.org_y[k] = ray.origin.y; packet.org_z[k] = ray.origin.z;
      packet.dir_x[k] = ray.direction.x; packet.dir_y[k] = ray.direction.y; packet.dir_z[k] = ray.direction.z;
      packet.tfar[k] = kInfinity;
      ++rays;
    }
    scene.tracer().intersect_packet(packet, hits);
    for (int lane = 0; lane < render::kPacketSize; ++lane) {
      const auto k = static_cast<std::size_t>(lane);
      if (packet.valid[k] == 0 || hits.instance[k] < 0) continue;
      const glm::vec3 direction(packet.dir_x[k], packet.dir_y[k], packet.dir_z[k]);
      const glm::vec3& n = hits.world_normal[k];
      const float length2 = glm::dot(n, n);
      const float shade = length2 > 0.0f ? std::abs(glm::dot(n, direction)) / std::sqrt(length2) : 0.0f;
      sums[k] += glm::vec4(shade, shade, shade, 1.0f);
    }
  }
  const float inverse_spp = 1.0f / static_cast<float>(spp);
  for (int lane = 0; lane < render::kPacketSize; ++lane) out[lane] = sums[static_cast<std::size_t>(lane)] * inverse_spp;
}

// Depth, normal and albedo through the pixel centre.
void write_aovs(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings, int x, int y,
                FrameBuffer& buffer, std::uint64_t& rays) {
  const Ray ray = generate_ray(camera, {x + 0.5, y + 0.5});
  const glm::vec3 origin(ray.origin), direction(ray.direction);
  render::TraceHit hit;
  ++rays;
  const bool found = scene.tracer().intersect(origin, direction, 0.0f, kInfinity, hit);
  const std::size_t index = static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer.width) + static_cast<std::size_t>(x);
  render::SurfacePoint surface;
  if (found) surface = render::resolve_surface(scene.geometry(), hit, direction);
  if (settings.aov_depth) buffer.depth[index] = found ? hit.t : kInfinity;
  if (settings.aov_normal) {
    const glm::vec3 n = found ? surface.shading_normal : glm::vec3(0.0f);
    for (int c = 0; c < 3; ++c) buffer.normal[index * 3 + static_cast<std::size_t>(c)] = n[c];
  }
  if (settings.aov_albedo) {
    const glm::vec3 a = found ? surface.base_color : glm::vec3(0.0f);
    for (int c = 0; c < 3; ++c) buffer.albedo[index * 3 + static_cast<std::size_t>(c)] = a[c];
  }
}

void store(FrameBuffer& buffer, int x, int y, const glm::vec4& rgba) {
  const std::size_t index = (static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer.width) + static_cast<std::size_t>(x)) * 4;
  for (int c = 0; c < 4; ++c) buffer.rgba[index + static_cast<std::size_t>(c)] = rgba[c];
}

}  // namespace

FrameBuffer render_frame(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings,
                         int frame, FrameStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  FrameBuffer buffer;
  buffer.width = camera.width;
  buffer.height = camera.height;
  const std::size_t pixels = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  buffer.rgba.assign(pixels * 4, 0.0f);
  if (settings.aov_depth) buffer.depth.assign(pixels, kInfinity);
  if (settings.aov_normal) buffer.normal.assign(pixels * 3, 0.0f);
  if (settings.aov_albedo) buffer.albedo.assign(pixels * 3, 0.0f);

  const FilterSampler filter;
  const FastPinhole pinhole(camera);
  const int tiles_x = (camera.width + kTileSize - 1) / kTileSize;
  const int tiles_y = (camera.height + kTileSize - 1) / kTileSize;
  std::atomic<std::uint64_t> total_rays{0};
  std::atomic<std::uint64_t> total_nonfinite{0};
  const bool any_aov = settings.aov_depth || settings.aov_normal || settings.aov_albedo;

  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& range) {
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      std::uint64_t rays = 0, nonfinite = 0;
      const int tx = (tile % tiles_x) * kTileSize, ty = (tile / tiles_x) * kTileSize;
      const int x_end = std::min(tx + kTileSize, camera.width), y_end = std::min(ty + kTileSize, camera.height);
      if (settings.integrator == Integrator::eyelight) {
        for (int by = ty; by < y_end; by += kBlock)
          for (int bx = tx; bx < x_end; bx += kBlock) {
            std::array<glm::vec4, render::kPacketSize> block;
            shade_eyelight_block(scene, camera, pinhole, settings, filter, frame, bx, by, -1, -1, block.data(), rays);
            for (int lane = 0; lane < render::kPacketSize; ++lane) {
              const int x = bx + lane % kBlock, y = by + lane / kBlock;
              if (x < camera.width && y < camera.height) store(buffer, x, y, block[static_cast<std::size_t>(lane)]);
            }
          }
      } else {
        for (int y = ty; y < y_end; ++y)
          for (int x = tx; x < x_end; ++x) {
            const PixelValue value = shade_pixel(scene, camera, pinhole, settings, filter, frame, x, y);
            store(buffer, x, y, value.rgba);
            rays += value.rays;
            nonfinite += value.nonfinite;
          }
      }
      if (any_aov)
        for (int y = ty; y < y_end; ++y)
          for (int x = tx; x < x_end; ++x) write_aovs(scene, camera, settings, x, y, buffer, rays);
      total_rays += rays;
      total_nonfinite += nonfinite;
    }
  });

  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->rays = total_rays;
    stats->nonfinite_samples = total_nonfinite;
  }
  return buffer;
}

glm::vec4 render_pixel(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings,
                       int frame, int x, int y) {
  const FilterSampler filter;
  const FastPinhole pinhole(camera);
  if (settings.integrator == Integrator::eyelight) {
    std::array<glm::vec4, render::kPacketSize> block;
    std::uint64_t rays = 0;
    const int bx = x - x % kBlock, by = y - y % kBlock;
    shade_eyelight_block(scene, camera, pinhole, settings, filter, frame, bx, by, x, y, block.data(), rays);
    return block[static_cast<std::size_t>((y - by) * kBlock + (x - bx))];
  }
  return shade_pixel(scene, camera, pinhole, settings, filter, frame, x, y).rgba;
}

struct ThreadLimit::Impl {
  std::unique_ptr<tbb::global_control> control;
};

ThreadLimit::ThreadLimit(int threads) : impl_(std::make_unique<Impl>()) {
  if (threads > 0)
    impl_->control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                           static_cast<std::size_t>(threads));
}

ThreadLimit::~ThreadLimit() = default;

}  // namespace camanim
