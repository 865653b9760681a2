#include "camanim/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "camanim/base/errors.hpp"
#include "camanim/render/adaptive_sampling.hpp"
#include "camanim/render/bsdf.hpp"
#include "camanim/render/integrators.hpp"
#include "camanim/render/pixel_kernel.hpp"
#include "camanim/render/preview_blocks.hpp"
#include "camanim/render/surface.hpp"

namespace camanim {

using render::CameraRay;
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

render::MotionUpdateStats RenderScene::pose(const SceneAnimator& animator, double start, double end, bool instant) {
  if (!animatable()) return {};
  // When the chosen clips move nothing that is drawn (--animation none, say), every
  // time gives the rest pose: one key serves every frame, and it is posed once.
  if (animator.animated_instances().empty()) start = end = 0.0, instant = true;
  PoseKey key{animator.clips(), start, instant ? start : end, instant};
  if (pose_ && *pose_ == key) return {};
  const auto posing = std::chrono::steady_clock::now();
  if (mesh_bounds_.empty()) {
    // Object-space bounds of each mesh: the corners the time steps' error is measured at.
    mesh_bounds_.assign(scene_->meshes.size(), {glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())});
    for (std::size_t m = 0; m < scene_->meshes.size(); ++m)
      for (const MeshPrimitive& primitive : scene_->meshes[m].primitives)
        for (const glm::vec3& p : primitive.positions) {
          mesh_bounds_[m].first = glm::min(mesh_bounds_[m].first, p);
          mesh_bounds_[m].second = glm::max(mesh_bounds_[m].second, p);
        }
  }
  for (std::size_t i = 0; i < geometry_.instances().size(); ++i) {
    if (!geometry_.instances()[i].movable) continue;
    const int instance = static_cast<int>(i);
    const auto exact = [&](double w) {
      const glm::dmat4 m = animator.world_from_object(instance, start + w * (key.end - start));
      // An animation that throws geometry beyond float range (finite keys can) keeps the rest pose there.
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
          if (!(std::abs(m[c][r]) <= 1e15)) return scene_->instances[i].world_from_object;
      return m;
    };
    const auto& [lower, upper] = mesh_bounds_[static_cast<std::size_t>(scene_->instances[i].mesh)];
    geometry_.set_motion(instance, render::instance_time_steps(exact, instant || !animator.animates(instance), lower, upper));
  }
  const double evaluation = std::chrono::duration<double>(std::chrono::steady_clock::now() - posing).count();
  render::MotionUpdateStats stats = tracer_.update_motion();
  stats.evaluation_seconds = evaluation;
  pose_ = std::move(key);
  return stats;
}

