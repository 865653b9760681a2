// The glTF BRDF: energy conservation, reciprocity, and sampling that matches its pdf.
#include <catch2/catch.hpp>

#include <random>

#include "camanim/render/bsdf.hpp"
#include "camanim/render/sampling.hpp"

using namespace camanim::render;

namespace {

glm::vec3 direction_from_angle(float theta) { return {std::sin(theta), 0.0f, std::cos(theta)}; }

// Sum of f(w) over the n x n cells' centres of the upper hemisphere, uniform in
// (cos theta, phi), times the cell's solid angle: the midpoint rule.
template <class Sum, class F>
Sum over_hemisphere(int n, Sum sum, F f) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const float z = (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
      const float phi = 2.0f * kPi * (static_cast<float>(j) + 0.5f) / static_cast<float>(n);
      const float r = std::sqrt(1.0f - z * z);
      sum += f(glm::vec3(r * std::cos(phi), r * std::sin(phi), z));
    }
  return sum;
}

// Integral of f cos over the hemisphere (independent of sample()).
glm::vec3 albedo_uniform(const GltfBsdf& bsdf, const glm::vec3& wo, int n = 512) {
  const glm::vec3 sum = over_hemisphere(n, glm::vec3(0.0f), [&](const glm::vec3& wi) { return bsdf.eval_cos(wo, wi); });
  return sum * (2.0f * kPi / static_cast<float>(n * n));
}

// The pdf integrated over the upper hemisphere.
double pdf_over_hemisphere(const GltfBsdf& bsdf, const glm::vec3& wo, int m = 400) {
  const double total = over_hemisphere(m, 0.0, [&](const glm::vec3& wi) { return static_cast<double>(bsdf.pdf(wo, wi)); });
  return total * 2.0 * kPi / (static_cast<double>(m) * m);
}

}  // namespace

// Directional albedo by importance sampling, accurate for narrow lobes too.
glm::vec3 albedo_sampled(const GltfBsdf& bsdf, const glm::vec3& wo, int n = 200000) {
  Pcg32 rng(11, 5);
  glm::vec3 sum(0.0f);
  for (int i = 0; i < n; ++i) {
    const GltfBsdf::Sample s = bsdf.sample(wo, rng.next_2d());
    if (s.pdf > 0.0f) sum += s.weight;
  }
  return sum / static_cast<float>(n);
}

TEST_CASE("bsdf: reflects at most the energy it receives", "[unit][bsdf]") {
  for (float metallic : {0.0f, 0.5f, 1.0f})
    for (float roughness : {0.05f, 0.3f, 0.7f, 1.0f})
      for (float theta : {0.0f, 0.7f, 1.3f, 1.55f}) {
        const GltfBsdf bsdf{glm::vec3(1.0f), metallic, roughness};
        const glm::vec3 albedo = albedo_sampled(bsdf, direction_from_angle(theta));
        INFO("metallic " << metallic << " roughness " << roughness << " theta " << theta << " albedo " << albedo.x);
        // Within 1%: the albedo tables are interpolated, which matters only at grazing angles.
        REQUIRE(albedo.x <= 1.01f);
        // Single-scattering GGX loses what would bounce between microfacets: a white metal
        // at roughness 1 keeps only about 0.31 at normal incidence (no multiple-scattering
        // compensation yet); smoother or dielectric surfaces keep most of the light.
        REQUIRE(albedo.x > (metallic == 1.0f && roughness == 1.0f ? 0.28f : 0.5f));
      }
}

TEST_CASE("bsdf: a white dielectric reflects all the light it receives, at any angle", "[unit][bsdf]") {
  // Albedo scaling gives exactly 1 for a white base (up to the tables' interpolation).
  for (float roughness : {0.05f, 0.5f, 1.0f})
    for (float theta : {0.0f, 0.8f, 1.4f}) {
      const glm::vec3 albedo = albedo_sampled(GltfBsdf{glm::vec3(1.0f), 0.0f, roughness}, direction_from_angle(theta));
      INFO("roughness " << roughness << " theta " << theta);
      REQUIRE(albedo.x == Approx(1.0).margin(0.01));
    }
  const GltfBsdf black{glm::vec3(0.0f), 0.0f, 1.0f};
  REQUIRE(albedo_uniform(black, direction_from_angle(0.3f)).x < 0.06f);  // only the 4% specular layer
}

