#include "camanim/render/bsdf.hpp"

#include <algorithm>
#include <array>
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

// Specular directional albedo E(mu) of the dielectric GGX layer (F0 = 0.04) and its
// cosine-weighted mean, tabulated over roughness and sqrt(mu), mu = cos(theta):
// the square root spends the table's resolution near grazing, where E changes fastest.
class DielectricAlbedo {
 public:
  static constexpr int kSize = 32;
  DielectricAlbedo() {
    constexpr int kStrata = 24;  // 576 stratified visible-normal samples per entry: E to ~1e-3
    for (int r = 0; r < kSize; ++r) {
      const float roughness = static_cast<float>(r) / (kSize - 1);
      const float alpha = std::max(roughness * roughness, 1e-3f);
      double mean = 0.0;
      for (int m = 0; m < kSize; ++m) {
        const float t = static_cast<float>(m) / (kSize - 1);
        const float mu = std::max(1e-4f, t * t);
        const glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
        double sum = 0.0;
        // Visible-normal sampling makes each term F G2 / G1 (deterministic strata).
        for (int i = 0; i < kStrata; ++i)
          for (int j = 0; j < kStrata; ++j) {
            const glm::vec2 u((static_cast<float>(i) + 0.5f) / kStrata, (static_cast<float>(j) + 0.5f) / kStrata);
            const glm::vec3 h = sample_ggx_visible_normal(wo, alpha, u);
            const glm::vec3 wi = glm::reflect(-wo, h);
            if (wi.z <= 0.0f) continue;
            const float g1 = ggx_g1(wo, alpha);
            const float g2 = smith_visibility(wo.z, wi.z, alpha) * 4.0f * wo.z * wi.z;
            sum += schlick(glm::vec3(0.04f), glm::dot(wo, h)).x * g2 / std::max(g1, 1e-8f);
          }
        table_[static_cast<std::size_t>(r * kSize + m)] = static_cast<float>(sum / (kStrata * kStrata));
        // E_avg = integral of 2 E mu dmu = integral of 4 E t^3 dt (trapezoid rule).
        const double end_weight = (m == 0 || m == kSize - 1) ? 0.5 : 1.0;
        mean += end_weight * 4.0 * table_[static_cast<std::size_t>(r * kSize + m)] * t * t * t / (kSize - 1);
      }
      mean_[static_cast<std::size_t>(r)] = static_cast<float>(std::min(mean, 0.999));
    }
  }
  float albedo(float roughness, float mu) const {
    const float fr = std::clamp(roughness, 0.0f, 1.0f) * (kSize - 1);
    const float fm = std::sqrt(std::clamp(mu, 0.0f, 1.0f)) * (kSize - 1);
    const int r0 = std::min(kSize - 2, static_cast<int>(fr)), m0 = std::min(kSize - 2, static_cast<int>(fm));
    const float tr = fr - static_cast<float>(r0), tm = fm - static_cast<float>(m0);
    const auto at = [&](int r, int m) { return table_[static_cast<std::size_t>(r * kSize + m)]; };
    return (1 - tr) * ((1 - tm) * at(r0, m0) + tm * at(r0, m0 + 1)) + tr * ((1 - tm) * at(r0 + 1, m0) + tm * at(r0 + 1, m0 + 1));
  }
  float mean(float roughness) const {
    const float fr = std::clamp(roughness, 0.0f, 1.0f) * (kSize - 1);
    const int r0 = std::min(kSize - 2, static_cast<int>(fr));
    const float tr = fr - static_cast<float>(r0);
    return (1 - tr) * mean_[static_cast<std::size_t>(r0)] + tr * mean_[static_cast<std::size_t>(r0) + 1];
  }

 private:
  std::array<float, kSize * kSize> table_{};
  std::array<float, kSize> mean_{};
};

const DielectricAlbedo& dielectric_albedo() {
  static const DielectricAlbedo table;
  return table;
}