namespace {

constexpr int kTileSize = 16;
constexpr int kBlock = 4;  // packets cover 4 x 4 pixels
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Eyelight for a block of up to 4 x 4 pixels with 16-wide packets; `only` restricts it to one pixel.
void shade_eyelight_block(const render::PixelKernel& kernel, int x0, int y0, int only_x, int only_y, glm::vec4* out,
                          std::uint64_t& rays) {
  const RenderScene& scene = kernel.scene();
  const FrameCamera& camera = kernel.camera();
  const RenderSettings& settings = kernel.settings();
  const render::FastPinhole& pinhole = kernel.pinhole();
  const int frame = kernel.frame();
  const int spp = settings.samples_per_pixel();
  const bool simple = spp == 1 && camera.projection == Projection::perspective && camera.aperture_radius <= 0.0 && !kernel.motion();
  std::array<glm::vec4, render::kPacketSize> sums{};
  render::RayPacket packet;
  render::HitPacket hits;
  std::vector<render::PixelSampler> pixels;
  if (!simple)
    for (int lane = 0; lane < render::kPacketSize; ++lane) pixels.emplace_back(settings.seed, frame, x0 + lane % kBlock, y0 + lane / kBlock);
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
        SampleStream rng(pixels[k], s);
        const glm::vec2 offset = spp > 1 ? kernel.filter().sample(rng.pixel_filter()) : glm::vec2(0.0f);
        render::RayFootprint unused;
        ray = kernel.motion() ? kernel.sample_ray({x + 0.5 + offset.x, y + 0.5 + offset.y}, rng, unused)
                              : render::lens_camera_ray(camera, {x + 0.5 + offset.x, y + 0.5 + offset.y}, rng);
      }
      packet.org_x[k] = ray.origin.x; packet.org_y[k] = ray.origin.y; packet.org_z[k] = ray.origin.z;
      packet.dir_x[k] = ray.direction.x; packet.dir_y[k] = ray.direction.y; packet.dir_z[k] = ray.direction.z;
      packet.tfar[k] = kInfinity;
      packet.time[k] = ray.time;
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

// Depth and normal through the pixel centre of the frame's own camera (so a
// pixel reprojects exactly through the pose in its header, also under motion blur);
// albedo averaged over the pixel's first min(spp, 16) camera samples, the same
// filtered positions as its colour, so that colour / albedo is consistent at
// texture and silhouette edges (misses count 0). One sample: the centre ray.
void write_aovs(const render::PixelKernel& kernel, int x, int y, FrameBuffer& buffer, std::uint64_t& rays) {
  const RenderScene& scene = kernel.scene();
  const FrameCamera& camera = kernel.camera();
  const RenderSettings& settings = kernel.settings();
  const Ray ray = generate_ray(camera, {x + 0.5, y + 0.5});
  const glm::vec3 origin(ray.origin), direction(ray.direction);
  render::TraceHit hit;
  ++rays;
  const bool found = scene.tracer().intersect(origin, direction, 0.0f, kInfinity, hit, kernel.frame_time());
  const std::size_t index = static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer.width) + static_cast<std::size_t>(x);
  render::SurfacePoint surface;
  if (found) surface = render::resolve_surface(scene.geometry(), hit, direction, kernel.footprint(direction));
  if (settings.aov_depth) buffer.depth[index] = found ? hit.t : kInfinity;
  if (settings.aov_normal) {
    const glm::vec3 n = found ? surface.shading_normal : glm::vec3(0.0f);
    for (int c = 0; c < 3; ++c) buffer.normal[index * 3 + static_cast<std::size_t>(c)] = n[c];
  }
  if (settings.aov_albedo) {
    glm::vec3 a = found ? surface.base_color : glm::vec3(0.0f);
    const int samples = std::min(settings.samples_per_pixel(), 16);
    if (samples > 1) {
      a = glm::vec3(0.0f);
      const render::PixelSampler pixel(settings.seed, kernel.frame(), x, y);
      for (int s = 0; s < samples; ++s) {
        const SampleStream rng(pixel, s);
        const glm::vec2 offset = kernel.filter().sample(rng.pixel_filter());
        render::RayFootprint footprint;
        const CameraRay sample = kernel.sample_ray({x + 0.5 + offset.x, y + 0.5 + offset.y}, rng, footprint);
        render::TraceHit sample_hit;
        ++rays;
        if (scene.tracer().intersect(sample.origin, sample.direction, 0.0f, kInfinity, sample_hit, sample.time))
          a += render::resolve_surface(scene.geometry(), sample_hit, sample.direction, footprint).base_color;
      }
      a /= static_cast<float>(samples);
    }
    for (int c = 0; c < 3; ++c) buffer.albedo[index * 3 + static_cast<std::size_t>(c)] = a[c];
  }
}

// A pixel's spp samples in up to four consecutive blocks (the same samples as one
// range) and the variance of their mean's luminance from the spread of the block
// means: s^2 / blocks. Blocks of a scrambled Sobol sequence are each stratified, so
// this overestimates slightly, which only makes a denoiser more careful. 0 for spp < 2.
// `first_half`, when given, receives the sums of samples [0, spp / 2) (then three
// samples are split in two blocks, not three, so that spp / 2 is a block boundary).
float add_samples_with_variance(const render::PixelKernel& kernel, int x, int y, int spp, render::SampleSums& sums,
                                render::SampleSums* first_half = nullptr) {
  const int blocks = first_half && spp == 3 ? 2 : std::min(spp, 4);
  std::array<float, 4> means{};
  for (int b = 0; b < blocks; ++b) {
    render::SampleSums part;
    kernel.add_samples(x, y, spp * b / blocks, spp * (b + 1) / blocks, part);
    means[static_cast<std::size_t>(b)] = render::luminance(part.radiance) / static_cast<float>(std::max(part.count, 1));
    if (first_half && 2 * b < blocks) {
      first_half->radiance += part.radiance;
      first_half->specular += part.specular;
      first_half->count += part.count;
    }
    sums.radiance += part.radiance;
    sums.specular += part.specular;
    sums.covered += part.covered;
    sums.count += part.count;
    sums.rays += part.rays;
    sums.nonfinite += part.nonfinite;
  }
  if (blocks < 2) return 0.0f;
  float mean = 0.0f;
  for (int b = 0; b < blocks; ++b) mean += means[static_cast<std::size_t>(b)];
  mean /= static_cast<float>(blocks);
  float squares = 0.0f;
  for (int b = 0; b < blocks; ++b) squares += (means[static_cast<std::size_t>(b)] - mean) * (means[static_cast<std::size_t>(b)] - mean);
  return squares / static_cast<float>((blocks - 1) * blocks);
}