TEST_CASE("bsdf: f is reciprocal", "[unit][bsdf]") {
  std::mt19937 engine(41);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const GltfBsdf bsdf{glm::vec3(uniform(engine), uniform(engine), uniform(engine)), uniform(engine),
                        0.05f + 0.95f * uniform(engine)};
    const glm::vec3 a = sample_cosine_hemisphere({uniform(engine), uniform(engine)});
    const glm::vec3 b = sample_cosine_hemisphere({uniform(engine), uniform(engine)});
    if (a.z < 1e-3f || b.z < 1e-3f) continue;
    const glm::vec3 fab = bsdf.eval_cos(a, b) / b.z;
    const glm::vec3 fba = bsdf.eval_cos(b, a) / a.z;
    REQUIRE(fab.x == Approx(fba.x).epsilon(1e-4).margin(1e-6));
  }
}

TEST_CASE("bsdf: sampled directions follow pdf(), which integrates to one", "[unit][bsdf]") {
  Pcg32 rng(7, 3);
  for (float roughness : {0.2f, 0.6f, 1.0f}) {
    for (float metallic : {0.0f, 1.0f}) {
      const GltfBsdf bsdf{glm::vec3(0.8f, 0.6f, 0.4f), metallic, roughness};
      const glm::vec3 wo = direction_from_angle(0.9f);
      // The importance-sampled estimate of the albedo must match the uniform estimate.
      glm::vec3 sampled(0.0f);
      const int n = 400000;
      int valid = 0;
      for (int i = 0; i < n; ++i) {
        const GltfBsdf::Sample s = bsdf.sample(wo, rng.next_2d());
        if (s.pdf > 0.0f) {
          sampled += s.weight;
          ++valid;
        }
      }
      sampled /= static_cast<float>(n);
      const glm::vec3 reference = albedo_uniform(bsdf, wo);
      INFO("roughness " << roughness << " metallic " << metallic);
      REQUIRE(sampled.x == Approx(reference.x).epsilon(0.01));
      REQUIRE(sampled.z == Approx(reference.z).epsilon(0.01));
      // pdf integrates over the upper hemisphere to the share of samples that land there
      // (GGX reflections below the horizon are returned with pdf 0).
      REQUIRE(pdf_over_hemisphere(bsdf, wo) == Approx(static_cast<double>(valid) / n).epsilon(0.01));
      if (metallic == 0.0f) REQUIRE(static_cast<double>(valid) / n > 0.9);
    }
  }
}

TEST_CASE("bsdf: one 2D point picks the lobe and, rescaled within the lobe's share, its direction", "[unit][bsdf]") {
  // The diffuse lobe takes u.x in [p, 1) and samples the cosine-weighted hemisphere
  // with ((u.x - p) / (1 - p), u.y): a pixel's stratified points stay stratified per lobe.
  const GltfBsdf bsdf{glm::vec3(0.8f, 0.6f, 0.4f), 0.0f, 0.5f};
  const glm::vec3 wo = direction_from_angle(0.7f);
  const float p = bsdf.specular_probability(wo);
  REQUIRE(p > 0.0f);
  REQUIRE(p < 0.5f);
  int diffuse = 0;
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      const glm::vec2 u((static_cast<float>(i) + 0.5f) / 32.0f, (static_cast<float>(j) + 0.5f) / 32.0f);
      if (u.x < p) continue;
      const glm::vec3 expected = sample_cosine_hemisphere({(u.x - p) / (1.0f - p), u.y});
      const glm::vec3 wi = bsdf.sample(wo, u).wi;
      REQUIRE(wi.x == Approx(expected.x).margin(1e-5));
      REQUIRE(wi.z == Approx(expected.z).margin(1e-5));
      ++diffuse;
    }
  REQUIRE(diffuse > 500);
  // So a 64 x 64 grid of points, each choosing its lobe, integrates the albedo to 0.2%.
  glm::vec3 sum(0.0f);
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const GltfBsdf::Sample s = bsdf.sample(wo, {(static_cast<float>(i) + 0.5f) / 64.0f, (static_cast<float>(j) + 0.5f) / 64.0f});
      if (s.pdf > 0.0f) sum += s.weight;
    }
  REQUIRE(sum.x / 4096.0f == Approx(albedo_uniform(bsdf, wo).x).epsilon(0.002));
}

