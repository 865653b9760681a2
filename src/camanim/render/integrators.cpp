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


GltfBsdf bsdf_of(const SurfacePoint& surface) {
  return {surface.base_color, surface.metallic, surface.roughness};
}

// Shadow-ray test towards a light sample; true when nothing blocks it.
bool visible(const RenderScene& scene, const glm::vec3& origin, const LightSample& light, std::uint64_t& rays) {
  ++rays;
  const float tfar = std::isinf(light.distance) ? kInfinity : light.distance * (1.0f - 1e-4f);
  return !scene.tracer().occluded(origin, light.direction, 0.0f, tfar);
}

// One of the punctual lights the light tree leaves out, chosen in proportion to
// its unshadowed contribution, so a path pays for one shadow ray (unbiased).
glm::vec3 one_punctual_light(const RenderScene& scene, const SurfacePoint& surface, const ShadingBsdf& bsdf,
                             const Frame& frame, const glm::vec3& origin, float u, std::uint64_t& rays) {
  const auto& lights = scene.lights().sampled_apart();
  constexpr std::size_t kMaxLights = 64;
  if (lights.size() > kMaxLights) {
    // Many lights: pick uniformly instead of weighing them all.
    const auto index = std::min(lights.size() - 1, static_cast<std::size_t>(u * static_cast<float>(lights.size())));
    const LightSample sample = scene.lights().sample_punctual(lights[index], surface.position);
    if (glm::dot(sample.direction, surface.geometric_normal) <= 0.0f) return glm::vec3(0.0f);
    const glm::vec3 f = bsdf.evaluate(frame.to_local(sample.direction)).f_cos;
    if (max_component(f * sample.contribution) <= 0.0f || !visible(scene, origin, sample, rays)) return glm::vec3(0.0f);
    return f * sample.contribution * static_cast<float>(lights.size());
  }
  std::array<glm::vec3, kMaxLights> unshadowed;
  std::array<LightSample, kMaxLights> samples;
  float total = 0.0f;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    samples[i] = scene.lights().sample_punctual(lights[i], surface.position);
    unshadowed[i] = glm::vec3(0.0f);
    if (glm::dot(samples[i].direction, surface.geometric_normal) > 0.0f)
      unshadowed[i] = bsdf.evaluate(frame.to_local(samples[i].direction)).f_cos * samples[i].contribution;
    total += luminance(glm::max(unshadowed[i], glm::vec3(0.0f)));
  }
  if (!(total > 0.0f)) return glm::vec3(0.0f);
  float target = u * total;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const float weight = luminance(glm::max(unshadowed[i], glm::vec3(0.0f)));
    if (weight <= 0.0f) continue;
    if (target < weight || i + 1 == lights.size()) {
      if (!visible(scene, origin, samples[i], rays)) return glm::vec3(0.0f);
      return unshadowed[i] * (total / weight);
    }
    target -= weight;
  }
  return glm::vec3(0.0f);
}

