// The glTF 2.0 metallic-roughness BRDF (specification, appendix B): a GGX
// microfacet lobe with the height-correlated Smith visibility and Schlick Fresnel,
// F0 = base colour for metal and 0.04 over Lambert for dielectrics, mixed by
// metallic. One deliberate change: the dielectric's diffuse is weighted by the
// energy its specular layer leaves (albedo scaling), not by 1 - F(v.h), so the
// BRDF never reflects more than it receives (see eval_cos).
// KHR_materials_clearcoat layers a dielectric GGX coat (IOR 1.5, F0 = 0.04, its
// own roughness) over that BRDF as the extension's reference does:
// f = base (1 - c F(n.v)) + c F(n.v) D V, c = clearcoat, F Schlick's at n.v, with
// n the coat's own normal (its normal map, else the unmapped surface normal).
// Directions are in the local shading frame (+Z = shading normal) and point away
// from the surface.
#pragma once

#include <glm/glm.hpp>

namespace camanim::render {

struct GltfBsdf {
  glm::vec3 base_color{1.0f};
  float metallic = 0.0f;
  float roughness = 1.0f;
  float clearcoat = 0.0f;            // KHR_materials_clearcoat: 0 = no coat
  float clearcoat_roughness = 0.0f;
  glm::vec3 coat_normal{0.0f, 0.0f, 1.0f};  // unit, in the local shading frame

  float alpha() const;  // GGX alpha = roughness^2, clamped away from 0
  float coat_alpha() const;
  // f(wo, wi) * cos(theta_i), i.e. the integrand's BSDF part.
  glm::vec3 eval_cos(const glm::vec3& wo, const glm::vec3& wi) const;
  // Solid-angle density with which sample() picks wi.
  float pdf(const glm::vec3& wo, const glm::vec3& wi) const;

  struct Sample {
    glm::vec3 wi{0.0f};
    glm::vec3 weight{0.0f};  // eval_cos / pdf
    float pdf = 0.0f;
  };
  // u.x picks the coat, specular or diffuse lobe and, rescaled within the lobe's
  // share, samples the direction with u.y (GGX visible normals or cosine-weighted).
  Sample sample(const glm::vec3& wo, glm::vec2 u) const;

  float specular_probability(const glm::vec3& wo) const;
  // c F(n.v): the share of light the coat reflects, and what the base below loses.
  float coat_weight(const glm::vec3& wo) const;
  // Probability of sampling the coat lobe (0 without a coat).
  float coat_probability(const glm::vec3& wo) const;
};

// The BSDF at one shading point seen from one direction wo: everything that depends
// only on wo is computed once, so the several evaluations of next-event estimation
// and BSDF sampling share it. Same values as GltfBsdf.
class ShadingBsdf {
 public:
  ShadingBsdf(const GltfBsdf& bsdf, const glm::vec3& wo);

  struct Evaluation {
    glm::vec3 f_cos{0.0f};
    // The Lambertian part of f_cos, (1 - metallic) times the dielectric's diffuse
    // term (under the coat's loss); f_cos - diffuse_f_cos is the GGX lobes' part,
    // coat included (the specular AOV's split).
    glm::vec3 diffuse_f_cos{0.0f};
    float pdf = 0.0f;
  };
  Evaluation evaluate(const glm::vec3& wi) const;
  GltfBsdf::Sample sample(glm::vec2 u) const;
  // Probability that sample() picks the diffuse lobe (0 for metals and black bases).
  float diffuse_probability() const { return (1.0f - p_coat_) * (1.0f - p_specular_); }

 private:
  GltfBsdf bsdf_;
  glm::vec3 wo_;
  float alpha_;
  float p_specular_;
  float diffuse_out_;  // (1 - E(wo)) / (1 - E_avg)
  float g1_out_;
  float coat_weight_;  // c F(n.v), 0 without a coat
  glm::vec3 coat_normal_;
  float coat_cos_out_;  // wo . coat normal
  float coat_alpha_;
  float p_coat_;
  float coat_g1_out_;
};

// Builds the BSDF's lookup tables now (they are built on first use otherwise);
// RenderScene calls it so that the first frame's time is only rendering.
void prepare_bsdf_tables();

// GGX normal distribution D(h) for alpha, h in the local frame.
float ggx_distribution(float cos_h, float alpha);
// Smith G1 for GGX.
float ggx_g1(const glm::vec3& w, float alpha);
// Visible-normal sample of GGX (Heitz 2018) for view direction wo (z > 0).
glm::vec3 sample_ggx_visible_normal(const glm::vec3& wo, float alpha, glm::vec2 u);

}  // namespace camanim::render
