#include "camanim/render/lights.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "camanim/render/sampling.hpp"
#include "camanim/render/surface.hpp"

namespace camanim::render {

namespace {
// Up to this many point and spot lights are weighed exactly, one by one, against
// the tree (the integrator's one_light()); more go into the tree.
constexpr std::size_t kMostExactPunctual = 16;
}  // namespace

std::uint64_t LightSet::key(const HitTarget& target, std::uint32_t triangle) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(target.instance)) << 40) ^
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(target.primitive)) << 32) ^ triangle;
}

LightSet::LightSet(const SceneGeometry& geometry, const LightingSettings& lighting) : geometry_(&geometry) {
  const Scene& scene = geometry.scene();
  punctual_ = scene.lights;
  std::vector<float> power;
  for (std::size_t i = 0; i < geometry.instances().size(); ++i) {
    const InstanceShading& instance = geometry.instances()[i];
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(instance.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const MeshPrimitive& primitive = mesh.primitives[p];
      const Material& material = geometry.material_of(primitive);
      const glm::vec3 emission = material.emissive_factor * material.emissive_strength;
      if (luminance(emission) <= 0.0f) continue;
      for (std::uint32_t t = 0; t < primitive.triangle_count(); ++t) {
        EmissiveTriangle triangle;
        const auto corner = [&](int k) {
          const glm::vec3 object = primitive.positions[primitive.indices[3 * t + static_cast<std::uint32_t>(k)]];
          return glm::vec3(instance.world_from_object * glm::vec4(object, 1.0f));
        };
        triangle.p0 = corner(0);
        triangle.p1 = corner(1);
        triangle.p2 = corner(2);
        const glm::vec3 object_normal = glm::cross(primitive.positions[primitive.indices[3 * t + 1]] - primitive.positions[primitive.indices[3 * t]],
                                                   primitive.positions[primitive.indices[3 * t + 2]] - primitive.positions[primitive.indices[3 * t]]);
        const glm::vec3 world_normal = instance.normal_from_object * object_normal;
        triangle.area = 0.5f * glm::length(glm::cross(triangle.p1 - triangle.p0, triangle.p2 - triangle.p0));
        if (!(triangle.area > 0.0f) || glm::length(world_normal) <= 0.0f) continue;
        triangle.normal = glm::normalize(world_normal);
        triangle.emission = emission;
        triangle.double_sided = material.double_sided;
        triangle.target = {static_cast<int>(i), static_cast<int>(p)};
        triangle.triangle = t;
        emissive_index_[key({static_cast<int>(i), static_cast<int>(p)}, t)] = static_cast<std::uint32_t>(emissive_.size());
        emissive_.push_back(triangle);
        power.push_back(triangle.area * luminance(emission) * (triangle.double_sided ? 2.0f : 1.0f));
      }
    }
  }
  emissive_cdf_.assign(power.size() + 1, 0.0f);
  double total = 0.0;
  for (std::size_t i = 0; i < power.size(); ++i) {
    total += power[i];
    emissive_cdf_[i + 1] = static_cast<float>(total);
  }
  for (float& value : emissive_cdf_) value = total > 0.0 ? static_cast<float>(value / total) : 0.0f;
  if (!emissive_cdf_.empty()) emissive_cdf_.back() = 1.0f;
  // Emitters: the runs of triangles of one (instance, primitive), contiguous above.
  for (std::uint32_t begin = 0; begin < emissive_.size();) {
    std::uint32_t end = begin + 1;
    while (end < emissive_.size() && emissive_[end].target.instance == emissive_[begin].target.instance &&
           emissive_[end].target.primitive == emissive_[begin].target.primitive)
      ++end;
    glm::vec3 lower(std::numeric_limits<float>::infinity()), upper(-std::numeric_limits<float>::infinity());
    for (std::uint32_t t = begin; t < end; ++t)
      for (const glm::vec3& p : {emissive_[t].p0, emissive_[t].p1, emissive_[t].p2}) {
        lower = glm::min(lower, p);
        upper = glm::max(upper, p);
      }
    Emitter emitter;
    emitter.lower = lower;
    emitter.upper = upper;
    emitter.radius2 = 0.25f * glm::dot(upper - lower, upper - lower);
    emitter.power = emissive_cdf_[end] - emissive_cdf_[begin];
    emitter.begin = begin;
    emitter.end = end;
    emitters_.push_back(emitter);
    begin = end;
  }

  const bool has_own_lights = !punctual_.empty() || !emissive_.empty();
  if (!has_own_lights && lighting.default_sun) {
    PunctualLight sun;
    sun.name = "camanim default sun";
    sun.type = LightType::directional;
    sun.color = glm::vec3(1.0f, 0.96f, 0.9f);
    sun.intensity = lighting.sun_illuminance;
    sun.direction = glm::normalize(glm::dvec3(lighting.sun_direction));
    punctual_.push_back(sun);
  }
  use_tree_ = lighting.light_tree;
  if (use_tree_) {
    build_tree();
  } else {
    apart_ = punctual_;
  }
}