void store(FrameBuffer& buffer, int x, int y, const glm::vec4& rgba) {
  const std::size_t index = (static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer.width) + static_cast<std::size_t>(x)) * 4;
  for (int c = 0; c < 4; ++c) buffer.rgba[index + static_cast<std::size_t>(c)] = rgba[c];
}

// The diffuse / specular split of a pixel's mean (diffuse = mean - specular, so the
// two add up to the colour to one rounding) and of its first half's.
void store_split(FrameBuffer& buffer, int x, int y, const render::SampleSums& sums, const render::SampleSums& first_half) {
  const std::size_t index = (static_cast<std::size_t>(y) * static_cast<std::size_t>(buffer.width) + static_cast<std::size_t>(x)) * 3;
  const auto split = [&](const render::SampleSums& part, std::vector<float>& diffuse, std::vector<float>& specular) {
    const float n = static_cast<float>(std::max(part.count, 1));
    const glm::vec3 mean = part.radiance / n, mean_specular = part.specular / n;
    for (int c = 0; c < 3; ++c) {
      specular[index + static_cast<std::size_t>(c)] = mean_specular[c];
      diffuse[index + static_cast<std::size_t>(c)] = mean[c] - mean_specular[c];
    }
  };
  split(sums, buffer.diffuse, buffer.specular);
  split(first_half.count > 0 ? first_half : sums, buffer.diffuse_half, buffer.specular_half);
}

}  // namespace

FrameBuffer render_frame(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings,
                         int frame, FrameStats* stats, const CameraMotion* motion,
                         const TileProgress& progress) {
  FrameBuffer buffer;
  render_frame(scene, camera, settings, frame, buffer, stats, motion, progress);
  return buffer;
}