TEST_CASE("bsdf: the lobe choice follows the lobes' albedos, also near grazing", "[unit][bsdf]") {
  // A rough dielectric's specular lobe reflects far less than Schlick's F near grazing
  // (much of it is shadowed or leaves below the horizon): the diffuse lobe keeps its share.
  const GltfBsdf rough{glm::vec3(0.8f), 0.0f, 0.7f};
  const glm::vec3 grazing = direction_from_angle(1.45f);
  const float m = 1.0f - grazing.z, schlick = 0.04f + 0.96f * m * m * m * m * m;
  REQUIRE(rough.specular_probability(grazing) < 0.5f * schlick / (schlick + 0.8f * (1.0f - schlick)));
  REQUIRE(rough.specular_probability(direction_from_angle(0.0f)) == Approx(0.05f).margin(0.01));
  const GltfBsdf metal{glm::vec3(0.9f), 1.0f, 0.3f};
  REQUIRE(metal.specular_probability(grazing) == 1.0f);
}

TEST_CASE("sampling: filter offsets stay within the Blackman-Harris radius and are centred", "[unit][sampling]") {
  const FilterSampler filter;
  REQUIRE(filter.sample(0.0f) == Approx(-FilterSampler::kRadius));
  REQUIRE(filter.sample(0.5f) == Approx(0.0f).margin(1e-3));
  REQUIRE(filter.sample(0.999f) < FilterSampler::kRadius);
  // The window is narrow: half of the samples fall within +-0.35 px.
  REQUIRE(std::abs(filter.sample(0.25f)) < 0.4f);
  REQUIRE(std::abs(filter.sample(0.25f)) > 0.2f);
}

TEST_CASE("sampling: random streams depend only on seed, frame, pixel and sample", "[unit][sampling]") {
  Pcg32 a = sample_rng(1, 2, 3, 4, 5), b = sample_rng(1, 2, 3, 4, 5), c = sample_rng(1, 2, 3, 4, 6);
  const float first = a.next_float();
  REQUIRE(first == b.next_float());
  REQUIRE(first != c.next_float());
  REQUIRE(sample_rng(1, 2, 3, 4, 5).next_float() != sample_rng(1, 2, 4, 3, 5).next_float());  // x and y not symmetric
}

TEST_CASE("bsdf: the per-point ShadingBsdf gives exactly GltfBsdf's values", "[unit][bsdf]") {
  Pcg32 rng(3, 9);
  for (int trial = 0; trial < 500; ++trial) {
    const GltfBsdf bsdf{glm::vec3(rng.next_float(), rng.next_float(), rng.next_float()), rng.next_float(),
                        rng.next_float()};
    const glm::vec3 wo = sample_cosine_hemisphere(rng.next_2d());
    const glm::vec3 wi = sample_cosine_hemisphere(rng.next_2d());
    const ShadingBsdf at_point(bsdf, wo);
    const ShadingBsdf::Evaluation evaluation = at_point.evaluate(wi);
    REQUIRE(evaluation.f_cos.x == Approx(bsdf.eval_cos(wo, wi).x).epsilon(1e-5).margin(1e-7));
    REQUIRE(evaluation.f_cos.z == Approx(bsdf.eval_cos(wo, wi).z).epsilon(1e-5).margin(1e-7));
    REQUIRE(evaluation.pdf == Approx(bsdf.pdf(wo, wi)).epsilon(1e-5).margin(1e-7));
    const glm::vec2 u = rng.next_2d();
    const GltfBsdf::Sample a = at_point.sample(u), b = bsdf.sample(wo, u);
    REQUIRE(a.wi == b.wi);
    REQUIRE(a.pdf == Approx(b.pdf).epsilon(1e-5).margin(1e-7));
  }
}

