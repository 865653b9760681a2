#include "camanim/render/preview_lights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace camanim::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr float kInvPi = 0.318309886f;
// A light is strong at a group when its bound is at least this share of all the lights' bounds there.
constexpr float kStrongLight = 0.05f;

float shadow_tfar(const LightSample& sample) { return std::isinf(sample.distance) ? kInfinity : sample.distance * (1.0f - 1e-4f); }

// A cheap bound of luminance(f_cos(wi)) of the group's mean BSDF, to rank the
// lights by: Lambert for the diffuse part (its albedo scaling left out), and
// each GGX lobe with Schlick's Fresnel at wo.h and the height-correlated G2
// bounded by G1(wo): f_cos = F D G2 / (4 wo.z) <= F D G1(wo) / (4 wo.z).
// Zero exactly where f_cos is (wi or wo below the shading plane).
class LobeBound {
 public:
  LobeBound(const GltfBsdf& material, const glm::vec3& wo) : wo_(wo) {
    if (wo.z <= 0.0f) return;
    diffuse_ = luminance(material.base_color) * (1.0f - material.metallic) * kInvPi;
    f0_ = luminance(glm::mix(glm::vec3(0.04f), material.base_color, material.metallic));
    const float alpha = material.alpha();
    alpha2_ = alpha * alpha;
    specular_ = ggx_g1(wo, alpha) / (4.0f * wo.z);
    if (material.clearcoat > 0.0f) {
      coat_normal_ = material.coat_normal;
      coat_ = material.coat_weight(wo);
      const float coat_alpha = material.coat_alpha();
      coat_alpha2_ = coat_alpha * coat_alpha;
      const float cos_o = glm::dot(wo, coat_normal_);
      coat_specular_ = cos_o > 0.0f ? ggx_g1(glm::vec3(0.0f, 0.0f, cos_o), coat_alpha) / (4.0f * cos_o) : 0.0f;
    }
  }

  float operator()(const glm::vec3& wi) const {
    if (wi.z <= 0.0f || wo_.z <= 0.0f) return 0.0f;
    const glm::vec3 h = glm::normalize(wo_ + wi);
    const float grazing = 1.0f - std::clamp(glm::dot(wo_, h), 0.0f, 1.0f);
    const float tail = grazing * grazing * grazing * grazing * grazing;
    const float base = diffuse_ * wi.z + (f0_ + (1.0f - f0_) * tail) * distribution(h.z, alpha2_) * specular_;
    if (!(coat_ > 0.0f)) return base;
    return base * (1.0f - coat_) + coat_ * distribution(glm::dot(h, coat_normal_), coat_alpha2_) * coat_specular_;
  }

 private:
  // GGX's D (bsdf.hpp's ggx_distribution), inline here: it runs for every light at every group.
  static float distribution(float cos_h, float alpha2) {
    if (cos_h <= 0.0f) return 0.0f;
    const float d = cos_h * cos_h * (alpha2 - 1.0f) + 1.0f;
    return alpha2 * kInvPi / (d * d);
  }

  glm::vec3 wo_;
  float diffuse_ = 0.0f, f0_ = 0.0f, alpha2_ = 1.0f, specular_ = 0.0f;
  glm::vec3 coat_normal_{0.0f, 0.0f, 1.0f};
  float coat_ = 0.0f, coat_alpha2_ = 1.0f, coat_specular_ = 0.0f;
};

// Glossy groups of several samples: every member weighs the light with its own
// material, normal and view, so a sharp highlight stays antialiased.
glm::vec3 members_light(std::span<const MemberBsdf> member_bsdfs, const LightSample& sample) {
  glm::vec3 value(0.0f);
  for (const auto& [own_frame, own_bsdf] : member_bsdfs)
    value += glm::max(own_bsdf.evaluate(own_frame.to_local(sample.direction)).f_cos * sample.contribution, glm::vec3(0.0f));
  return value;
}

}  // namespace

