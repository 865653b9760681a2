#include "camanim/render/preview_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "camanim/render/bsdf.hpp"
#include "camanim/render/integrators.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/render/surface.hpp"

namespace camanim::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct CameraSample {
  glm::vec3 direction{0.0f};
  TraceHit hit;
  bool found = false;
};

// One camera sample's surface, shaded at its own hit.
struct Shaded {
  int lane = 0;
  int sample = 0;
  SurfacePoint surface;
  Frame frame;
  glm::vec3 point{0.0f};  // offset off the surface for secondary rays
  std::optional<ShadingBsdf> bsdf;
  glm::vec3 ambient_term{0.0f};  // sky ambient plus glossy reflection, before occlusion
};

// A secondary ray and what it adds to its lane's sum when it is unblocked
// (shadow rays) or, for occlusion rays, the term its free distance scales.
struct PendingRay {
  glm::vec3 origin, direction;
  float tfar;
  int lane;
  glm::vec3 value;
};

// Traces rays 16 at a time; `use(ray, blocked_or_distance)` receives each result.
class PacketQueue {
 public:
  PacketQueue(const RayTracer& tracer, bool closest, std::uint64_t& rays) : tracer_(tracer), closest_(closest), rays_(rays) {}

  template <class Use>
  void trace(const std::vector<PendingRay>& pending, Use use) {
    for (std::size_t begin = 0; begin < pending.size(); begin += kPacketSize) {
      const std::size_t count = std::min<std::size_t>(kPacketSize, pending.size() - begin);
      RayPacket packet;
      for (std::size_t k = 0; k < static_cast<std::size_t>(kPacketSize); ++k) {
        const bool active = k < count;
        const PendingRay* ray = active ? &pending[begin + k] : nullptr;
        packet.valid[k] = active ? -1 : 0;
        packet.org_x[k] = active ? ray->origin.x : 0.0f;
        packet.org_y[k] = active ? ray->origin.y : 0.0f;
        packet.org_z[k] = active ? ray->origin.z : 0.0f;
        packet.dir_x[k] = active ? ray->direction.x : 0.0f;
        packet.dir_y[k] = active ? ray->direction.y : 0.0f;
        packet.dir_z[k] = active ? ray->direction.z : 1.0f;
        packet.tfar[k] = active ? ray->tfar : 0.0f;
      }
      rays_ += count;
      if (closest_) {
        HitPacket hits;
        tracer_.intersect_packet(packet, hits);
        for (std::size_t k = 0; k < count; ++k)
          use(pending[begin + k], hits.hit(static_cast<int>(k)) ? hits.t[k] : kInfinity);
      } else {
        std::array<bool, kPacketSize> blocked{};
        tracer_.occluded_packet(packet, blocked);
        for (std::size_t k = 0; k < count; ++k) use(pending[begin + k], blocked[k] ? 0.0f : kInfinity);
      }
    }
  }

 private:
  const RayTracer& tracer_;
  bool closest_;
  std::uint64_t& rays_;
};

// Scratch space reused by every block a thread renders.
struct Scratch {
  std::vector<CameraSample> samples;  // lane-major: lane * spp + sample
  std::vector<Shaded> shaded;
  std::vector<int> group_of;
  std::vector<PendingRay> shadow, occlusion;
  std::vector<LightSample> towards;
  std::vector<glm::vec3> unshadowed;
};

}  // namespace

