#include "camanim/render/preview_blocks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "camanim/render/bsdf.hpp"
#include "camanim/render/integrators.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/render/surface.hpp"

namespace camanim::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr int kFilterRadius = 3;  // taps on each side, in each of the two passes
// Samples join a group when their geometric normals are within about 8 degrees
// and their planes within kGroupPlane pixel footprints.
constexpr float kGroupFacing = 0.99f;
constexpr float kGroupPlane = 1.0f;
// The filter's plane tolerance, in pixel footprints at the centre's depth.
constexpr float kFilterPlane = 2.0f;
// Normals at more than about 45 degrees never mix (a wall and the floor);
// fluted columns and gentle curves do, with less weight.
constexpr float kFilterFacing = 0.7f;
// Sampled light is filtered on dielectrics at least this rough (little highlight to smear).
constexpr float kFilteredRoughness = 0.6f;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// What the filter and the final colour need of one pixel.
struct PreviewPixel {
  glm::vec3 fixed{0.0f};  // sum over samples of what is not filtered: sky, emission, punctual light, other groups
  int count = 0;          // camera samples
  int covered = 0;        // samples whose camera ray hit geometry (alpha)
  int members = 0;        // samples in the principal group (0: no group, nothing to filter)
  bool traced = false;    // the principal group traced its occlusion (and filtered light) rays: every other pixel
  bool filter_light = false;  // its sampled light is filtered (rough dielectrics), else it is in `fixed`
  glm::vec3 ambient{0.0f};      // principal group, per sample: sky ambient and reflection before occlusion
  float occlusion = 1.0f;       // principal group: its occlusion ray's visibility
  glm::vec3 reflectance{1.0f};  // principal group: the sampled light is stored divided by it
  glm::vec3 sampled{0.0f};      // principal group, per sample: emitter and weak punctual light / reflectance
  glm::vec3 position{0.0f};     // principal group's first hit and geometric normal: the filter's guide
  glm::vec3 normal{0.0f};
  float tolerance = 0.0f;       // plane distance at which the filter's weight reaches zero
};

// A rectangle of raw preview pixels in frame coordinates (the whole frame, or a
// neighbourhood for render_preview_pixel), whole 4 x 4 blocks clipped to the frame.
struct PreviewImage {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<PreviewPixel> pixels;
  PreviewPixel& at(int x, int y) {
    return pixels[static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x - x0)];
  }
  const PreviewPixel& at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x - x0)];
  }
};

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