void LightSet::build_tree() {
  std::vector<LightBounds> bounds;
  bounds.reserve(emissive_.size() + punctual_.size());
  for (const EmissiveTriangle& triangle : emissive_) {
    LightBounds light;
    light.lower = glm::min(triangle.p0, glm::min(triangle.p1, triangle.p2));
    light.upper = glm::max(triangle.p0, glm::max(triangle.p1, triangle.p2));
    light.axis = triangle.normal;
    light.cos_theta_o = 1.0f;  // a diffuse emitter: cosine lobe about its normal
    light.cos_theta_e = 0.0f;
    light.intensity = luminance(triangle.emission) * triangle.area;
    light.two_sided = triangle.double_sided;
    bounds.push_back(light);
  }
  // A handful of point and spot lights stay apart, where the integrator weighs each
  // by its exact unshadowed contribution (BSDF included) in the same one-sample
  // choice as the tree: on the colonnade, whose 8 point lights carry about a third
  // of the light, that beat the tree's bounds. Many go into the tree.
  const auto local = std::count_if(punctual_.begin(), punctual_.end(),
                                   [](const PunctualLight& light) { return light.type != LightType::directional; });
  const bool punctual_in_tree = static_cast<std::size_t>(local) > kMostExactPunctual;
  for (std::uint32_t i = 0; i < punctual_.size(); ++i) {
    const PunctualLight& punctual = punctual_[i];
    if (!punctual_in_tree || punctual.type == LightType::directional) {
      apart_.push_back(punctual);
      continue;
    }
    LightBounds light;
    light.lower = light.upper = glm::vec3(punctual.position);
    light.intensity = luminance(punctual.color) * punctual.intensity;
    if (punctual.type == LightType::spot) {
      // Full intensity inside the inner cone, fading to zero at the outer one.
      light.axis = glm::normalize(glm::vec3(punctual.direction));
      light.cos_theta_o = std::cos(punctual.inner_cone_angle);
      light.cos_theta_e = std::cos(std::max(0.0f, punctual.outer_cone_angle - punctual.inner_cone_angle));
    } else {
      light.cos_theta_o = -1.0f;  // every direction
      light.cos_theta_e = 0.0f;
    }
    tree_punctual_.push_back(i);
    bounds.push_back(light);
  }
  tree_ = LightTree(bounds);
}