// Estimated albedos of the base's specular and diffuse lobes seen from wo (the lobe
// choice's weights): the dielectric's specular from the tabulated E, not Schlick's F,
// which near grazing overstates a rough lobe that loses much of its light below the
// horizon (and so starved the diffuse lobe at silhouettes); the metal's by Schlick.
struct BaseAlbedos {
  float specular, diffuse;
};
BaseAlbedos base_albedos(const GltfBsdf& bsdf, float cos_o) {
  const float dielectric = dielectric_albedo().albedo(bsdf.roughness, cos_o);
  const float metal = luminance(schlick(bsdf.base_color, cos_o));
  return {dielectric + (metal - dielectric) * bsdf.metallic, luminance(bsdf.base_color) * (1.0f - bsdf.metallic) * (1.0f - dielectric)};
}

// The coat lobe's D V (its Fresnel is the constant c F(n.v) of the layering).
float coat_shape(float cos_h, float cos_o, float cos_i, float alpha) {
  return ggx_distribution(cos_h, alpha) * smith_visibility(cos_o, cos_i, alpha);
}

// The coat lobe's visible-normal density of wi (through the half vector h), wo's
// cosine to the coat normal cos_o > 0 and its masking g1_out.
float coat_lobe_pdf(const glm::vec3& h, const glm::vec3& coat_normal, float cos_o, float g1_out, float alpha) {
  return g1_out * ggx_distribution(glm::dot(h, coat_normal), alpha) / (4.0f * cos_o);
}

// One direction from the coat, GGX specular or diffuse lobe. u.x picks the lobe (below
// p_coat the coat, the rest of its range rescaled for the base's two lobes) and is then
// rescaled to [0, 1) within the chosen lobe's share, so that one stratified 2D point
// chooses both the lobe and the direction, and each lobe's directions over a pixel's
// samples stay stratified (a separate lobe number would pick a random subset of them).
glm::vec3 sample_layered_lobes(const glm::vec3& wo, glm::vec2 u, float p_coat, const glm::vec3& coat_normal, float coat_alpha,
                               float p_specular, float alpha) {
  const auto within = [](float value, float start, float share) { return std::min((value - start) / share, 0x1.fffffep-1f); };
  if (u.x < p_coat) {
    u.x = within(u.x, 0.0f, p_coat);
    const Frame coat_frame = Frame::from_normal(coat_normal);
    return glm::reflect(-wo, coat_frame.to_world(sample_ggx_visible_normal(coat_frame.to_local(wo), coat_alpha, u)));
  }
  if (p_coat > 0.0f) u.x = within(u.x, p_coat, 1.0f - p_coat);
  if (u.x < p_specular) {
    u.x = within(u.x, 0.0f, p_specular);
    return glm::reflect(-wo, sample_ggx_visible_normal(wo, alpha, u));
  }
  u.x = within(u.x, p_specular, 1.0f - p_specular);
  return sample_cosine_hemisphere(u);
}

}  // namespace

void prepare_bsdf_tables() { (void)dielectric_albedo(); }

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

float GltfBsdf::coat_alpha() const { return std::max(clearcoat_roughness * clearcoat_roughness, 1e-3f); }

float GltfBsdf::coat_weight(const glm::vec3& wo) const {
  if (clearcoat <= 0.0f) return 0.0f;
  const float cos_o = glm::dot(wo, coat_normal);
  return cos_o > 0.0f ? clearcoat * schlick(glm::vec3(0.04f), cos_o).x : 0.0f;
}

float GltfBsdf::coat_probability(const glm::vec3& wo) const {
  if (clearcoat <= 0.0f || wo.z <= 0.0f) return 0.0f;
  // The coat's share against an estimate of the base's albedo under it.
  const float coat = coat_weight(wo);
  if (coat <= 0.0f) return 0.0f;
  const BaseAlbedos albedos = base_albedos(*this, wo.z);
  const float base = (1.0f - coat) * (albedos.specular + albedos.diffuse);
  if (base <= 0.0f) return 1.0f;
  return std::clamp(coat / (coat + base), 0.05f, 0.95f);
}