// A secondary ray and where its result goes: unblocked shadow rays add `value`,
// occlusion rays scale it by their free distance.
enum class Target : std::uint8_t { fixed, principal_sampled, principal_occlusion };
struct PendingRay {
  glm::vec3 origin, direction;
  float tfar;
  int lane;
  Target target;
  glm::vec3 value;
  float time = 0.0f;  // the camera sample's ray time (animated instances)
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
  std::vector<LightSample> towards;
  std::vector<glm::vec3> unshadowed;
  std::vector<std::pair<Frame, ShadingBsdf>> member_bsdfs;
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

// Renders the block whose top-left pixel is (x0, y0) into `image` (pixels outside the frame are skipped).
void shade_block(const PixelKernel& kernel, int x0, int y0, PreviewImage& image, PreviewCounts& counts) {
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
  const auto& punctual = lights.punctual();
  std::vector<LightSample>& towards = scratch.towards;
  std::vector<glm::vec3>& unshadowed = scratch.unshadowed;
  constexpr float kStrongLight = 0.05f;
  std::vector<std::pair<Frame, ShadingBsdf>>& member_bsdfs = scratch.member_bsdfs;
  for (std::size_t group_number = 0; group_number < groups.size(); ++group_number) {
    const Group& group = groups[group_number];
    const int group_index = static_cast<int>(group_number);
    member_bsdfs.clear();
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
    const ShadingBsdf bsdf(GltfBsdf{base_color, metallic, roughness, clearcoat, clearcoat_roughness}, wo);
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
      const LightSample sample = lights.sample_emissive_near(surface.position, u_select, rng.get_2d(Slot::emitter_point));
      if (sample.pdf > 0.0f && glm::dot(sample.direction, surface.geometric_normal) > 0.0f) {
        const glm::vec3 f = bsdf.evaluate(frame.to_local(sample.direction)).f_cos;
        if (max_component(f) > 0.0f) {
          const glm::vec3 value = filter_light ? f * sample.contribution / demodulate : f * sample.contribution * members;
          shadow.push_back({point, sample.direction, sample.distance * (1.0f - 1e-4f), lane,
                            filter_light ? Target::principal_sampled : Target::fixed, value, surface.time});
        }
      }
    }

    // Punctual lights: strong ones (at least kStrongLight of the group's
    // unshadowed light) get one shadow ray each; the weak rest share one shadow
    // ray to one of them chosen in proportion to its light (unbiased).
    towards.clear();
    unshadowed.clear();
    float total = 0.0f;
    for (const PunctualLight& light : punctual) {
      towards.push_back(lights.sample_punctual(light, surface.position));
      const LightSample& sample = towards.back();
      glm::vec3 value(0.0f);
      if (max_component(sample.contribution) > 0.0f && glm::dot(sample.direction, surface.geometric_normal) > 0.0f)
        value = bsdf.evaluate(frame.to_local(sample.direction)).f_cos * sample.contribution;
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
      const float tfar = std::isinf(towards[j].distance) ? kInfinity : towards[j].distance * (1.0f - 1e-4f);
      glm::vec3 value = unshadowed[j] * members;
      if (!filter_light && group.members > 1) {
        // Highlights of glossy surfaces: every member weighs the light with its
        // own material, normal and view, so a sharp highlight stays antialiased.
        if (member_bsdfs.empty())
          for (int m = group.head; m < spp; ++m) {
            const std::size_t index = static_cast<std::size_t>(lane * spp + m);
            if (group_of[index] != group_index) continue;
            const SurfacePoint& own_surface = samples[index].surface;
            const Frame own_frame = Frame::from_normal(own_surface.shading_normal);
            member_bsdfs.emplace_back(own_frame, ShadingBsdf(GltfBsdf{own_surface.base_color, own_surface.metallic, own_surface.roughness,
                                                                                 own_surface.clearcoat, own_surface.clearcoat_roughness},
                                                             own_frame.to_local(-samples[index].direction)));
          }
        value = glm::vec3(0.0f);
        if (glm::dot(towards[j].direction, surface.geometric_normal) > 0.0f)
          for (const auto& [own_frame, own_bsdf] : member_bsdfs)
            value += glm::max(own_bsdf.evaluate(own_frame.to_local(towards[j].direction)).f_cos * towards[j].contribution, glm::vec3(0.0f));
      }
      shadow.push_back({point, towards[j].direction, tfar, lane, Target::fixed, value, surface.time});
    }
    if (!trace_light || !(weak_total > 0.0f)) continue;
    float target = own.get_1d(Slot::light_select) * weak_total;
    for (std::size_t j = 0; j < punctual.size(); ++j) {
      const float weight = luminance(unshadowed[j]);
      if (weight <= 0.0f || weight >= kStrongLight * total) continue;
      if (target < weight || j + 1 == punctual.size()) {
        const float tfar = std::isinf(towards[j].distance) ? kInfinity : towards[j].distance * (1.0f - 1e-4f);
        const glm::vec3 value = unshadowed[j] * (weak_total / weight);
        if (filter_light) shadow.push_back({point, towards[j].direction, tfar, lane, Target::principal_sampled, value / demodulate, surface.time});
        else shadow.push_back({point, towards[j].direction, tfar, lane, Target::fixed, value * members, surface.time});
        break;
      }
      target -= weight;
    }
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

// The filter's weight of `tap` for `centre`: zero off the centre's surface,
// falling with the angle between their normals and the tap's distance from the centre's plane.
float guide_weight(const PreviewPixel& centre, const PreviewPixel& tap) {
  if (tap.members == 0) return 0.0f;
  const float facing = glm::dot(centre.normal, tap.normal);
  if (facing <= kFilterFacing) return 0.0f;
  const float plane = std::abs(glm::dot(centre.normal, tap.position - centre.position));
  if (plane >= centre.tolerance) return 0.0f;
  const float alike = (facing - kFilterFacing) / (1.0f - kFilterFacing);
  const float closeness = 1.0f - plane / centre.tolerance;
  return alike * alike * closeness * closeness;
}

// Occlusion (w) and demodulated sampled light (xyz) of a principal group, filtered along one axis.
using Terms = glm::vec4;

// Terms with w < 0 are missing (no rays traced there, or no tap to filter from).
Terms raw_terms(const PreviewPixel& pixel) { return pixel.traced ? Terms(pixel.sampled, pixel.occlusion) : Terms(0.0f, 0.0f, 0.0f, -1.0f); }

// Filters `terms_at` (raw or already filtered across) along (step_x, step_y)
// around (x, y); the frame's edge clips the taps. With `trim`, the sampled
// light's brightest tap is left out when it exceeds kOutlier times the mean of
// the others: a rare emitter sample close to its emitter (a firefly) would
// otherwise spread into a visible square.
constexpr float kOutlier = 4.0f;
template <class TermsAt>
Terms filter_along(const PreviewImage& image, int frame_width, int frame_height, int x, int y, int step_x, int step_y,
                   bool trim, TermsAt terms_at) {
  const PreviewPixel& centre = image.at(x, y);
  Terms sum(0.0f);
  float weights = 0.0f;
  glm::vec3 brightest(0.0f);
  float brightest_weight = 0.0f, brightest_luminance = -1.0f;
  int taps = 0;
  for (int k = -kFilterRadius; k <= kFilterRadius; ++k) {
    const int tx = x + k * step_x, ty = y + k * step_y;
    if (tx < 0 || ty < 0 || tx >= frame_width || ty >= frame_height) continue;
    const float weight = guide_weight(centre, image.at(tx, ty));
    if (weight <= 0.0f) continue;
    const Terms terms = terms_at(tx, ty);
    if (terms.w < 0.0f) continue;
    sum += weight * terms;
    weights += weight;
    ++taps;
    const float brightness = luminance(glm::vec3(terms));
    if (brightness > brightest_luminance) {
      brightest_luminance = brightness;
      brightest = glm::vec3(terms);
      brightest_weight = weight;
    }
  }
  if (!(weights > 0.0f)) return Terms(0.0f, 0.0f, 0.0f, -1.0f);
  Terms result = sum / weights;
  if (trim && taps >= 3) {
    const float rest_weights = weights - brightest_weight;
    const glm::vec3 rest = glm::vec3(sum) - brightest_weight * brightest;
    if (rest_weights > 0.0f && brightest_luminance > kOutlier * luminance(rest) / rest_weights + 1e-6f)
      result = Terms(rest / rest_weights, result.w);
  }
  return result;
}

Terms filter_across(const PreviewImage& image, int width, int height, int x, int y) {
  return filter_along(image, width, height, x, y, 1, 0, true, [&](int tx, int ty) { return raw_terms(image.at(tx, ty)); });
}

// The pixel's colour from its raw sums and its principal group's filtered terms.
glm::vec4 compose(const PreviewPixel& pixel, const Terms& filtered) {
  glm::vec3 radiance = pixel.fixed;
  // Missing terms (a principal group with no traced neighbour on its surface): unoccluded, no sampled light.
  if (pixel.members > 0)
    radiance += static_cast<float>(pixel.members) *
                (filtered.w < 0.0f ? pixel.ambient
                                   : pixel.ambient * filtered.w + (pixel.filter_light ? pixel.reflectance * glm::vec3(filtered) : glm::vec3(0.0f)));
  const float n = pixel.count > 0 ? static_cast<float>(pixel.count) : 1.0f;
  return {radiance / n, static_cast<float>(pixel.covered) / n};
}

// Raw pixels of every block that meets [x_begin, x_end) x [y_begin, y_end) (clipped to the frame).
PreviewImage shade_region(const PixelKernel& kernel, int x_begin, int y_begin, int x_end, int y_end, PreviewCounts& counts) {
  const FrameCamera& camera = kernel.camera();
  PreviewImage image;
  image.x0 = std::max(0, x_begin) / kBlockSize * kBlockSize;
  image.y0 = std::max(0, y_begin) / kBlockSize * kBlockSize;
  const int x1 = std::min(camera.width, (std::min(camera.width, x_end) + kBlockSize - 1) / kBlockSize * kBlockSize);
  const int y1 = std::min(camera.height, (std::min(camera.height, y_end) + kBlockSize - 1) / kBlockSize * kBlockSize);
  image.width = x1 - image.x0;
  image.height = y1 - image.y0;
  image.pixels.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), PreviewPixel{});
  for (int by = image.y0; by < y1; by += kBlockSize)
    for (int bx = image.x0; bx < x1; bx += kBlockSize) shade_block(kernel, bx, by, image, counts);
  return image;
}

}  // namespace