LightSample LightSet::sample_punctual(const PunctualLight& light, const glm::vec3& point) const {
  LightSample sample;
  const glm::vec3 color = light.color * light.intensity;
  if (light.type == LightType::directional) {
    sample.direction = -glm::vec3(light.direction);
    sample.distance = std::numeric_limits<float>::infinity();
    sample.contribution = color;  // lux: irradiance on a surface facing the light
    return sample;
  }
  const glm::vec3 to_light = glm::vec3(light.position) - point;
  const float distance2 = glm::dot(to_light, to_light);
  if (!(distance2 > 0.0f)) return sample;
  const float distance = std::sqrt(distance2);
  sample.direction = to_light / distance;
  sample.distance = distance;
  float falloff = 1.0f / distance2;  // candela: inverse-square law
  if (light.range > 0.0f) {
    // glTF's recommended smooth window so that the light reaches exactly zero at its range.
    const float ratio = distance / light.range;
    const float window = std::clamp(1.0f - ratio * ratio * ratio * ratio, 0.0f, 1.0f);
    falloff *= window * window;
  }
  if (light.type == LightType::spot) {
    const float cos_outer = std::cos(light.outer_cone_angle);
    const float cos_inner = std::cos(light.inner_cone_angle);
    const float scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
    const float cd = glm::dot(glm::vec3(light.direction), -sample.direction);
    const float attenuation = std::clamp(cd * scale - cos_outer * scale, 0.0f, 1.0f);
    falloff *= attenuation * attenuation;
  }
  sample.contribution = color * falloff;
  return sample;
}

LightSample LightSet::sample_emissive(const glm::vec3& point, float u_select, glm::vec2 u_point) const {
  if (emissive_.empty()) return {};
  const auto it = std::upper_bound(emissive_cdf_.begin() + 1, emissive_cdf_.end(), u_select);
  const std::size_t index = std::min(static_cast<std::size_t>(it - emissive_cdf_.begin()) - 1, emissive_.size() - 1);
  const float pmf = emissive_cdf_[index + 1] - emissive_cdf_[index];
  if (!(pmf > 0.0f)) return {};
  return sample_on(emissive_[index], pmf, point, u_point);
}

LightSet::NearEmitters LightSet::near_emitters(const glm::vec3& lower, const glm::vec3& upper) const {
  NearEmitters near;
  if (emitters_.size() > kMaxNearEmitters) return near;
  for (std::size_t e = 0; e < emitters_.size(); ++e) {
    const Emitter& emitter = emitters_[e];
    // The gap between the boxes: a long strip close by is close, whatever its centre's distance.
    const glm::vec3 offset = glm::max(glm::max(emitter.lower - upper, lower - emitter.upper), glm::vec3(0.0f));
    near.weights[e] = emitter.power / std::max(glm::dot(offset, offset), emitter.radius2 * 1e-2f + 1e-8f);
    near.total += near.weights[e];
  }
  return near;
}

LightSample LightSet::sample_emissive_near(const NearEmitters& near, const glm::vec3& point, float u_select, glm::vec2 u_point) const {
  if (emitters_.size() > kMaxNearEmitters) return sample_emissive(point, u_select, u_point);
  const std::array<float, kMaxNearEmitters>& weights = near.weights;
  const float total = near.total;
  if (!(total > 0.0f)) return {};
  float target = u_select * total;
  std::size_t chosen = 0;
  while (chosen + 1 < emitters_.size() && target >= weights[chosen]) target -= weights[chosen++];
  const Emitter& emitter = emitters_[chosen];
  if (!(weights[chosen] > 0.0f)) return {};
  // The rest of u_select picks the triangle within the emitter by power.
  const float u_triangle = std::clamp(target / weights[chosen], 0.0f, 1.0f);
  const float low = emissive_cdf_[emitter.begin], high = emissive_cdf_[emitter.end];
  const auto first = emissive_cdf_.begin() + emitter.begin + 1, last = emissive_cdf_.begin() + emitter.end + 1;
  const auto it = std::upper_bound(first, last, low + u_triangle * (high - low));
  const std::size_t index = std::min(static_cast<std::size_t>(it - emissive_cdf_.begin()) - 1, static_cast<std::size_t>(emitter.end - 1));
  const float pmf = weights[chosen] / total * (emissive_cdf_[index + 1] - emissive_cdf_[index]) / (high - low);
  if (!(pmf > 0.0f)) return {};
  return sample_on(emissive_[index], pmf, point, u_point);
}