void shade_preview_block(const PixelKernel& kernel, int x0, int y0, std::array<SampleSums, kPacketSize>& sums) {
  const RenderScene& scene = kernel.scene();
  const FrameCamera& camera = kernel.camera();
  const RenderSettings& settings = kernel.settings();
  const Environment& environment = scene.environment();
  const LightSet& lights = scene.lights();
  const int spp = settings.samples_per_pixel();
  const bool pinhole = camera.projection == Projection::perspective && camera.aperture_radius <= 0.0;
  thread_local Scratch scratch;
  std::vector<CameraSample>& samples = scratch.samples;
  samples.assign(static_cast<std::size_t>(kPacketSize * spp), CameraSample{});
  std::array<PixelSampler, kPacketSize> pixels;
  for (int lane = 0; lane < kPacketSize; ++lane)
    pixels[static_cast<std::size_t>(lane)] = PixelSampler(settings.seed, kernel.frame(), x0 + lane % kBlockSize, y0 + lane / kBlockSize);
  const auto in_frame = [&](int lane) { return x0 + lane % kBlockSize < camera.width && y0 + lane / kBlockSize < camera.height; };
  std::uint64_t rays = 0;

  // Camera rays: one packet per sample index.
  for (int s = 0; s < spp; ++s) {
    RayPacket packet;
    for (int lane = 0; lane < kPacketSize; ++lane) {
      const auto k = static_cast<std::size_t>(lane);
      if (!in_frame(lane)) {
        packet.valid[k] = 0;
        packet.org_x[k] = packet.org_y[k] = packet.org_z[k] = 0.0f;
        packet.dir_x[k] = packet.dir_y[k] = 0.0f;
        packet.dir_z[k] = 1.0f;
        packet.tfar[k] = 0.0f;
        continue;
      }
      const int x = x0 + lane % kBlockSize, y = y0 + lane / kBlockSize;
      const SampleStream rng(pixels[k], s);
      const glm::vec2 offset = kernel.filter().sample(rng.pixel_filter());
      const CameraRay ray = pinhole ? CameraRay{kernel.pinhole().origin,
                                                kernel.pinhole().direction(static_cast<float>(x) + 0.5f + offset.x,
                                                                           static_cast<float>(y) + 0.5f + offset.y)}
                                    : lens_camera_ray(camera, {x + 0.5 + static_cast<double>(offset.x), y + 0.5 + static_cast<double>(offset.y)}, rng);
      packet.valid[k] = -1;
      packet.org_x[k] = ray.origin.x;
      packet.org_y[k] = ray.origin.y;
      packet.org_z[k] = ray.origin.z;
      packet.dir_x[k] = ray.direction.x;
      packet.dir_y[k] = ray.direction.y;
      packet.dir_z[k] = ray.direction.z;
      packet.tfar[k] = kInfinity;
      samples[k * static_cast<std::size_t>(spp) + static_cast<std::size_t>(s)].direction = ray.direction;
      ++rays;
    }
    HitPacket hits;
    scene.tracer().intersect_packet(packet, hits);
    for (int lane = 0; lane < kPacketSize; ++lane) {
      if (!in_frame(lane) || !hits.hit(lane)) continue;
      CameraSample& sample = samples[static_cast<std::size_t>(lane * spp + s)];
      sample.found = true;
      sample.hit = hits.trace_hit(lane);
    }
  }

  // Shade every sample at its own hit (textures and normals stay antialiased);
  // group a pixel's samples by the triangle they hit (one plane, so one shadow
  // ray from the group's first sample serves all of them).
  std::vector<Shaded>& shaded = scratch.shaded;
  shaded.clear();
  std::vector<int>& group_of = scratch.group_of;  // per shaded sample: the shaded index of its group's first member
  group_of.clear();
  const float reach = occlusion_reach(scene, settings);
  for (int lane = 0; lane < kPacketSize; ++lane) {
    if (!in_frame(lane)) continue;
    SampleSums& pixel = sums[static_cast<std::size_t>(lane)];
    const std::size_t lane_begin = shaded.size();
    for (int s = 0; s < spp; ++s) {
      const CameraSample& sample = samples[static_cast<std::size_t>(lane * spp + s)];
      ++pixel.count;
      if (!sample.found) {
        if (!settings.transparent_background) pixel.radiance += environment.radiance(sample.direction);
        continue;
      }
      ++pixel.covered;
      Shaded entry{lane, s, resolve_surface(scene.geometry(), sample.hit, sample.direction, kernel.footprint(sample.direction)),
                   {}, {}, std::nullopt, {}};
      const SurfacePoint& surface = entry.surface;
      entry.frame = Frame::from_normal(surface.shading_normal);
      entry.point = offset_origin(surface.position, surface.geometric_normal);
      const glm::vec3 wo = entry.frame.to_local(-sample.direction);
      entry.bsdf.emplace(GltfBsdf{surface.base_color, surface.metallic, surface.roughness}, wo);
      // The sky's cosine-weighted mean and, on glossy surfaces, the mirrored sky
      // (no occlusion of the reflection: a preview approximation).
      const glm::vec3 diffuse = surface.base_color * (1.0f - surface.metallic);
      const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), surface.base_color, surface.metallic);
      const float fresnel_tail = std::pow(1.0f - std::max(0.0f, wo.z), 5.0f);
      const glm::vec3 reflectance = f0 + (glm::vec3(1.0f) - f0) * fresnel_tail * (1.0f - surface.roughness);
      const glm::vec3 mirror = glm::reflect(sample.direction, surface.shading_normal);
      const glm::vec3 blurred = glm::mix(environment.radiance(mirror), environment.ambient_up(), surface.roughness);
      entry.ambient_term = (diffuse * environment.ambient_up() + reflectance * blurred) * surface.occlusion;
      int first_member = static_cast<int>(shaded.size());
      for (std::size_t other = lane_begin; other < shaded.size(); ++other) {
        const TraceHit& seen = samples[static_cast<std::size_t>(lane * spp + shaded[other].sample)].hit;
        if (seen.target.instance == sample.hit.target.instance && seen.target.primitive == sample.hit.target.primitive &&
            seen.triangle == sample.hit.triangle) {
          first_member = group_of[other];
          break;
        }
      }
      group_of.push_back(first_member);
      shaded.push_back(std::move(entry));
    }
  }

  // Per sample: emission, one occlusion ray and one emitter sample from its own point.
  std::vector<PendingRay>& shadow = scratch.shadow;
  std::vector<PendingRay>& occlusion = scratch.occlusion;
  shadow.clear();
  occlusion.clear();
  for (const Shaded& entry : shaded) {
    const SurfacePoint& surface = entry.surface;
    sums[static_cast<std::size_t>(entry.lane)].radiance += surface.emission;
    SampleStream rng(pixels[static_cast<std::size_t>(entry.lane)], entry.sample);
    const glm::vec3 ao_direction = entry.frame.to_world(sample_cosine_hemisphere(rng.get_2d(Slot::occlusion)));
    if (glm::dot(ao_direction, surface.geometric_normal) > 0.0f)
      occlusion.push_back({entry.point, ao_direction, reach, entry.lane, entry.ambient_term});
    else
      sums[static_cast<std::size_t>(entry.lane)].radiance += entry.ambient_term;
    if (!lights.has_emissive()) continue;
    const float u_select = rng.get_1d(Slot::emitter_select);
    const LightSample sample = lights.sample_emissive(surface.position, u_select, rng.get_2d(Slot::emitter_point));
    if (!(sample.pdf > 0.0f) || glm::dot(sample.direction, surface.geometric_normal) <= 0.0f) continue;
    const glm::vec3 f = entry.bsdf->evaluate(entry.frame.to_local(sample.direction)).f_cos;
    if (max_component(f) <= 0.0f) continue;
    shadow.push_back({entry.point, sample.direction, sample.distance * (1.0f - 1e-4f), entry.lane, f * sample.contribution});
  }

  // Punctual lights, per group of a pixel's samples on one surface. Strong
  // lights (at least kStrongLight of the group's unshadowed light) get one
  // shadow ray each, weighed by every member with its own BSDF; the weak rest
  // share one shadow ray to one of them chosen in proportion to its light
  // (unbiased, as in the path integrator).
  constexpr float kStrongLight = 0.05f;
  const auto& punctual = lights.punctual();
  std::vector<LightSample>& towards = scratch.towards;
  std::vector<glm::vec3>& unshadowed = scratch.unshadowed;
  for (std::size_t first = 0; first < shaded.size(); ++first) {
    if (group_of[first] != static_cast<int>(first)) continue;
    const Shaded& head = shaded[first];
    towards.clear();
    unshadowed.clear();
    float total = 0.0f;
    for (const PunctualLight& light : punctual) {
      towards.push_back(lights.sample_punctual(light, head.surface.position));
      const LightSample& sample = towards.back();
      glm::vec3 value(0.0f);
      if (max_component(sample.contribution) > 0.0f && glm::dot(sample.direction, head.surface.geometric_normal) > 0.0f)
        value = head.bsdf->evaluate(head.frame.to_local(sample.direction)).f_cos * sample.contribution;
      unshadowed.push_back(glm::max(value, glm::vec3(0.0f)));
      total += luminance(unshadowed.back());
    }
    if (!(total > 0.0f)) continue;
    float weak_total = 0.0f;
    for (std::size_t j = 0; j < punctual.size(); ++j) {
      const float weight = luminance(unshadowed[j]);
      if (weight <= 0.0f) continue;
      if (weight < kStrongLight * total) {
        weak_total += weight;
        continue;
      }
      glm::vec3 sum = unshadowed[j];
      for (std::size_t member = first + 1; member < shaded.size() && shaded[member].lane == head.lane; ++member) {
        if (group_of[member] != static_cast<int>(first)) continue;
        const Shaded& entry = shaded[member];
        const LightSample sample = lights.sample_punctual(punctual[j], entry.surface.position);
        if (glm::dot(sample.direction, entry.surface.geometric_normal) <= 0.0f) continue;
        sum += entry.bsdf->evaluate(entry.frame.to_local(sample.direction)).f_cos * sample.contribution;
      }
      const float tfar = std::isinf(towards[j].distance) ? kInfinity : towards[j].distance * (1.0f - 1e-4f);
      shadow.push_back({head.point, towards[j].direction, tfar, head.lane, sum});
    }
    if (!(weak_total > 0.0f)) continue;
    SampleStream rng(pixels[static_cast<std::size_t>(head.lane)], head.sample);
    float target = rng.get_1d(Slot::light_select) * weak_total;
    int members = 0;
    for (std::size_t member = first; member < shaded.size() && shaded[member].lane == head.lane; ++member)
      members += group_of[member] == static_cast<int>(first) ? 1 : 0;
    for (std::size_t j = 0; j < punctual.size(); ++j) {
      const float weight = luminance(unshadowed[j]);
      if (weight <= 0.0f || weight >= kStrongLight * total) continue;
      if (target < weight || j + 1 == punctual.size()) {
        const float tfar = std::isinf(towards[j].distance) ? kInfinity : towards[j].distance * (1.0f - 1e-4f);
        shadow.push_back({head.point, towards[j].direction, tfar, head.lane,
                          unshadowed[j] * (weak_total / weight) * static_cast<float>(members)});
        break;
      }
      target -= weight;
    }
  }

  const auto add = [&](int lane, const glm::vec3& value) {
    SampleSums& pixel = sums[static_cast<std::size_t>(lane)];
    if (finite(value)) pixel.radiance += value;
    else ++pixel.nonfinite;
  };
  PacketQueue(scene.tracer(), false, rays).trace(shadow, [&](const PendingRay& ray, float free) {
    if (free > 0.0f) add(ray.lane, ray.value);
  });
  // Occlusion darkens the ambient term by the free distance, far less grainy than a hit/miss test.
  PacketQueue(scene.tracer(), true, rays).trace(occlusion, [&](const PendingRay& ray, float distance) {
    const float visibility = std::isinf(distance) ? 1.0f : 0.2f + 0.8f * std::sqrt(distance / reach);
    add(ray.lane, ray.value * visibility);
  });
  sums[0].rays += rays;
}

}  // namespace camanim::render