TEST_CASE("sampling: Owen-scrambled Sobol points are stratified in every elementary interval", "[unit][sampling]") {
  for (std::uint32_t seed : {1u, 77u, 123456u}) {
    std::vector<glm::vec2> points;
    for (std::uint32_t i = 0; i < 16; ++i) points.push_back(owen_sobol_2d(i, seed));
    // A (0,2)-net: each of the 16 cells of every 2^a x 2^(4-a) grid holds exactly one point.
    for (int a = 0; a <= 4; ++a) {
      const int columns = 1 << a, rows = 1 << (4 - a);
      std::vector<int> counts(16, 0);
      for (const glm::vec2& p : points) {
        REQUIRE(p.x >= 0.0f);
        REQUIRE(p.x < 1.0f);
        REQUIRE(p.y >= 0.0f);
        REQUIRE(p.y < 1.0f);
        const int cell = static_cast<int>(p.y * static_cast<float>(rows)) * columns + static_cast<int>(p.x * static_cast<float>(columns));
        ++counts[static_cast<std::size_t>(cell)];
      }
      for (int count : counts) REQUIRE(count == 1);
    }
  }
  REQUIRE(owen_sobol_2d(3, 1) != owen_sobol_2d(3, 2));  // the seed scrambles
}

TEST_CASE("sampling: a sample stream is reproducible and stratified across a pixel's samples", "[unit][sampling]") {
  const PixelSampler pixel(5, 2, 10, 20), same_pixel(5, 2, 10, 20);
  SampleStream a(pixel, 3), b(same_pixel, 3);
  REQUIRE(a.pixel_filter() == b.pixel_filter());
  REQUIRE(a.get_1d(Slot::bsdf_lobe) == b.get_1d(Slot::bsdf_lobe));
  // Every dimension of every bounce is stratified over a pixel's first 8 samples:
  // the filter pair falls into the 8 cells of a 4 x 2 grid, a 1D slot of the
  // third bounce into the 8 eighths of [0, 1).
  std::vector<int> cells(8, 0), eighths(8, 0);
  std::vector<float> lobes, lenses;
  for (int s = 0; s < 8; ++s) {
    SampleStream stream(pixel, s);
    const glm::vec2 u = stream.pixel_filter();
    ++cells[static_cast<std::size_t>(static_cast<int>(u.y * 2.0f) * 4 + static_cast<int>(u.x * 4.0f))];
    lenses.push_back(stream.lens().x);
    stream.next_bounce();
    stream.next_bounce();
    const float roulette = stream.get_1d(Slot::roulette);
    ++eighths[static_cast<std::size_t>(roulette * 8.0f)];
    lobes.push_back(stream.get_1d(Slot::bsdf_lobe));
  }
  for (int count : cells) CHECK(count == 1);
  for (int count : eighths) CHECK(count == 1);
  CHECK(lobes != lenses);  // dimensions are scrambled independently
  // Past the Sobol bounces the stream falls back to PCG32, still reproducible.
  SampleStream deep_a(pixel, 3), deep_b(pixel, 3);
  for (int bounce = 0; bounce < SampleStream::kSobolBounces; ++bounce) {
    deep_a.next_bounce();
    deep_b.next_bounce();
  }
  CHECK(deep_a.get_2d(Slot::bsdf_direction) == deep_b.get_2d(Slot::bsdf_direction));
}

TEST_CASE("sampling: 64 Owen-Sobol points form a (0,2)-net, so the byte-table Sobol dimension is right", "[unit][sampling]") {
  // x is scrambled van der Corput, y Sobol's second dimension from the byte
  // tables: any wrong table entry breaks some elementary interval.
  for (std::uint32_t seed : {3u, 91u}) {
    for (int a = 0; a <= 6; ++a) {
      const int columns = 1 << a, rows = 1 << (6 - a);
      std::vector<int> counts(64, 0);
      for (std::uint32_t i = 0; i < 64; ++i) {
        const glm::vec2 p = owen_sobol_2d(i, seed);
        REQUIRE(first_of_owen_sobol(i, seed) == p.x);
        ++counts[static_cast<std::size_t>(static_cast<int>(p.y * static_cast<float>(rows)) * columns +
                                          static_cast<int>(p.x * static_cast<float>(columns)))];
      }
      for (int count : counts) REQUIRE(count == 1);
    }
  }
}

