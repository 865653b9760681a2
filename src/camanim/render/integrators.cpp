#include "camanim/render/integrators.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "camanim/render/bsdf.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/render/surface.hpp"

namespace camanim::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();


GltfBsdf bsdf_of(const SurfacePoint& surface, const Frame& frame) {
  GltfBsdf bsdf{surface.base_color, surface.metallic, surface.roughness, surface.clearcoat, surface.clearcoat_roughness};
  // Exactly +Z when the coat follows the shading normal (no normal map on either).
  if (surface.clearcoat > 0.0f && surface.coat_normal != surface.shading_normal)
    bsdf.coat_normal = frame.to_local(surface.coat_normal);
  return bsdf;
}

// Shadow-ray test towards a light sample; true when nothing blocks it.
bool visible(const RenderScene& scene, const glm::vec3& origin, const LightSample& light, float time, std::uint64_t& rays) {
  ++rays;
  const float tfar = std::isinf(light.distance) ? kInfinity : light.distance * (1.0f - 1e-4f);
  return !scene.tracer().occluded(origin, light.direction, 0.0f, tfar, time);
}

// The punctual lights sampled apart from sample_light(), each weighed by its
// unshadowed contribution f * L at this vertex (uniformly past kMaxLights).
class ApartLights {
 public:
  static constexpr std::size_t kMaxLights = 64;

  ApartLights(const RenderScene& scene, const SurfacePoint& surface, const ShadingBsdf& bsdf, const Frame& frame)
      : scene_(scene), lights_(scene.lights().sampled_apart()) {
    if (lights_.size() > kMaxLights) return;  // many lights: chosen uniformly, weights never computed
    for (std::size_t i = 0; i < lights_.size(); ++i) {
      samples_[i] = scene.lights().sample_punctual(lights_[i], surface.position);
      unshadowed_[i] = glm::vec3(0.0f);
      unshadowed_specular_[i] = glm::vec3(0.0f);
      if (glm::dot(samples_[i].direction, surface.geometric_normal) > 0.0f) {
        const ShadingBsdf::Evaluation f = bsdf.evaluate(frame.to_local(samples_[i].direction));
        unshadowed_[i] = f.f_cos * samples_[i].contribution;
        unshadowed_specular_[i] = (f.f_cos - f.diffuse_f_cos) * samples_[i].contribution;
      }
      total_ += luminance(glm::max(unshadowed_[i], glm::vec3(0.0f)));
    }
  }
  bool uniform() const { return lights_.size() > kMaxLights; }
  // Sum of the luminance weights (0 when nothing lights the point; unknown when uniform()).
  float total() const { return total_; }

  // One light in proportion to its weight, with one shadow ray; divided by its
  // probability. `specular` receives the GGX lobes' part of the result.
  glm::vec3 sample(const SurfacePoint& surface, const ShadingBsdf& bsdf, const Frame& frame, const glm::vec3& origin,
                   float u, std::uint64_t& rays, glm::vec3& specular) const {
    specular = glm::vec3(0.0f);
    if (uniform()) {
      const auto index = std::min(lights_.size() - 1, static_cast<std::size_t>(u * static_cast<float>(lights_.size())));
      const LightSample sample = scene_.lights().sample_punctual(lights_[index], surface.position);
      if (glm::dot(sample.direction, surface.geometric_normal) <= 0.0f) return glm::vec3(0.0f);
      const ShadingBsdf::Evaluation evaluation = bsdf.evaluate(frame.to_local(sample.direction));
      const glm::vec3 f = evaluation.f_cos;
      if (max_component(f * sample.contribution) <= 0.0f || !visible(scene_, origin, sample, surface.time, rays)) return glm::vec3(0.0f);
      const float count = static_cast<float>(lights_.size());
      specular = (f - evaluation.diffuse_f_cos) * sample.contribution * count;
      return f * sample.contribution * count;
    }
    if (!(total_ > 0.0f)) return glm::vec3(0.0f);
    float target = u * total_;
    for (std::size_t i = 0; i < lights_.size(); ++i) {
      const float weight = luminance(glm::max(unshadowed_[i], glm::vec3(0.0f)));
      if (weight <= 0.0f) continue;
      if (target < weight || i + 1 == lights_.size()) {
        if (!visible(scene_, origin, samples_[i], surface.time, rays)) return glm::vec3(0.0f);
        specular = unshadowed_specular_[i] * (total_ / weight);
        return unshadowed_[i] * (total_ / weight);
      }
      target -= weight;
    }
    return glm::vec3(0.0f);
  }

 private:
  const RenderScene& scene_;
  const std::vector<PunctualLight>& lights_;
  std::array<glm::vec3, kMaxLights> unshadowed_;
  std::array<glm::vec3, kMaxLights> unshadowed_specular_;
  std::array<LightSample, kMaxLights> samples_;
  float total_ = 0.0f;
};