glm::vec3 GltfBsdf::eval_cos(const glm::vec3& wo, const glm::vec3& wi) const {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return glm::vec3(0.0f);
  const glm::vec3 h = glm::normalize(wo + wi);
  const float a = alpha();
  const float specular_shape = ggx_distribution(h.z, a) * smith_visibility(wo.z, wi.z, a);
  const float wo_h = glm::dot(wo, h);
  // Metal: GGX with Schlick Fresnel from F0 = base colour (appendix B's metal_brdf).
  const glm::vec3 metal = schlick(base_color, wo_h) * specular_shape;
  // Dielectric: GGX with F0 = 0.04 over Lambert. Appendix B mixes the two with
  // 1 - F(v.h), which reflects up to ~80% more than it receives at grazing angles on
  // smooth surfaces; camanim instead scales the diffuse by the light the specular
  // layer leaves, (1 - E(wo)) (1 - E(wi)) / (1 - E_avg) (Kelemen and Szirmay-Kalos),
  // which is reciprocal and conserves energy exactly for a white surface.
  const DielectricAlbedo& table = dielectric_albedo();
  const float diffuse_weight = (1.0f - table.albedo(roughness, wo.z)) * (1.0f - table.albedo(roughness, wi.z)) /
                               (1.0f - table.mean(roughness));
  const glm::vec3 dielectric = base_color * (kInvPi * diffuse_weight) + schlick(glm::vec3(0.04f), wo_h) * specular_shape;
  glm::vec3 f_cos = glm::mix(dielectric, metal, metallic) * wi.z;
  if (clearcoat > 0.0f) {
    const float coat = coat_weight(wo);
    const float cos_o = glm::dot(wo, coat_normal), cos_i = glm::dot(wi, coat_normal);
    const float lobe = cos_i > 0.0f ? coat_shape(glm::dot(h, coat_normal), cos_o, cos_i, coat_alpha()) : 0.0f;
    f_cos = f_cos * (1.0f - coat) + glm::vec3(coat * lobe * wi.z);
  }
  return f_cos;
}

float GltfBsdf::specular_probability(const glm::vec3& wo) const {
  const BaseAlbedos albedos = base_albedos(*this, wo.z);
  if (albedos.diffuse <= 0.0f) return 1.0f;
  return std::clamp(albedos.specular / (albedos.specular + albedos.diffuse), 0.05f, 0.95f);
}

float GltfBsdf::pdf(const glm::vec3& wo, const glm::vec3& wi) const {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  const float p_specular = specular_probability(wo);
  const glm::vec3 h = glm::normalize(wo + wi);
  const float a = alpha();
  const float wo_h = glm::dot(wo, h);
  // Visible-normal density D_v(h) = G1(wo) max(0, wo.h) D(h) / wo.z, times the reflection Jacobian 1 / (4 wo.h).
  const float specular = wo_h > 0.0f ? ggx_g1(wo, a) * ggx_distribution(h.z, a) / (4.0f * wo.z) : 0.0f;
  const float base = p_specular * specular + (1.0f - p_specular) * wi.z * kInvPi;
  if (clearcoat <= 0.0f) return base;
  const float ca = coat_alpha();
  const float cos_o = glm::dot(wo, coat_normal);
  const float coat =
      wo_h > 0.0f && cos_o > 0.0f ? coat_lobe_pdf(h, coat_normal, cos_o, ggx_g1(glm::vec3(0.0f, 0.0f, cos_o), ca), ca) : 0.0f;
  const float p_coat = coat_probability(wo);
  return p_coat * coat + (1.0f - p_coat) * base;
}

GltfBsdf::Sample GltfBsdf::sample(const glm::vec3& wo, glm::vec2 u) const {
  Sample result;
  if (wo.z <= 0.0f) return result;
  result.wi = sample_layered_lobes(wo, u, coat_probability(wo), coat_normal, coat_alpha(), specular_probability(wo), alpha());
  if (result.wi.z <= 0.0f) return result;
  result.pdf = pdf(wo, result.wi);
  if (result.pdf > 0.0f) result.weight = eval_cos(wo, result.wi) / result.pdf;
  return result;
}