// KHR_materials_clearcoat: f = base (1 - c F(n.v)) + c F(n.v) D V with the coat's own GGX lobe.
TEST_CASE("bsdf: clearcoat 0 gives exactly the uncoated BSDF", "[unit][bsdf]") {
  Pcg32 rng(5, 17);
  for (int trial = 0; trial < 300; ++trial) {
    const GltfBsdf plain{glm::vec3(rng.next_float(), rng.next_float(), rng.next_float()), rng.next_float(),
                         rng.next_float()};
    GltfBsdf uncoated = plain;
    uncoated.clearcoat_roughness = rng.next_float();  // without a coat its roughness must not matter
    const glm::vec3 wo = sample_cosine_hemisphere(rng.next_2d());
    const glm::vec3 wi = sample_cosine_hemisphere(rng.next_2d());
    REQUIRE(uncoated.eval_cos(wo, wi) == plain.eval_cos(wo, wi));
    REQUIRE(uncoated.pdf(wo, wi) == plain.pdf(wo, wi));
    const glm::vec2 u = rng.next_2d();
    const ShadingBsdf a(uncoated, wo), b(plain, wo);
    const GltfBsdf::Sample sa = a.sample(u), sb = b.sample(u);
    REQUIRE(sa.wi == sb.wi);
    REQUIRE(sa.weight == sb.weight);
    REQUIRE(sa.pdf == sb.pdf);
    REQUIRE(a.evaluate(wi).f_cos == b.evaluate(wi).f_cos);
    REQUIRE(a.evaluate(wi).diffuse_f_cos == b.evaluate(wi).diffuse_f_cos);
  }
}

TEST_CASE("bsdf: a clear coat creates no energy and its sampling matches its pdf", "[unit][bsdf]") {
  for (float coat_roughness : {0.03f, 0.3f, 1.0f})
    for (float theta : {0.0f, 0.8f, 1.4f}) {
      // A white base reflects everything; the coat may only redistribute (and lose) it.
      GltfBsdf white{glm::vec3(1.0f), 0.0f, 0.5f, 1.0f, coat_roughness};
      const glm::vec3 wo = direction_from_angle(theta);
      const float albedo = albedo_sampled(white, wo).x;
      INFO("coat roughness " << coat_roughness << " theta " << theta << " albedo " << albedo);
      REQUIRE(albedo <= 1.01f);
      REQUIRE(albedo > 0.6f);  // the base loses c F(n.v), a rough coat returns only part of it
      // Black base: only the coat's c F(n.v) D V (and the base's own 4% layer under it).
      const GltfBsdf black{glm::vec3(0.0f), 0.0f, 0.5f, 1.0f, coat_roughness};
      const float coat_only = albedo_sampled(black, wo).x;
      const float m = 1.0f - wo.z, fresnel = 0.04f + 0.96f * m * m * m * m * m;
      REQUIRE(coat_only > 0.3f * fresnel);
      REQUIRE(coat_only < fresnel + (1.0f - fresnel) * 0.25f);
    }
  // Lobes wide enough for uniform integration: the sampled mean of f cos / pdf is the
  // albedo, and pdf integrates to the share of samples above the horizon.
  Pcg32 rng(23, 1);
  for (float coat_roughness : {0.35f, 0.7f})
    for (float clearcoat : {0.5f, 1.0f}) {
      const GltfBsdf bsdf{glm::vec3(0.8f, 0.3f, 0.1f), 0.0f, 0.8f, clearcoat, coat_roughness};
      const glm::vec3 wo = direction_from_angle(0.9f);
      glm::vec3 sampled(0.0f);
      const int n = 400000;
      int valid = 0, pdf_mismatches = 0;
      for (int i = 0; i < n; ++i) {
        const GltfBsdf::Sample s = bsdf.sample(wo, rng.next_2d());
        if (s.pdf > 0.0f) {
          sampled += s.weight;
          ++valid;
          if (std::abs(s.pdf - bsdf.pdf(wo, s.wi)) > 1e-5f * s.pdf) ++pdf_mismatches;
        }
      }
      REQUIRE(pdf_mismatches == 0);  // sample() reports the density pdf() gives
      sampled /= static_cast<float>(n);
      const glm::vec3 reference = albedo_uniform(bsdf, wo);
      INFO("coat roughness " << coat_roughness << " clearcoat " << clearcoat);
      REQUIRE(sampled.x == Approx(reference.x).epsilon(0.01));
      REQUIRE(sampled.z == Approx(reference.z).epsilon(0.02));
      REQUIRE(pdf_over_hemisphere(bsdf, wo) == Approx(static_cast<double>(valid) / n).epsilon(0.01));
    }
}