PreviewCounts render_preview(const PixelKernel& kernel, FrameBuffer& buffer) {
  const FrameCamera& camera = kernel.camera();
  const int width = camera.width, height = camera.height;
  // Reused between frames (about 100 bytes a pixel): allocating them anew costs page faults every frame.
  // (Named through references: a lambda running on a worker thread would see that thread's own thread_local.)
  thread_local PreviewImage image_storage;
  thread_local std::vector<Terms> across_storage;
  PreviewImage& image = image_storage;
  std::vector<Terms>& across = across_storage;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));  // each block resets its pixels
  constexpr int kTile = 16;
  const int tiles_x = (width + kTile - 1) / kTile, tiles_y = (height + kTile - 1) / kTile;
  std::vector<PreviewCounts> tile_counts(static_cast<std::size_t>(tiles_x * tiles_y));
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& range) {
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      const int tx = (tile % tiles_x) * kTile, ty = (tile / tiles_x) * kTile;
      for (int by = ty; by < std::min(ty + kTile, height); by += kBlockSize)
        for (int bx = tx; bx < std::min(tx + kTile, width); bx += kBlockSize)
          shade_block(kernel, bx, by, image, tile_counts[static_cast<std::size_t>(tile)]);
    }
  });
  across.resize(image.pixels.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, height, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < width; ++x)
        if (image.at(x, y).members > 0)
          across[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
              filter_across(image, width, height, x, y);
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, height, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < width; ++x) {
        const PreviewPixel& pixel = image.at(x, y);
        Terms filtered(0.0f);
        if (pixel.members > 0)
          filtered = filter_along(image, width, height, x, y, 0, 1, false, [&](int tx, int ty) {
            return across[static_cast<std::size_t>(ty) * static_cast<std::size_t>(width) + static_cast<std::size_t>(tx)];
          });
        const glm::vec4 rgba = compose(pixel, filtered);
        const std::size_t index = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
        for (int c = 0; c < 4; ++c) buffer.rgba[index + static_cast<std::size_t>(c)] = rgba[c];
      }
  });
  PreviewCounts counts;
  for (const PreviewCounts& tile : tile_counts) {
    counts.rays += tile.rays;
    counts.nonfinite += tile.nonfinite;
  }
  return counts;
}

glm::vec4 render_preview_pixel(const PixelKernel& kernel, int x, int y) {
  const FrameCamera& camera = kernel.camera();
  PreviewCounts counts;
  const PreviewImage image = shade_region(kernel, x - kFilterRadius, y - kFilterRadius, x + kFilterRadius + 1,
                                          y + kFilterRadius + 1, counts);
  const PreviewPixel& pixel = image.at(x, y);
  Terms filtered(0.0f);
  if (pixel.members > 0)
    filtered = filter_along(image, camera.width, camera.height, x, y, 0, 1, false, [&](int tx, int ty) {
      return filter_across(image, camera.width, camera.height, tx, ty);
    });
  return compose(pixel, filtered);
}

}  // namespace camanim::render