ShadingBsdf::ShadingBsdf(const GltfBsdf& bsdf, const glm::vec3& wo)
    : bsdf_(bsdf),
      wo_(wo),
      alpha_(bsdf.alpha()),
      p_specular_(wo.z > 0.0f ? bsdf.specular_probability(wo) : 0.0f),
      diffuse_out_((1.0f - dielectric_albedo().albedo(bsdf.roughness, wo.z)) /
                   (1.0f - dielectric_albedo().mean(bsdf.roughness))),
      g1_out_(ggx_g1(wo, alpha_)),
      coat_weight_(wo.z > 0.0f ? bsdf.coat_weight(wo) : 0.0f),
      coat_normal_(bsdf.coat_normal),
      coat_cos_out_(glm::dot(wo, bsdf.coat_normal)),
      coat_alpha_(bsdf.coat_alpha()),
      p_coat_(wo.z > 0.0f ? bsdf.coat_probability(wo) : 0.0f),
      coat_g1_out_(coat_weight_ > 0.0f ? ggx_g1(glm::vec3(0.0f, 0.0f, coat_cos_out_), coat_alpha_) : 0.0f) {}

ShadingBsdf::Evaluation ShadingBsdf::evaluate(const glm::vec3& wi) const {
  Evaluation result;
  if (wo_.z <= 0.0f || wi.z <= 0.0f) return result;
  const glm::vec3 h = glm::normalize(wo_ + wi);
  const float wo_h = glm::dot(wo_, h);
  const float distribution = ggx_distribution(h.z, alpha_);
  const float specular_shape = distribution * smith_visibility(wo_.z, wi.z, alpha_);
  const glm::vec3 metal = schlick(bsdf_.base_color, wo_h) * specular_shape;
  const float diffuse_weight = diffuse_out_ * (1.0f - dielectric_albedo().albedo(bsdf_.roughness, wi.z));
  const glm::vec3 dielectric =
      bsdf_.base_color * (kInvPi * diffuse_weight) + schlick(glm::vec3(0.04f), wo_h) * specular_shape;
  result.f_cos = glm::mix(dielectric, metal, bsdf_.metallic) * wi.z;
  result.diffuse_f_cos = bsdf_.base_color * (kInvPi * diffuse_weight * (1.0f - bsdf_.metallic) * wi.z);
  const float specular_pdf = wo_h > 0.0f ? g1_out_ * distribution / (4.0f * wo_.z) : 0.0f;
  result.pdf = p_specular_ * specular_pdf + (1.0f - p_specular_) * wi.z * kInvPi;
  if (coat_weight_ > 0.0f) {
    // The coat reflects c F(n.v) through its own GGX lobe; the base keeps the rest.
    const float cos_i = glm::dot(wi, coat_normal_);
    const float coat_distribution = cos_i > 0.0f ? ggx_distribution(glm::dot(h, coat_normal_), coat_alpha_) : 0.0f;
    const float coat =
        coat_weight_ * coat_distribution * smith_visibility(coat_cos_out_, std::max(cos_i, 0.0f), coat_alpha_) * wi.z;
    const float kept = 1.0f - coat_weight_;
    result.f_cos = result.f_cos * kept + glm::vec3(coat);
    result.diffuse_f_cos *= kept;
    // The visible-normal density of the coat's lobe, the same whether or not wi is below the coat.
    const float coat_pdf = wo_h > 0.0f ? coat_lobe_pdf(h, coat_normal_, coat_cos_out_, coat_g1_out_, coat_alpha_) : 0.0f;
    result.pdf = p_coat_ * coat_pdf + (1.0f - p_coat_) * result.pdf;
  }
  return result;
}

GltfBsdf::Sample ShadingBsdf::sample(glm::vec2 u) const {
  GltfBsdf::Sample result;
  if (wo_.z <= 0.0f) return result;
  result.wi = sample_layered_lobes(wo_, u, p_coat_, coat_normal_, coat_alpha_, p_specular_, alpha_);
  if (result.wi.z <= 0.0f) return result;
  const Evaluation evaluation = evaluate(result.wi);
  result.pdf = evaluation.pdf;
  if (result.pdf > 0.0f) result.weight = evaluation.f_cos / result.pdf;
  return result;
}

}  // namespace camanim::render