void rank_punctual_lights(const LightSet& lights, PunctualScratch& scratch) {
  scratch.ranked.clear();
  for (const PunctualLight& light : lights.punctual()) {
    RankedLight ranked;
    ranked.directional = light.type == LightType::directional;
    ranked.position = glm::vec3(light.position);
    ranked.direction = -glm::vec3(light.direction);
    ranked.luminance = luminance(light.color) * light.intensity;  // a spot's cone and a range only lower it
    scratch.ranked.push_back(ranked);
  }
}

void queue_punctual_lights(const LightSet& lights, const LitGroup& group, SampleStream& own, PunctualScratch& scratch,
                           std::vector<PendingRay>& shadow) {
  const auto& punctual = lights.punctual();
  const std::vector<RankedLight>& ranked = scratch.ranked;
  std::vector<float>& bounds = scratch.bounds;
  bounds.resize(ranked.size());
  const LobeBound lobe_bound(*group.material, group.wo);
  float total = 0.0f;
  for (std::size_t j = 0; j < ranked.size(); ++j) {
    const RankedLight& light = ranked[j];
    glm::vec3 direction = light.direction;
    float falloff = 1.0f;
    if (!light.directional) {
      const glm::vec3 to_light = light.position - group.position;
      falloff = 1.0f / glm::dot(to_light, to_light);
      direction = to_light * std::sqrt(falloff);
    }
    float bound = 0.0f;
    if (glm::dot(direction, group.geometric_normal) > 0.0f && std::isfinite(falloff))
      bound = light.luminance * falloff * lobe_bound(group.frame->to_local(direction));
    bounds[j] = bound;
    total += bound;
  }
  if (!(total > 0.0f)) return;

  // Whether light j reaches the group (lights.cpp's falloff, cone and range), into `sample`.
  LightSample sample;
  const auto reaches = [&](std::size_t j) {
    sample = lights.sample_punctual(punctual[j], group.position);
    return max_component(sample.contribution) > 0.0f && glm::dot(sample.direction, group.geometric_normal) > 0.0f;
  };
  // The sample's exact unshadowed light with the group's mean BSDF, per camera sample.
  const auto mean_light = [&] {
    return glm::max(group.bsdf->evaluate(group.frame->to_local(sample.direction)).f_cos * sample.contribution, glm::vec3(0.0f));
  };
  float weak_total = 0.0f;
  for (std::size_t j = 0; j < ranked.size(); ++j) {
    if (bounds[j] <= 0.0f) continue;
    if (bounds[j] < kStrongLight * total) {
      weak_total += bounds[j];
      continue;
    }
    if (!reaches(j)) continue;
    const glm::vec3 value = group.member_bsdfs.empty() ? mean_light() * group.members : members_light(group.member_bsdfs, sample);
    if (max_component(value) > 0.0f)
      shadow.push_back({group.origin, sample.direction, shadow_tfar(sample), group.lane, Target::fixed, value, group.time});
  }
  if (!group.trace_light || !(weak_total > 0.0f)) return;

  // One weak light, chosen in proportion to its bound: its exact light over the choice's probability (unbiased).
  float target = own.get_1d(Slot::light_select) * weak_total;
  for (std::size_t j = 0; j < ranked.size(); ++j) {
    const float bound = bounds[j];
    if (bound <= 0.0f || bound >= kStrongLight * total) continue;
    if (target < bound || j + 1 == ranked.size()) {
      if (!reaches(j)) return;
      const glm::vec3 value = mean_light() * (weak_total / bound);
      if (!(max_component(value) > 0.0f)) return;
      if (group.filter_light)
        shadow.push_back({group.origin, sample.direction, shadow_tfar(sample), group.lane, Target::principal_sampled,
                          value / group.demodulate, group.time});
      else
        shadow.push_back({group.origin, sample.direction, shadow_tfar(sample), group.lane, Target::fixed, value * group.members,
                          group.time});
      return;
    }
    target -= bound;
  }
}

}  // namespace camanim::render