// The camera ray's first surface, or nullopt when it escapes.
std::optional<SurfacePoint> first_surface(const RenderScene& scene, const CameraRay& ray, const RayFootprint& footprint,
                                          std::uint64_t& rays) {
  TraceHit hit;
  ++rays;
  if (!scene.tracer().intersect(ray.origin, ray.direction, 0.0f, kInfinity, hit)) return std::nullopt;
  return resolve_surface(scene.geometry(), hit, ray.direction, footprint);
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
                             const RayFootprint& camera_footprint, SampleStream& rng, std::uint64_t& rays) {
  RadianceResult result;
  RayFootprint footprint = camera_footprint;
  glm::vec3 throughput(1.0f);
  glm::vec3 origin = camera_ray.origin;
  glm::vec3 direction = camera_ray.direction;
  float previous_bsdf_pdf = 0.0f;
  glm::vec3 previous_point = origin;
  glm::vec3 previous_normal(0.0f);
  const LightSet& lights = scene.lights();
  const Environment& environment = scene.environment();

  // Clamps indirect contributions when asked, like Cycles' "clamp indirect".
  const auto add = [&](const glm::vec3& contribution, int bounce) {
    glm::vec3 value = contribution;
    if (bounce > 0 && settings.clamp_indirect > 0.0f) {
      const float peak = max_component(value);
      if (peak > settings.clamp_indirect) value *= settings.clamp_indirect / peak;
    }
    result.radiance += value;
  };

  for (int bounce = 0;; ++bounce) {
    TraceHit hit;
    ++rays;
    if (!scene.tracer().intersect(origin, direction, 0.0f, kInfinity, hit)) {
      const glm::vec3 sky = environment.radiance(direction);
      const float weight = bounce == 0 || !environment.needs_light_sampling()
                               ? 1.0f
                               : power_heuristic(previous_bsdf_pdf, environment.pdf(direction));
      add(throughput * sky * weight, bounce);
      break;
    }
    if (bounce == 0) result.hit = true;
    const SurfacePoint surface = resolve_surface(scene.geometry(), hit, direction, footprint);

    if (max_component(surface.emission) > 0.0f) {
      float weight = 1.0f;
      if (bounce > 0) {
        const float light_pdf = lights.emissive_pdf(hit.target, hit.triangle, previous_point, previous_normal,
                                                    surface.position, surface.geometric_normal);
        weight = power_heuristic(previous_bsdf_pdf, light_pdf);
      }
      add(throughput * surface.emission * weight, bounce);
    }
    if (bounce >= settings.max_bounces) break;

    const Frame frame = Frame::from_normal(surface.shading_normal);
    const ShadingBsdf bsdf(bsdf_of(surface), frame.to_local(-direction));
    const glm::vec3 point = offset_origin(surface.position, surface.geometric_normal);

    add(throughput * one_punctual_light(scene, surface, bsdf, frame, point, rng.get_1d(Slot::light_select), rays), bounce);

    if (lights.has_sampled_lights()) {
      const float u_select = rng.get_1d(Slot::emitter_select);
      const LightSample sample =
          lights.sample_light(surface.position, surface.geometric_normal, u_select, rng.get_2d(Slot::emitter_point));
      if ((sample.pdf > 0.0f || sample.delta) && glm::dot(sample.direction, surface.geometric_normal) > 0.0f) {
        const ShadingBsdf::Evaluation f = bsdf.evaluate(frame.to_local(sample.direction));
        const float weight = sample.delta ? 1.0f : power_heuristic(sample.pdf, f.pdf);
        if (max_component(f.f_cos * sample.contribution) > 0.0f && visible(scene, point, sample, rays))
          add(throughput * f.f_cos * sample.contribution * weight, bounce);
      }
    }

    const Environment::Sample sky = environment.needs_light_sampling() ? environment.sample(rng.get_2d(Slot::environment_point))
                                                                        : Environment::Sample{};
    if (sky.pdf > 0.0f && glm::dot(sky.direction, surface.geometric_normal) > 0.0f) {
      const ShadingBsdf::Evaluation f = bsdf.evaluate(frame.to_local(sky.direction));
      if (max_component(f.f_cos) > 0.0f && max_component(sky.radiance) > 0.0f) {
        ++rays;
        if (!scene.tracer().occluded(point, sky.direction, 0.0f, kInfinity))
          add(throughput * f.f_cos * sky.radiance / sky.pdf * power_heuristic(sky.pdf, f.pdf), bounce);
      }
    }

    const float u_lobe = rng.get_1d(Slot::bsdf_lobe);
    const GltfBsdf::Sample scattered = bsdf.sample(u_lobe, rng.get_2d(Slot::bsdf_direction));
    if (!(scattered.pdf > 0.0f)) break;
    const glm::vec3 next_direction = frame.to_world(scattered.wi);
    if (glm::dot(next_direction, surface.geometric_normal) <= 0.0f) break;  // below the true surface
    throughput *= scattered.weight;
    previous_bsdf_pdf = scattered.pdf;
    previous_point = surface.position;
    previous_normal = surface.geometric_normal;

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
                           const RayFootprint& footprint, SampleStream& rng, std::uint64_t& rays) {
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
    visibility = scene.tracer().occluded(point, direction, 0.0f, reach) ? 0.0f : 1.0f;
  }
  result.radiance = glm::vec3(visibility);
  return result;
}

}  // namespace camanim::render