// One emissive triangle or tree light from sample_light(), its choice already
// scaled by `share` (the probability of sampling the tree at all), with MIS
// against BSDF sampling and one shadow ray.
glm::vec3 one_tree_light(const RenderScene& scene, const SurfacePoint& surface, const ShadingBsdf& bsdf, const Frame& frame,
                         const glm::vec3& origin, float share, float u_select, glm::vec2 u_point, std::uint64_t& rays,
                         glm::vec3& specular) {
  specular = glm::vec3(0.0f);
  const LightSample sample = scene.lights().sample_light(surface.position, surface.geometric_normal, u_select, u_point);
  if (!(sample.pdf > 0.0f || sample.delta) || glm::dot(sample.direction, surface.geometric_normal) <= 0.0f)
    return glm::vec3(0.0f);
  const ShadingBsdf::Evaluation f = bsdf.evaluate(frame.to_local(sample.direction));
  const float weight = sample.delta ? 1.0f : power_heuristic(share * sample.pdf, f.pdf);
  if (max_component(f.f_cos * sample.contribution) <= 0.0f || !visible(scene, origin, sample, surface.time, rays)) return glm::vec3(0.0f);
  specular = (f.f_cos - f.diffuse_f_cos) * sample.contribution * (weight / share);
  return f.f_cos * sample.contribution * (weight / share);
}

// The smallest probability either side of the tree-or-apart choice keeps when
// both can light the point: the tree's estimate is a bound, not the truth.
constexpr float kLeastShare = 0.1f;

struct DirectLight {
  glm::vec3 apart{0.0f};  // from the lights kept apart, divided by all probabilities
  glm::vec3 tree{0.0f};   // from sample_light(), likewise
  glm::vec3 apart_specular{0.0f}, tree_specular{0.0f};  // the GGX lobes' parts of the two
  float tree_share = 1.0f;  // probability the tree was sampled at all, for the MIS of emitters hit later
};

// Next-event estimation at one vertex. Without the light tree: one punctual
// light by its exact contribution and one emissive triangle by power, two
// shadow rays. With it: one choice, one shadow ray, between the lights kept
// apart (exact contributions) and the tree, weighed by its estimate times the
// BSDF's value towards the normal (a stand-in for the unknown directions).
DirectLight direct_light(const RenderScene& scene, const SurfacePoint& surface, const ShadingBsdf& bsdf, const Frame& frame,
                         const glm::vec3& origin, SampleStream& rng, std::uint64_t& rays) {
  const LightSet& lights = scene.lights();
  // Built only when some light is kept apart: its tables (kMaxLights samples) cost
  // more to initialise than the rest of a vertex's direct light in most scenes.
  std::optional<ApartLights> apart;
  if (!lights.sampled_apart().empty()) apart.emplace(scene, surface, bsdf, frame);
  const float u_light = rng.get_1d(Slot::light_select);
  DirectLight result;
  if (!lights.uses_tree()) {
    if (apart) result.apart = apart->sample(surface, bsdf, frame, origin, u_light, rays, result.apart_specular);
    if (lights.has_sampled_lights()) {
      const float u_select = rng.get_1d(Slot::emitter_select);
      result.tree = one_tree_light(scene, surface, bsdf, frame, origin, 1.0f, u_select, rng.get_2d(Slot::emitter_point), rays,
                                   result.tree_specular);
    }
    return result;
  }
  const bool apart_lights = apart && (apart->uniform() || apart->total() > 0.0f);
  if (!lights.has_sampled_lights()) {
    result.tree_share = 0.0f;
  } else if (apart_lights) {  // the estimate is needed only to weigh the tree against other lights
    const float f_normal = luminance(bsdf.evaluate(glm::vec3(0.0f, 0.0f, 1.0f)).f_cos);
    const float tree_weight = lights.tree().estimate(surface.position, surface.geometric_normal) * std::max(f_normal, 1e-3f);
    const float share = apart->uniform() ? 0.5f : tree_weight / (tree_weight + apart->total());
    result.tree_share = tree_weight > 0.0f ? std::clamp(share, kLeastShare, 1.0f - kLeastShare) : 0.0f;
  }
  if (u_light < result.tree_share) {
    const float u_select = rng.get_1d(Slot::emitter_select);
    result.tree = one_tree_light(scene, surface, bsdf, frame, origin, result.tree_share, u_select,
                                 rng.get_2d(Slot::emitter_point), rays, result.tree_specular);
  } else if (apart) {
    const float apart_share = 1.0f - result.tree_share;
    const float u = std::min((u_light - result.tree_share) / apart_share, 0x1.fffffep-1f);
    result.apart = apart->sample(surface, bsdf, frame, origin, u, rays, result.apart_specular) / apart_share;
    result.apart_specular /= apart_share;
  }
  return result;
}

