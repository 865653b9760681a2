#include "camanim/render/preview_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "camanim/render/bsdf.hpp"
#include "camanim/render/integrators.hpp"
#include "camanim/render/preview_lights.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/render/surface.hpp"

namespace camanim::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Samples join a group when their geometric normals are within about 8 degrees
// and their planes within kGroupPlane pixel footprints.
constexpr float kGroupFacing = 0.99f;
constexpr float kGroupPlane = 1.0f;
// The filter's plane tolerance, in pixel footprints at the centre's depth.
constexpr float kFilterPlane = 2.0f;
// Sampled light is filtered on dielectrics at least this rough (little highlight to smear).
constexpr float kFilteredRoughness = 0.6f;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct CameraSample {
  glm::vec3 direction{0.0f};
  TraceHit hit;
  SurfacePoint surface;
  bool found = false;
};

// Samples of one pixel on one surface, lit once with their mean material.
struct Group {
  int lane = 0;
  int head = 0;     // sample index of the first member (its hit is the group's point)
  int members = 0;
  glm::vec3 base_color{0.0f}, shading_normal{0.0f}, direction{0.0f};
  float metallic = 0.0f, roughness = 0.0f, occlusion = 0.0f;
  float clearcoat = 0.0f, clearcoat_roughness = 0.0f;
  bool principal = false;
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
        packet.time[k] = active ? ray->time : 0.0f;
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
  std::vector<Group> groups;
  std::vector<int> group_of;          // per sample: its group, -1 for misses
  std::vector<PendingRay> shadow, occlusion;
  PunctualScratch punctual;
  std::vector<MemberBsdf> member_bsdfs;
};

// `footprints` pixel footprints at `distance` along a camera ray, in world units.
float tolerance_at(const PixelKernel& kernel, float distance, float footprints) {
  const FrameCamera& camera = kernel.camera();
  const float footprint = camera.projection == Projection::orthographic
                              ? static_cast<float>(2.0 * camera.half_height / camera.height)
                              : distance * kernel.pinhole().scale_y;
  return footprints * footprint + 1e-5f;
}

// A camera sample's ray through the thin lens or at its time in the shutter.
CameraRay sampled_ray(const PixelKernel& kernel, glm::dvec2 pixel, const SampleStream& rng) {
  if (!kernel.motion()) return lens_camera_ray(kernel.camera(), pixel, rng);
  RayFootprint unused;
  return kernel.sample_ray(pixel, rng, unused);
}

}  // namespace