LightSample LightSet::sample_light(const glm::vec3& point, const glm::vec3& normal, float u_select, glm::vec2 u_point) const {
  if (!use_tree_) return sample_emissive(point, u_select, u_point);
  const LightTree::Choice choice = tree_.sample(point, normal, u_select);
  if (!(choice.pmf > 0.0f)) return {};
  if (choice.light < emissive_.size()) return sample_on(emissive_[choice.light], choice.pmf, point, u_point);
  const PunctualLight& light = punctual_[tree_punctual_[choice.light - emissive_.size()]];
  LightSample sample = sample_punctual(light, point);
  sample.contribution /= choice.pmf;
  sample.delta = true;
  return sample;
}

LightSample LightSet::sample_on(const EmissiveTriangle& triangle, float pmf, const glm::vec3& point,
                                glm::vec2 u_point) const {
  LightSample sample;
  const glm::vec2 b = sample_triangle(u_point);
  const glm::vec3 light_point = (1.0f - b.x - b.y) * triangle.p0 + b.x * triangle.p1 + b.y * triangle.p2;
  const glm::vec3 to_light = light_point - point;
  const float distance2 = glm::dot(to_light, to_light);
  if (!(distance2 > 0.0f)) return sample;
  const float distance = std::sqrt(distance2);
  sample.direction = to_light / distance;
  sample.distance = distance;
  const float cos_light = -glm::dot(triangle.normal, sample.direction);
  if (cos_light <= 0.0f && !triangle.double_sided) return sample;
  const float abs_cos = std::abs(cos_light);
  if (abs_cos < 1e-6f) return sample;
  sample.pdf = pmf / triangle.area * distance2 / abs_cos;
  sample.contribution = emission_at(triangle, b) / sample.pdf;
  return sample;
}

glm::vec3 LightSet::emission_at(const EmissiveTriangle& triangle, glm::vec2 barycentric) const {
  const Material& material = geometry_->material(triangle.target);
  if (!material.emissive_texture.present()) return triangle.emission;
  const MeshPrimitive& primitive = geometry_->primitive(triangle.target);
  const auto uv = [&](const std::vector<glm::vec2>& uvs) {
    if (uvs.empty()) return glm::vec2(0.0f);
    const std::size_t base = static_cast<std::size_t>(triangle.triangle) * 3;
    return (1.0f - barycentric.x - barycentric.y) * uvs[primitive.indices[base]] +
           barycentric.x * uvs[primitive.indices[base + 1]] + barycentric.y * uvs[primitive.indices[base + 2]];
  };
  // Level 0: a light sample has no footprint of its own.
  const TexCoords coords{uv(primitive.texcoords0), uv(primitive.texcoords1), {}, {}};
  const glm::vec4 texel = sample_texture(geometry_->textures(), material.emissive_texture, coords, true);
  return triangle.emission * glm::vec3(texel);
}

float LightSet::emissive_pdf(const HitTarget& target, std::uint32_t triangle, const glm::vec3& point,
                             const glm::vec3& normal, const glm::vec3& light_point, const glm::vec3& light_normal) const {
  const auto it = emissive_index_.find(key(target, triangle));
  if (it == emissive_index_.end()) return 0.0f;
  const std::uint32_t index = it->second;
  const float pmf = use_tree_ ? tree_.pmf(point, normal, index) : emissive_cdf_[index + 1] - emissive_cdf_[index];
  if (!(pmf > 0.0f)) return 0.0f;
  const glm::vec3 to_light = light_point - point;
  const float distance2 = glm::dot(to_light, to_light);
  const float abs_cos = std::abs(glm::dot(light_normal, to_light)) / std::sqrt(distance2);
  if (abs_cos < 1e-6f) return 0.0f;
  return pmf / emissive_[index].area * distance2 / abs_cos;
}

}  // namespace camanim::render
