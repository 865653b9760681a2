#include "camanim/render/preview_lights.hpp"

#include <cmath>
#include <limits>

namespace camanim::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// A light is strong at a group when it brings at least this share of the group's unshadowed punctual light.
constexpr float kStrongLight = 0.05f;

float shadow_tfar(const LightSample& sample) { return std::isinf(sample.distance) ? kInfinity : sample.distance * (1.0f - 1e-4f); }

// Glossy groups of several samples: every member weighs the light with its own
// material, normal and view, so a sharp highlight stays antialiased.
glm::vec3 members_light(std::span<const MemberBsdf> member_bsdfs, const LightSample& sample) {
  glm::vec3 value(0.0f);
  for (const auto& [own_frame, own_bsdf] : member_bsdfs)
    value += glm::max(own_bsdf.evaluate(own_frame.to_local(sample.direction)).f_cos * sample.contribution, glm::vec3(0.0f));
  return value;
}

}  // namespace

void queue_punctual_lights(const LightSet& lights, const LitGroup& group, SampleStream& own, PunctualScratch& scratch,
                           std::vector<PendingRay>& shadow) {
  const auto& punctual = lights.punctual();
  std::vector<LightSample>& towards = scratch.towards;
  std::vector<glm::vec3>& unshadowed = scratch.unshadowed;
  towards.clear();
  unshadowed.clear();
  float total = 0.0f;
  for (const PunctualLight& light : punctual) {
    towards.push_back(lights.sample_punctual(light, group.position));
    const LightSample& sample = towards.back();
    glm::vec3 value(0.0f);
    if (max_component(sample.contribution) > 0.0f && glm::dot(sample.direction, group.geometric_normal) > 0.0f)
      value = group.bsdf->evaluate(group.frame->to_local(sample.direction)).f_cos * sample.contribution;
    unshadowed.push_back(glm::max(value, glm::vec3(0.0f)));
    total += luminance(unshadowed.back());
  }
  if (!(total > 0.0f)) return;
  float weak_total = 0.0f;
  for (std::size_t j = 0; j < punctual.size(); ++j) {
    const float weight = luminance(unshadowed[j]);
    if (weight <= 0.0f) continue;
    if (weight < kStrongLight * total) {
      weak_total += weight;
      continue;
    }
    glm::vec3 value = unshadowed[j] * group.members;
    if (!group.member_bsdfs.empty()) {
      value = glm::vec3(0.0f);
      if (glm::dot(towards[j].direction, group.geometric_normal) > 0.0f) value = members_light(group.member_bsdfs, towards[j]);
    }
    shadow.push_back({group.origin, towards[j].direction, shadow_tfar(towards[j]), group.lane, Target::fixed, value, group.time});
  }
  if (!group.trace_light || !(weak_total > 0.0f)) return;
  // One weak light, chosen in proportion to its light (unbiased).
  float target = own.get_1d(Slot::light_select) * weak_total;
  for (std::size_t j = 0; j < punctual.size(); ++j) {
    const float weight = luminance(unshadowed[j]);
    if (weight <= 0.0f || weight >= kStrongLight * total) continue;
    if (target < weight || j + 1 == punctual.size()) {
      const glm::vec3 value = unshadowed[j] * (weak_total / weight);
      if (group.filter_light)
        shadow.push_back({group.origin, towards[j].direction, shadow_tfar(towards[j]), group.lane, Target::principal_sampled,
                          value / group.demodulate, group.time});
      else
        shadow.push_back({group.origin, towards[j].direction, shadow_tfar(towards[j]), group.lane, Target::fixed,
                          value * group.members, group.time});
      return;
    }
    target -= weight;
  }
}

}  // namespace camanim::render