TEST_CASE("bsdf: a smooth coat puts a sharp highlight over a rough base, ShadingBsdf agrees", "[unit][bsdf]") {
  const GltfBsdf base{glm::vec3(0.5f, 0.02f, 0.01f), 0.0f, 0.44f};
  GltfBsdf coated = base;
  coated.clearcoat = 1.0f;
  coated.clearcoat_roughness = 0.03f;
  const glm::vec3 wo = direction_from_angle(0.5f);
  const glm::vec3 mirror(-wo.x, -wo.y, wo.z);
  const glm::vec3 off_mirror = direction_from_angle(-0.7f);
  // At the mirror direction the coat's narrow lobe dominates; away from it the base shows, a little darker.
  REQUIRE(coated.eval_cos(wo, mirror).y > 20.0f * base.eval_cos(wo, mirror).y);
  REQUIRE(coated.eval_cos(wo, off_mirror).x < base.eval_cos(wo, off_mirror).x);
  REQUIRE(coated.eval_cos(wo, off_mirror).x > 0.9f * base.eval_cos(wo, off_mirror).x);
  Pcg32 rng(31, 7);
  for (int trial = 0; trial < 500; ++trial) {
    const GltfBsdf bsdf{glm::vec3(rng.next_float(), rng.next_float(), rng.next_float()), rng.next_float(),
                        rng.next_float(), rng.next_float(), rng.next_float()};
    const glm::vec3 o = sample_cosine_hemisphere(rng.next_2d());
    const glm::vec3 i = sample_cosine_hemisphere(rng.next_2d());
    const ShadingBsdf at_point(bsdf, o);
    const ShadingBsdf::Evaluation evaluation = at_point.evaluate(i);
    REQUIRE(evaluation.f_cos.x == Approx(bsdf.eval_cos(o, i).x).epsilon(1e-5).margin(1e-7));
    REQUIRE(evaluation.pdf == Approx(bsdf.pdf(o, i)).epsilon(1e-5).margin(1e-7));
    const glm::vec2 u = rng.next_2d();
    REQUIRE(at_point.sample(u).wi == bsdf.sample(o, u).wi);
  }
}

TEST_CASE("bsdf: a clear coat with its own (tilted) normal samples what it evaluates", "[unit][bsdf]") {
  Pcg32 rng(29, 3);
  GltfBsdf bsdf{glm::vec3(0.7f, 0.5f, 0.2f), 0.0f, 0.7f, 1.0f, 0.4f};
  bsdf.coat_normal = glm::normalize(glm::vec3(0.35f, -0.2f, 1.0f));
  for (float theta : {0.3f, 1.1f}) {
    const glm::vec3 wo = direction_from_angle(theta);
    const ShadingBsdf at_point(bsdf, wo);
    glm::vec3 sampled(0.0f);
    const int n = 400000;
    int valid = 0, mismatches = 0;
    for (int i = 0; i < n; ++i) {
      const glm::vec2 u = rng.next_2d();
      const GltfBsdf::Sample s = bsdf.sample(wo, u);
      if (at_point.sample(u).wi != s.wi) ++mismatches;
      if (s.pdf > 0.0f) {
        sampled += s.weight;
        ++valid;
        if (std::abs(at_point.evaluate(s.wi).pdf - s.pdf) > 1e-4f * s.pdf) ++mismatches;
      }
    }
    INFO("theta " << theta);
    REQUIRE(mismatches == 0);
    const glm::vec3 reference = albedo_uniform(bsdf, wo);
    sampled /= static_cast<float>(n);
    REQUIRE(sampled.x <= 1.01f);
    REQUIRE(sampled.x == Approx(reference.x).epsilon(0.01));
    double total = 0.0;
    const int m = 400;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const float z = (static_cast<float>(i) + 0.5f) / static_cast<float>(m);
        const float phi = 2.0f * kPi * (static_cast<float>(j) + 0.5f) / static_cast<float>(m);
        const float r = std::sqrt(1.0f - z * z);
        total += bsdf.pdf(wo, {r * std::cos(phi), r * std::sin(phi), z});
      }
    REQUIRE(total * 2.0 * kPi / (m * m) == Approx(static_cast<double>(valid) / n).epsilon(0.01));
  }
}