// The camera ray's first surface, or nullopt when it escapes.
std::optional<SurfacePoint> first_surface(const RenderScene& scene, const CameraRay& ray, const CameraFootprint& footprint,
                                          std::uint64_t& rays) {
  TraceHit hit;
  ++rays;
  if (!scene.tracer().intersect(ray.origin, ray.direction, 0.0f, kInfinity, hit, ray.time)) return std::nullopt;
  return resolve_surface(scene.geometry(), hit, ray.direction, footprint.get());
}

}  // namespace

float occlusion_reach(const RenderScene& scene, const RenderSettings& settings) {
  return settings.ao_distance > 0.0f ? settings.ao_distance : 0.1f * scene.diagonal();
}

glm::vec3 offset_origin(const glm::vec3& point, const glm::vec3& normal) {
  const float magnitude = std::max({1.0f, std::abs(point.x), std::abs(point.y), std::abs(point.z)});
  return point + normal * (2e-4f * magnitude);
}

RadianceResult radiance_path(const RenderScene& scene, const RenderSettings& settings, const CameraRay& camera_ray,
                             const CameraFootprint& camera_footprint, SampleStream& rng, std::uint64_t& rays) {
  RadianceResult result;
  RayFootprint footprint;  // the camera ray's once it hits, then each bounce's
  glm::vec3 throughput(1.0f);
  glm::vec3 origin = camera_ray.origin;
  glm::vec3 direction = camera_ray.direction;
  float previous_bsdf_pdf = 0.0f;
  glm::vec3 previous_point = origin;
  glm::vec3 previous_normal(0.0f);
  float previous_tree_share = 1.0f;  // probability that next-event estimation sampled the tree there
  const LightSet& lights = scene.lights();
  const Environment& environment = scene.environment();
  glm::vec3 previous_sky_normal(0.0f);  // the shading normal of cosine-weighted sky sampling there, or 0
  // The density with which next-event estimation at the previous vertex sampled `to` towards the environment.
  const auto previous_sky_pdf = [&](const glm::vec3& to) {
    if (environment.needs_light_sampling()) return environment.pdf(to);
    return std::max(0.0f, glm::dot(previous_sky_normal, to)) * kInvPi;
  };
  const bool split = settings.aov_specular;
  // Per channel, the GGX lobes' share of the first hit's BSDF in the sampled
  // direction: the part of everything gathered past the first hit that is specular.
  glm::vec3 specular_share(0.0f);

  // Clamps indirect contributions when asked, like Cycles' "clamp indirect";
  // `specular` is the contribution's specular part, clamped by the same factor.
  const auto add_split = [&](const glm::vec3& contribution, int bounce, const glm::vec3& specular) {
    glm::vec3 value = contribution;
    float scale = 1.0f;
    if (bounce > 0 && settings.clamp_indirect > 0.0f) {
      const float peak = max_component(value);
      if (peak > settings.clamp_indirect) {
        scale = settings.clamp_indirect / peak;
        value *= scale;
      }
    }
    result.radiance += value;
    if (split) result.specular += specular * scale;
  };
  const auto add = [&](const glm::vec3& contribution, int bounce) {
    add_split(contribution, bounce, bounce > 0 ? contribution * specular_share : glm::vec3(0.0f));
  };

  for (int bounce = 0;; ++bounce) {
    TraceHit hit;
    ++rays;
    // Every ray of the path at the camera sample's time, so that animated objects stay put along it.
    if (!scene.tracer().intersect(origin, direction, 0.0f, kInfinity, hit, camera_ray.time)) {
      const glm::vec3 sky = environment.radiance(direction);
      const float weight = bounce == 0 ? 1.0f : power_heuristic(previous_bsdf_pdf, previous_sky_pdf(direction));
      add(throughput * sky * weight, bounce);
      break;
    }
    if (bounce == 0) {
      result.hit = true;
      footprint = camera_footprint.get();
    }
    const SurfacePoint surface = resolve_surface(scene.geometry(), hit, direction, footprint);

    if (max_component(surface.emission) > 0.0f) {
      float weight = 1.0f;
      if (bounce > 0) {
        const float light_pdf = previous_tree_share * lights.emissive_pdf(hit.target, hit.triangle, previous_point, previous_normal,
                                                                          surface.position, surface.geometric_normal);
        weight = power_heuristic(previous_bsdf_pdf, light_pdf);
      }
      add(throughput * surface.emission * weight, bounce);
    }
    if (bounce >= settings.max_bounces) break;

    const Frame frame = Frame::from_normal(surface.shading_normal);
    const ShadingBsdf bsdf(bsdf_of(surface, frame), frame.to_local(-direction));
    const glm::vec3 point = offset_origin(surface.position, surface.geometric_normal);

    const DirectLight direct = direct_light(scene, surface, bsdf, frame, point, rng, rays);
    if (bounce == 0) {  // the first hit: split by the lobes' values towards the lights
      add_split(direct.apart, 0, direct.apart_specular);
      add_split(direct.tree, 0, direct.tree_specular);
    } else {
      add(throughput * direct.apart, bounce);  // added apart: clamping is per light sample
      add(throughput * direct.tree, bounce);
    }

    // Next-event estimation of the environment: a map by its importance; a smooth one
    // (constant, analytic sky) by cosine-weighted directions about the shading normal,
    // where the BSDF has a diffuse lobe for them to match (glossy lobes find it by BSDF sampling).
    Environment::Sample sky;
    const bool sky_by_cosine = !environment.needs_light_sampling() && bsdf.diffuse_probability() > 0.0f;
    if (environment.needs_light_sampling()) {
      sky = environment.sample(rng.get_2d(Slot::environment_point));
    } else if (sky_by_cosine) {
      const glm::vec3 local = sample_cosine_hemisphere(rng.get_2d(Slot::environment_point));
      sky.direction = frame.to_world(local);
      sky.pdf = local.z * kInvPi;
      sky.radiance = environment.radiance(sky.direction);
    }
    if (sky.pdf > 0.0f && glm::dot(sky.direction, surface.geometric_normal) > 0.0f) {
      const ShadingBsdf::Evaluation f = bsdf.evaluate(frame.to_local(sky.direction));
      if (max_component(f.f_cos) > 0.0f && max_component(sky.radiance) > 0.0f) {
        ++rays;
        if (!scene.tracer().occluded(point, sky.direction, 0.0f, kInfinity, surface.time)) {
          const float weight = power_heuristic(sky.pdf, f.pdf);
          const glm::vec3 value = throughput * f.f_cos * sky.radiance / sky.pdf * weight;
          if (bounce == 0) add_split(value, 0, (f.f_cos - f.diffuse_f_cos) * sky.radiance / sky.pdf * weight);
          else add(value, bounce);
        }
      }
    }

    const GltfBsdf::Sample scattered = bsdf.sample(rng.get_2d(Slot::bsdf_direction));
    if (!(scattered.pdf > 0.0f)) break;
    const glm::vec3 next_direction = frame.to_world(scattered.wi);
    if (glm::dot(next_direction, surface.geometric_normal) <= 0.0f) break;  // below the true surface
    if (split && bounce == 0) {
      const ShadingBsdf::Evaluation f = bsdf.evaluate(scattered.wi);
      for (int c = 0; c < 3; ++c)
        specular_share[c] = f.f_cos[c] > 0.0f ? std::clamp(1.0f - f.diffuse_f_cos[c] / f.f_cos[c], 0.0f, 1.0f) : 0.0f;
    }
    throughput *= scattered.weight;
    previous_bsdf_pdf = scattered.pdf;
    previous_point = surface.position;
    previous_normal = surface.geometric_normal;
    previous_tree_share = direct.tree_share;
    previous_sky_normal = sky_by_cosine ? surface.shading_normal : glm::vec3(0.0f);

    if (bounce >= 2) {  // Russian roulette, keeping the estimate unbiased
      const float survive = std::min(0.95f, max_component(throughput));
      if (rng.get_1d(Slot::roulette) >= survive) break;
      throughput /= survive;
    }
    rng.next_bounce();
    origin = point;
    direction = glm::normalize(next_direction);
    footprint = continue_footprint(footprint, hit.t, direction);
  }
  return result;
}

RadianceResult radiance_ao(const RenderScene& scene, const RenderSettings& settings, const CameraRay& ray,
                           const CameraFootprint& footprint, SampleStream& rng, std::uint64_t& rays) {
  RadianceResult result;
  const std::optional<SurfacePoint> found = first_surface(scene, ray, footprint, rays);
  if (!found) {
    result.radiance = glm::vec3(1.0f);
    return result;
  }
  result.hit = true;
  const SurfacePoint& surface = *found;
  const Frame frame = Frame::from_normal(surface.shading_normal);
  const glm::vec3 point = offset_origin(surface.position, surface.geometric_normal);
  const float reach = occlusion_reach(scene, settings);
  const glm::vec3 direction = frame.to_world(sample_cosine_hemisphere(rng.get_2d(Slot::occlusion)));
  float visibility = 0.0f;
  if (glm::dot(direction, surface.geometric_normal) > 0.0f) {
    ++rays;
    visibility = scene.tracer().occluded(point, direction, 0.0f, reach, surface.time) ? 0.0f : 1.0f;
  }
  result.radiance = glm::vec3(visibility);
  return result;
}

}  // namespace camanim::render