void render_frame(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings, int frame,
                  FrameBuffer& buffer, FrameStats* stats, const CameraMotion* motion,
                  const TileProgress& progress) {
  // Callers validate cameras with their file names; this keeps Embree's ray assertions unreachable.
  if (!is_renderable(camera))
    throw InputError("frame " + std::to_string(frame) + ": the camera is too far out or degenerate to render");
  const auto start = std::chrono::steady_clock::now();
  buffer.width = camera.width;
  buffer.height = camera.height;
  const std::size_t pixels = static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  // resize() keeps a reused buffer's memory and values: no zeroing, since every
  // pixel below is written (by the integrators' tile loops, write_aovs and render_adaptive).
  const auto size_for = [pixels](std::vector<float>& values, bool wanted, std::size_t per_pixel) {
    if (wanted) values.resize(pixels * per_pixel);
    else values.clear();
  };
  const bool variance = settings.aov_variance && !settings.adaptive_sampling() && settings.integrator != Integrator::eyelight;
  size_for(buffer.rgba, true, 4);
  size_for(buffer.depth, settings.aov_depth, 1);
  size_for(buffer.normal, settings.aov_normal, 3);
  size_for(buffer.albedo, settings.aov_albedo, 3);
  size_for(buffer.variance, variance, 1);
  size_for(buffer.samples, settings.adaptive_sampling(), 1);
  const bool split = settings.aov_specular && !settings.adaptive_sampling() &&
                     (settings.integrator == Integrator::path || settings.integrator == Integrator::ao);
  for (std::vector<float>* values : {&buffer.diffuse, &buffer.specular, &buffer.diffuse_half, &buffer.specular_half})
    size_for(*values, split, 3);

  const render::PixelKernel kernel(scene, camera, settings, frame, motion);
  const int tiles_x = (camera.width + kTileSize - 1) / kTileSize;
  const int tiles_y = (camera.height + kTileSize - 1) / kTileSize;
  std::atomic<std::uint64_t> total_rays{0};
  std::atomic<std::uint64_t> total_nonfinite{0};
  std::atomic<int> tiles_done{0};
  const bool any_aov = settings.aov_depth || settings.aov_normal || settings.aov_albedo;
  const bool adaptive = settings.adaptive_sampling();
  if (adaptive) {
    const render::AdaptiveStats adaptive_stats = render::render_adaptive(kernel, buffer, start, progress);
    total_rays += adaptive_stats.rays;
    total_nonfinite += adaptive_stats.nonfinite;
  }
  const bool preview = !adaptive && settings.integrator == Integrator::preview;
  if (preview) {
    const render::PreviewCounts counts = render::render_preview(kernel, buffer);
    total_rays += counts.rays;
    total_nonfinite += counts.nonfinite;
  }

  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& range) {
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      std::uint64_t rays = 0, nonfinite = 0;
      const int tx = (tile % tiles_x) * kTileSize, ty = (tile / tiles_x) * kTileSize;
      const int x_end = std::min(tx + kTileSize, camera.width), y_end = std::min(ty + kTileSize, camera.height);
      if (adaptive || preview) {
        // Colour is done; only the AOVs remain.
      } else if (settings.integrator == Integrator::eyelight) {
        for (int by = ty; by < y_end; by += kBlock)
          for (int bx = tx; bx < x_end; bx += kBlock) {
            std::array<glm::vec4, render::kPacketSize> block;
            shade_eyelight_block(kernel, bx, by, -1, -1, block.data(), rays);
            for (int lane = 0; lane < render::kPacketSize; ++lane) {
              const int x = bx + lane % kBlock, y = by + lane / kBlock;
              if (x < camera.width && y < camera.height) store(buffer, x, y, block[static_cast<std::size_t>(lane)]);
            }
          }
      } else {
        const int spp = settings.samples_per_pixel();
        for (int y = ty; y < y_end; ++y)
          for (int x = tx; x < x_end; ++x) {
            render::SampleSums sums, first_half;
            const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(x);
            if (variance || split) {
              const float pixel_variance = add_samples_with_variance(kernel, x, y, spp, sums, split ? &first_half : nullptr);
              if (variance) buffer.variance[pixel] = pixel_variance;
            } else {
              kernel.add_samples(x, y, 0, spp, sums);
            }
            store(buffer, x, y, sums.mean());
            if (split) store_split(buffer, x, y, sums, first_half);
            rays += sums.rays;
            nonfinite += sums.nonfinite;
          }
      }
      if (any_aov)
        for (int y = ty; y < y_end; ++y)
          for (int x = tx; x < x_end; ++x) write_aovs(kernel, x, y, buffer, rays);
      total_rays += rays;
      total_nonfinite += nonfinite;
      // Adaptive frames report their rounds themselves; this pass only adds AOVs.
      if (progress && !adaptive) progress(++tiles_done, tiles_x * tiles_y);
    }
  });

  if (stats) {
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    stats->rays = total_rays;
    stats->nonfinite_samples = total_nonfinite;
  }
}

std::optional<double> centre_depth(const RenderScene& scene, const FrameCamera& camera) {
  const Ray ray = generate_ray(camera, {0.5 * camera.width, 0.5 * camera.height});
  render::TraceHit hit;
  if (!scene.tracer().intersect(glm::vec3(ray.origin), glm::vec3(ray.direction), 0.0f, kInfinity, hit)) return std::nullopt;
  return static_cast<double>(hit.t) * glm::dot(ray.direction, camera.forward);
}

glm::vec4 render_pixel(const RenderScene& scene, const FrameCamera& camera, const RenderSettings& settings,
                       int frame, int x, int y, const CameraMotion* motion) {
  if (settings.adaptive_sampling()) {
    // A pixel's sample count depends on its neighbours' noise: render the frame.
    const FrameBuffer whole = render_frame(scene, camera, settings, frame, nullptr, motion);
    const std::size_t index = (static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) + static_cast<std::size_t>(x)) * 4;
    return {whole.rgba[index], whole.rgba[index + 1], whole.rgba[index + 2], whole.rgba[index + 3]};
  }
  const render::PixelKernel kernel(scene, camera, settings, frame, motion);
  if (settings.integrator == Integrator::preview) return render::render_preview_pixel(kernel, x, y);
  if (settings.integrator == Integrator::eyelight) {
    std::array<glm::vec4, render::kPacketSize> block;
    std::uint64_t rays = 0;
    const int bx = x - x % kBlock, by = y - y % kBlock;
    shade_eyelight_block(kernel, bx, by, x, y, block.data(), rays);
    return block[static_cast<std::size_t>((y - by) * kBlock + (x - bx))];
  }
  render::SampleSums sums;
  kernel.add_samples(x, y, 0, settings.samples_per_pixel(), sums);
  return sums.mean();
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
