// Random numbers and sample warps for the renderer. Every random stream derives
// from (seed, frame, pixel, sample), so pixels never depend on thread scheduling.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace camanim::render {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInvPi = 0.31830988618379067154f;

// SplitMix64 finaliser: a strong 64-bit mix for deriving stream seeds.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// PCG32 (O'Neill): small, fast and statistically sound for Monte Carlo.
class Pcg32 {
 public:
  Pcg32(std::uint64_t seed, std::uint64_t stream) : state_(0), increment_((stream << 1u) | 1u) {
    next_u32();
    state_ += seed;
    next_u32();
  }
  std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + increment_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rotation = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rotation) | (xorshifted << ((-rotation) & 31u));
  }
  // Uniform in [0, 1): 24 random bits, so 1.0f is never returned.
  float next_float() { return static_cast<float>(next_u32() >> 8) * 0x1p-24f; }
  glm::vec2 next_2d() {
    const float a = next_float();
    return {a, next_float()};
  }

 private:
  std::uint64_t state_;
  std::uint64_t increment_;
};

// A stream seed for one pixel of one frame.
inline std::uint64_t pixel_seed(std::uint64_t seed, int frame, int x, int y) {
  const std::uint64_t pixel = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32) |
                              static_cast<std::uint32_t>(x);
  const std::uint64_t a = mix64(seed ^ mix64(static_cast<std::uint64_t>(frame) + 0x51ed2705ULL));
  return mix64(a ^ mix64(pixel));
}

// The independent generator for one camera sample of one pixel of one frame.
inline Pcg32 sample_rng(std::uint64_t seed, int frame, int x, int y, int sample) {
  return Pcg32(pixel_seed(seed, frame, x, y), mix64(static_cast<std::uint64_t>(sample) + 0x632be59bd9b4e019ULL));
}

// Scrambling seeds of one pixel: a shuffle and two Owen scrambles per stratified pair.
struct PixelScrambles {
  static constexpr int kPairs = 8;
  std::array<std::array<std::uint32_t, 3>, kPairs> seeds{};
  PixelScrambles(std::uint64_t seed, int frame, int x, int y);
};

// The point `index` of a 2D Owen-scrambled Sobol (0,2)-sequence with the given
// shuffle and scramble seeds (Burley 2020, "Practical hash-based Owen scrambling"):
// any power-of-two prefix of a pixel's samples is stratified in both dimensions and
// in every elementary interval.
glm::vec2 owen_sobol_2d(std::uint32_t index, const std::array<std::uint32_t, 3>& seeds);
glm::vec2 owen_sobol_2d(std::uint32_t index, std::uint32_t seed);  // seeds derived from one

// Random numbers for one camera sample. The first PixelScrambles::kPairs 2D draws
// (pixel filter, lens, then the first bounces' light and BSDF directions) come from
// their own shuffled Owen-Sobol sequence, so the samples of a pixel cover each pair's
// square evenly; 1D draws and later pairs come from PCG32. Everything derives from
// (seed, frame, pixel, sample), so pixels never depend on scheduling.
class SampleStream {
 public:
  SampleStream(std::uint64_t seed, int frame, int x, int y, int sample, const PixelScrambles& scrambles)
      : rng_(sample_rng(seed, frame, x, y, sample)), scrambles_(&scrambles), sample_(static_cast<std::uint32_t>(sample)) {}
  float next_float() { return rng_.next_float(); }
  glm::vec2 next_2d() {
    if (pair_ >= PixelScrambles::kPairs) return rng_.next_2d();
    return owen_sobol_2d(sample_, scrambles_->seeds[static_cast<std::size_t>(pair_++)]);
  }

 private:
  Pcg32 rng_;
  const PixelScrambles* scrambles_;
  std::uint32_t sample_;
  int pair_ = 0;
};

// An orthonormal basis around a unit normal (Duff et al. 2017, branchless).
struct Frame {
  glm::vec3 tangent, bitangent, normal;
  static Frame from_normal(const glm::vec3& n) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    return {{1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
  }
  glm::vec3 to_world(const glm::vec3& v) const { return v.x * tangent + v.y * bitangent + v.z * normal; }
  glm::vec3 to_local(const glm::vec3& v) const {
    return {glm::dot(v, tangent), glm::dot(v, bitangent), glm::dot(v, normal)};
  }
};

// Shirley-Chiu concentric map from the unit square to the unit disk.
inline glm::vec2 sample_disk(glm::vec2 u) {
  const glm::vec2 offset = 2.0f * u - 1.0f;
  if (offset.x == 0.0f && offset.y == 0.0f) return {0.0f, 0.0f};
  float r, theta;
  if (std::abs(offset.x) > std::abs(offset.y)) {
    r = offset.x;
    theta = 0.25f * kPi * (offset.y / offset.x);
  } else {
    r = offset.y;
    theta = 0.5f * kPi - 0.25f * kPi * (offset.x / offset.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

// Cosine-weighted direction about +Z; pdf = cos(theta) / pi.
inline glm::vec3 sample_cosine_hemisphere(glm::vec2 u) {
  const glm::vec2 d = sample_disk(u);
  return {d.x, d.y, std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y))};
}

// Uniform direction on the sphere; pdf = 1 / (4 pi).
inline glm::vec3 sample_sphere(glm::vec2 u) {
  const float z = 1.0f - 2.0f * u.x;
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Uniform point on a triangle as barycentrics (b1, b2) (Heitz 2019's warp-free form).
inline glm::vec2 sample_triangle(glm::vec2 u) {
  if (u.x < u.y) return {u.x / 2.0f, u.y - u.x / 2.0f};
  return {u.x - u.y / 2.0f, u.y / 2.0f};
}

inline float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

// Power heuristic (beta = 2) for multiple importance sampling.
inline float power_heuristic(float pdf_a, float pdf_b) {
  const float a = pdf_a * pdf_a;
  const float b = pdf_b * pdf_b;
  return a + b > 0.0f ? a / (a + b) : 0.0f;
}

// Pixel filter importance sampling: maps u in [0,1) to an offset in
// [-radius, radius] distributed like a 1D Blackman-Harris window, so each
// sample carries weight one and stays inside its own pixel's estimate.
class FilterSampler {
 public:
  static constexpr float kRadius = 1.5f;
  FilterSampler();
  float sample(float u) const;
  glm::vec2 sample(glm::vec2 u) const { return {sample(u.x), sample(u.y)}; }

 private:
  static constexpr int kTableSize = 256;
  std::array<float, kTableSize + 1> inverse_cdf_{};
};

}  // namespace camanim::render