void shade_preview_block(const PixelKernel& kernel, int x0, int y0, PreviewImage& image, PreviewCounts& counts) {
  const RenderScene& scene = kernel.scene();
  const FrameCamera& camera = kernel.camera();
  const RenderSettings& settings = kernel.settings();
  const Environment& environment = scene.environment();
  const LightSet& lights = scene.lights();
  const int spp = settings.samples_per_pixel();
  // A moving camera (motion blur) takes each sample's camera at its time; its
  // surfaces are resolved with the frame camera's footprints, which differ from
  // the sample's by the small turn within one shutter window.
  const bool pinhole = camera.projection == Projection::perspective && camera.aperture_radius <= 0.0 && !kernel.motion();
  thread_local Scratch scratch;
  std::vector<CameraSample>& samples = scratch.samples;
  samples.resize(static_cast<std::size_t>(kPacketSize * spp));  // only `found` needs resetting: the rest is written before use
  for (CameraSample& sample : samples) sample.found = false;
  std::array<PixelSampler, kPacketSize> pixels;
  for (int lane = 0; lane < kPacketSize; ++lane)
    pixels[static_cast<std::size_t>(lane)] = PixelSampler(settings.seed, kernel.frame(), x0 + lane % kBlockSize, y0 + lane / kBlockSize);
  // The principal groups' checkerboard rays: one 8-point stratified set over the
  // block's traced pixels (lane / 2 = point index), its own scramble per block.
  const PixelSampler block_sampler(mix64(settings.seed + 0x5eed0b10c4ULL), kernel.frame(), x0, y0);
  const auto in_frame = [&](int lane) { return x0 + lane % kBlockSize < camera.width && y0 + lane / kBlockSize < camera.height; };
  std::uint64_t rays = 0;

  // Camera rays: one packet per sample index; every hit resolves its own surface.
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
                                    : sampled_ray(kernel, {x + 0.5 + static_cast<double>(offset.x), y + 0.5 + static_cast<double>(offset.y)}, rng);
      packet.valid[k] = -1;
      packet.org_x[k] = ray.origin.x;
      packet.org_y[k] = ray.origin.y;
      packet.org_z[k] = ray.origin.z;
      packet.dir_x[k] = ray.direction.x;
      packet.dir_y[k] = ray.direction.y;
      packet.dir_z[k] = ray.direction.z;
      packet.tfar[k] = kInfinity;
      packet.time[k] = ray.time;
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
      sample.surface = resolve_surface(scene.geometry(), sample.hit, sample.direction, kernel.footprint(sample.direction));
    }
  }

  // Group each pixel's samples by surface (compared with the group heads only);
  // the principal group is the one with most members (the first on a tie).
  std::vector<Group>& groups = scratch.groups;
  std::vector<int>& group_of = scratch.group_of;
  groups.clear();
  group_of.assign(samples.size(), -1);
  for (int lane = 0; lane < kPacketSize; ++lane) {
    if (!in_frame(lane)) continue;
    const std::size_t lane_begin = groups.size();
    PreviewPixel& pixel = image.at(x0 + lane % kBlockSize, y0 + lane / kBlockSize);
    pixel = PreviewPixel{};  // storage is reused between frames
    for (int s = 0; s < spp; ++s) {
      const std::size_t index = static_cast<std::size_t>(lane * spp + s);
      const CameraSample& sample = samples[index];
      ++pixel.count;
      if (!sample.found) {
        if (!settings.transparent_background) pixel.fixed += environment.radiance(sample.direction);
        continue;
      }
      ++pixel.covered;
      const SurfacePoint& surface = sample.surface;
      pixel.fixed += surface.emission;
      std::size_t joined = groups.size();
      for (std::size_t g = lane_begin; g < groups.size(); ++g) {
        const CameraSample& head = samples[static_cast<std::size_t>(lane * spp + groups[g].head)];
        if (head.hit.target.instance != sample.hit.target.instance || head.hit.target.primitive != sample.hit.target.primitive) continue;
        if (glm::dot(head.surface.geometric_normal, surface.geometric_normal) < kGroupFacing) continue;
        const float plane = std::abs(glm::dot(head.surface.geometric_normal, surface.position - head.surface.position));
        if (plane > tolerance_at(kernel, head.hit.t, kGroupPlane)) continue;
        joined = g;
        break;
      }
      if (joined == groups.size()) {
        Group group;
        group.lane = lane;
        group.head = s;
        groups.push_back(group);
      }
      Group& group = groups[joined];
      ++group.members;
      group.base_color += surface.base_color;
      group.shading_normal += surface.shading_normal;
      group.direction += sample.direction;
      group.metallic += surface.metallic;
      group.roughness += surface.roughness;
      group.clearcoat += surface.clearcoat;
      group.clearcoat_roughness += surface.clearcoat_roughness;
      group.occlusion += surface.occlusion;
      group_of[index] = static_cast<int>(joined);
    }
    std::size_t principal = groups.size();
    for (std::size_t g = lane_begin; g < groups.size(); ++g)
      if (principal == groups.size() || groups[g].members > groups[principal].members) principal = g;
    if (principal < groups.size()) groups[principal].principal = true;
  }

  // Per group: its mean material, the ambient term, one occlusion ray and one emitter sample.
  std::vector<PendingRay>& shadow = scratch.shadow;
  std::vector<PendingRay>& occlusion = scratch.occlusion;
  shadow.clear();
  occlusion.clear();
  const float reach = occlusion_reach(scene, settings);
  std::vector<MemberBsdf>& member_bsdfs = scratch.member_bsdfs;
  rank_punctual_lights(lights, scratch.punctual);
  // The emitters' weights, once for the box around the block's groups.
  LightSet::NearEmitters near;
  if (lights.has_emissive() && !groups.empty()) {
    glm::vec3 lower(kInfinity), upper(-kInfinity);
    for (const Group& group : groups) {
      const glm::vec3& position = samples[static_cast<std::size_t>(group.lane * spp + group.head)].surface.position;
      lower = glm::min(lower, position);
      upper = glm::max(upper, position);
    }
    near = lights.near_emitters(lower, upper);
  }
  for (std::size_t group_number = 0; group_number < groups.size(); ++group_number) {
    const Group& group = groups[group_number];
    const int group_index = static_cast<int>(group_number);
    const int lane = group.lane;
    const int x = x0 + lane % kBlockSize, y = y0 + lane / kBlockSize;
    PreviewPixel& pixel = image.at(x, y);
    const CameraSample& head = samples[static_cast<std::size_t>(lane * spp + group.head)];
    const SurfacePoint& surface = head.surface;
    const float members = static_cast<float>(group.members);
    const float inverse = 1.0f / members;
    const glm::vec3 base_color = group.base_color * inverse;
    const float metallic = group.metallic * inverse, roughness = group.roughness * inverse;
    const float length = glm::length(group.shading_normal);
    const glm::vec3 shading_normal = length > 0.0f ? group.shading_normal / length : surface.shading_normal;
    const float direction_length = glm::length(group.direction);
    const glm::vec3 direction = direction_length > 0.0f ? group.direction / direction_length : head.direction;
    const Frame frame = Frame::from_normal(shading_normal);
    const glm::vec3 point = offset_origin(surface.position, surface.geometric_normal);
    const glm::vec3 wo = frame.to_local(-direction);
    const float clearcoat = group.clearcoat * inverse, clearcoat_roughness = group.clearcoat_roughness * inverse;
    const GltfBsdf material{base_color, metallic, roughness, clearcoat, clearcoat_roughness};
    const ShadingBsdf bsdf(material, wo);
    // The sky's cosine-weighted mean and, on glossy surfaces, the mirrored sky
    // (no occlusion of the reflection: a preview approximation).
    const glm::vec3 diffuse = base_color * (1.0f - metallic);
    const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base_color, metallic);
    const float grazing = 1.0f - std::clamp(wo.z, 0.0f, 1.0f);
    const float fresnel_tail = grazing * grazing * grazing * grazing * grazing;
    const glm::vec3 reflectance = f0 + (glm::vec3(1.0f) - f0) * fresnel_tail * (1.0f - roughness);
    const glm::vec3 mirror = glm::reflect(direction, shading_normal);
    const glm::vec3 blurred = glm::mix(environment.radiance(mirror), environment.ambient_up(), roughness);
    glm::vec3 ambient = diffuse * environment.ambient_up() + reflectance * blurred;
    if (clearcoat > 0.0f) {
      // The coat mirrors the sky with its own roughness and takes c F(n.v) from the base.
      const float coat = clearcoat * (0.04f + 0.96f * fresnel_tail);
      const glm::vec3 coat_blurred = glm::mix(environment.radiance(mirror), environment.ambient_up(), clearcoat_roughness);
      ambient = ambient * (1.0f - coat) + coat * coat_blurred;
    }
    ambient *= group.occlusion * inverse;
    if (!finite(ambient)) {
      ++counts.nonfinite;
      ambient = glm::vec3(0.0f);
    }
    const glm::vec3 demodulate = glm::max(diffuse + f0, glm::vec3(1e-3f));
    if (group.principal) {
      pixel.members = group.members;
      pixel.ambient = ambient;
      pixel.reflectance = demodulate;
      pixel.position = surface.position;
      pixel.normal = surface.geometric_normal;
      pixel.tolerance = tolerance_at(kernel, head.hit.t, kFilterPlane);
    }

    // Principal groups trace their occlusion ray on the pixels of one colour of
    // a checkerboard (8 of a block's 16, one stratified 8-point set) and the
    // filter fills in the others from their neighbours. Their sampled light
    // (emitter and weak punctual lights) is filtered the same way on rough
    // dielectrics only: on glossy or metal surfaces it is mostly highlights,
    // which a filter would smear, so there it is traced per pixel and kept as is.
    const bool checker = ((x + y) & 1) == 0;
    const bool filter_light = group.principal && roughness >= kFilteredRoughness && metallic < 0.5f &&
                              (clearcoat <= 0.0f || clearcoat_roughness >= kFilteredRoughness);
    const bool trace_occlusion = !group.principal || checker;
    const bool trace_light = !filter_light || checker;
    if (group.principal) {
      pixel.traced = checker;
      pixel.filter_light = filter_light;
    }
    SampleStream own(pixels[static_cast<std::size_t>(lane)], group.head);
    SampleStream interleaved(block_sampler, lane / 2);
    SampleStream& rng = group.principal && checker ? interleaved : own;
    if (trace_occlusion) {
      const glm::vec3 ao_direction = frame.to_world(sample_cosine_hemisphere(rng.get_2d(Slot::occlusion)));
      if (glm::dot(ao_direction, surface.geometric_normal) > 0.0f)
        occlusion.push_back({point, ao_direction, reach, lane, group.principal ? Target::principal_occlusion : Target::fixed,
                             ambient * members, surface.time});
      else if (!group.principal)
        pixel.fixed += ambient * members;  // the principal group's visibility stays 1
    }
    if (trace_light && lights.has_emissive()) {
      const float u_select = rng.get_1d(Slot::emitter_select);
      const LightSample sample = lights.sample_emissive_near(near, surface.position, u_select, rng.get_2d(Slot::emitter_point));
      if (sample.pdf > 0.0f && glm::dot(sample.direction, surface.geometric_normal) > 0.0f) {
        const glm::vec3 f = bsdf.evaluate(frame.to_local(sample.direction)).f_cos;
        if (max_component(f) > 0.0f) {
          const glm::vec3 value = filter_light ? f * sample.contribution / demodulate : f * sample.contribution * members;
          shadow.push_back({point, sample.direction, sample.distance * (1.0f - 1e-4f), lane,
                            filter_light ? Target::principal_sampled : Target::fixed, value, surface.time});
        }
      }
    }

    // Punctual lights: strong ones get a shadow ray each, the weak rest share one (preview_lights.hpp).
    // Glossy groups of several samples weigh strong lights with each member's own BSDF.
    member_bsdfs.clear();
    if (!filter_light && group.members > 1)
      for (int m = group.head; m < spp; ++m) {
        const std::size_t index = static_cast<std::size_t>(lane * spp + m);
        if (group_of[index] != group_index) continue;
        const SurfacePoint& own_surface = samples[index].surface;
        const Frame own_frame = Frame::from_normal(own_surface.shading_normal);
        member_bsdfs.emplace_back(own_frame, ShadingBsdf(GltfBsdf{own_surface.base_color, own_surface.metallic, own_surface.roughness,
                                                                  own_surface.clearcoat, own_surface.clearcoat_roughness},
                                                         own_frame.to_local(-samples[index].direction)));
      }
    LitGroup lit;
    lit.material = &material;
    lit.bsdf = &bsdf;
    lit.frame = &frame;
    lit.wo = wo;
    lit.position = surface.position;
    lit.geometric_normal = surface.geometric_normal;
    lit.origin = point;
    lit.member_bsdfs = member_bsdfs;
    lit.members = members;
    lit.lane = lane;
    lit.time = surface.time;
    lit.filter_light = filter_light;
    lit.trace_light = trace_light;
    lit.demodulate = demodulate;
    queue_punctual_lights(lights, lit, own, scratch.punctual, shadow);
  }

  const auto add = [&](const PendingRay& ray, const glm::vec3& value) {
    PreviewPixel& pixel = image.at(x0 + ray.lane % kBlockSize, y0 + ray.lane / kBlockSize);
    if (!finite(value)) {
      ++counts.nonfinite;
      return;
    }
    if (ray.target == Target::principal_sampled) pixel.sampled += value;
    else pixel.fixed += value;
  };
  PacketQueue(scene.tracer(), false, rays).trace(shadow, [&](const PendingRay& ray, float free) {
    if (free > 0.0f) add(ray, ray.value);
  });
  // Occlusion darkens the ambient term by the free distance, far less grainy than a hit/miss test.
  PacketQueue(scene.tracer(), true, rays).trace(occlusion, [&](const PendingRay& ray, float distance) {
    const float visibility = std::isinf(distance) ? 1.0f : 0.2f + 0.8f * std::sqrt(distance / reach);
    if (ray.target == Target::principal_occlusion)
      image.at(x0 + ray.lane % kBlockSize, y0 + ray.lane / kBlockSize).occlusion = visibility;
    else
      add(ray, ray.value * visibility);
  });
  counts.rays += rays;
}

}  // namespace camanim::render
