#include "camanim/render/bsdf.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/render/sampling.hpp"

namespace camanim::render {

namespace {

glm::vec3 schlick(const glm::vec3& f0, float cos_theta) {
  const float m = std::clamp(1.0f - cos_theta, 0.0f, 1.0f);
  const float m2 = m * m;
  return f0 + (glm::vec3(1.0f) - f0) * (m2 * m2 * m);
}

// Height-correlated Smith visibility V = G2 / (4 |n.l| |n.v|) (glTF appendix B).
float smith_visibility(float cos_o, float cos_i, float alpha) {
  const float a2 = alpha * alpha;
  const float view = cos_i * std::sqrt(cos_o * cos_o * (1.0f - a2) + a2);
  const float light = cos_o * std::sqrt(cos_i * cos_i * (1.0f - a2) + a2);
  const float denominator = view + light;
  return denominator > 0.0f ? 0.5f / denominator : 0.0f;
}

}  // namespace

float ggx_distribution(float cos_h, float alpha) {
  if (cos_h <= 0.0f) return 0.0f;
  const float a2 = alpha * alpha;
  const float d = cos_h * cos_h * (a2 - 1.0f) + 1.0f;
  return a2 / (kPi * d * d);
}

float ggx_g1(const glm::vec3& w, float alpha) {
  const float cos2 = w.z * w.z;
  if (cos2 <= 0.0f) return 0.0f;
  const float tan2 = std::max(0.0f, 1.0f - cos2) / cos2;
  return 2.0f / (1.0f + std::sqrt(1.0f + alpha * alpha * tan2));
}

glm::vec3 sample_ggx_visible_normal(const glm::vec3& wo, float alpha, glm::vec2 u) {
  // Stretch the view direction to the hemisphere configuration, sample a visible
  // point on the projected disk, and unstretch (Heitz, JCGT 2018).
  const glm::vec3 stretched = glm::normalize(glm::vec3(alpha * wo.x, alpha * wo.y, wo.z));
  const float length2 = stretched.x * stretched.x + stretched.y * stretched.y;
  const glm::vec3 t1 = length2 > 0.0f ? glm::vec3(-stretched.y, stretched.x, 0.0f) / std::sqrt(length2)
                                      : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 t2 = glm::cross(stretched, t1);
  const float r = std::sqrt(u.x);
  const float phi = 2.0f * kPi * u.y;
  const float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  const float s = 0.5f * (1.0f + stretched.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  const glm::vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * stretched;
  return glm::normalize(glm::vec3(alpha * nh.x, alpha * nh.y, std::max(1e-6f, nh.z)));
}

float GltfBsdf::alpha() const { return std::max(roughness * roughness, 1e-3f); }

glm::vec3 GltfBsdf::eval_cos(const glm::vec3& wo, const glm::vec3& wi) const {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return glm::vec3(0.0f);
  const glm::vec3 h = glm::normalize(wo + wi);
  const float a = alpha();
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base_color, metallic);
  const glm::vec3 fresnel = schlick(f0, glm::dot(wo, h));
  const glm::vec3 diffuse_color = base_color * (1.0f - metallic);
  const glm::vec3 diffuse = (glm::vec3(1.0f) - fresnel) * diffuse_color * kInvPi;
  const glm::vec3 specular = fresnel * (ggx_distribution(h.z, a) * smith_visibility(wo.z, wi.z, a));
  return (diffuse + specular) * wi.z;
}

float GltfBsdf::specular_probability(const glm::vec3& wo) const {
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base_color, metallic);
  const float specular = luminance(schlick(f0, wo.z));
  const float diffuse = luminance(base_color * (1.0f - metallic)) * (1.0f - specular);
  if (diffuse <= 0.0f) return 1.0f;
  return std::clamp(specular / (specular + diffuse), 0.05f, 0.95f);
}

float GltfBsdf::pdf(const glm::vec3& wo, const glm::vec3& wi) const {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  const float p_specular = specular_probability(wo);
  const glm::vec3 h = glm::normalize(wo + wi);
  const float a = alpha();
  const float wo_h = glm::dot(wo, h);
  // Visible-normal density D_v(h) = G1(wo) max(0, wo.h) D(h) / wo.z, times the reflection Jacobian 1 / (4 wo.h).
  const float specular = wo_h > 0.0f ? ggx_g1(wo, a) * ggx_distribution(h.z, a) / (4.0f * wo.z) : 0.0f;
  return p_specular * specular + (1.0f - p_specular) * wi.z * kInvPi;
}

GltfBsdf::Sample GltfBsdf::sample(const glm::vec3& wo, float u_lobe, glm::vec2 u2) const {
  Sample result;
  if (wo.z <= 0.0f) return result;
  if (u_lobe < specular_probability(wo)) {
    const glm::vec3 h = sample_ggx_visible_normal(wo, alpha(), u2);
    result.wi = glm::reflect(-wo, h);
  } else {
    result.wi = sample_cosine_hemisphere(u2);
  }
  if (result.wi.z <= 0.0f) return result;
  result.pdf = pdf(wo, result.wi);
  if (result.pdf > 0.0f) result.weight = eval_cos(wo, result.wi) / result.pdf;
  return result;
}

}  // namespace camanim::render
