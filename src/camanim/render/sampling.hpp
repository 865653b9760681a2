// Random numbers and sample warps for the renderer. Every random stream derives
// from (seed, frame, pixel, sample), so pixels never depend on thread scheduling.
#pragma once

#include <algorithm>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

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

// The random numbers a camera sample draws at each bounce. Every bounce has the
// same slots, and slot k of bounce b is the same Sobol dimension for every sample
// of a pixel: stratification across a pixel's samples needs each purpose to keep
// its own dimension, whatever the path did before.
enum class Slot : std::uint8_t {
  light_select,      // 1D: which punctual light
  emitter_select,    // 1D: which emissive triangle
  emitter_point,     // 2D: where on it
  environment_point, // 2D: environment direction (a map's importance, or cosine-weighted for a smooth sky)
  // Unused since the lobe is chosen by bsdf_direction's first number; kept so that
  // the slots after it keep their Sobol dimensions (preview and ao pixels).
  bsdf_lobe,
  bsdf_direction,    // 2D: the scattered direction
  roulette,          // 1D: Russian roulette
  occlusion,         // 2D: ambient-occlusion direction (preview, ao)
  count
};

// The point `index` of a 2D Owen-scrambled Sobol (0,2)-sequence for one
// dimension pair, shuffled and scrambled by `seed` (Burley 2020, "Practical
// hash-based Owen scrambling"): every power-of-two prefix of a pixel's samples
// is stratified in both dimensions and in every elementary interval, and pairs
// with different seeds are decorrelated. first_of_owen_sobol is its x alone.
glm::vec2 owen_sobol_2d(std::uint32_t index, std::uint32_t seed);
float first_of_owen_sobol(std::uint32_t index, std::uint32_t seed);

// What every sample of one pixel of one frame shares: its scramble hash and the
// seed of its PCG32 fallback streams (computed once per pixel, not per sample).
struct PixelSampler {
  std::uint64_t seed = 0;  // pixel_seed(seed, frame, x, y)
  std::uint32_t hash = 0;  // scrambles the pixel's Sobol dimensions
  PixelSampler() = default;
  PixelSampler(std::uint64_t render_seed, int frame, int x, int y)
      : seed(pixel_seed(render_seed, frame, x, y)), hash(static_cast<std::uint32_t>(seed >> 32)) {}
};

// Random numbers for one camera sample: the pixel filter, the lens, then for each
// bounce every Slot, all from Owen-scrambled Sobol points with a seed per
// (pixel, dimension), so a pixel's samples cover each dimension evenly. Bounces
// past kSobolBounces take PCG32 numbers (their contribution is small). Everything
// derives from (seed, frame, pixel, sample), so pixels never depend on scheduling.
class SampleStream {
 public:
  static constexpr int kSobolBounces = 32;
  static constexpr std::uint32_t kTimeDimension = 0x10000u;

  SampleStream(const PixelSampler& pixel, int sample) : pixel_(&pixel), sample_(static_cast<std::uint32_t>(sample)) {}

  glm::vec2 pixel_filter() const { return owen_sobol_2d(sample_, dimension_seed(0)); }
  glm::vec2 lens() const { return owen_sobol_2d(sample_, dimension_seed(1)); }
  // The time within the shutter (motion blur): its own dimension, far past the
  // bounces' (2 .. 2 + kSobolBounces * Slot::count), so no other number moves.
  float time() const { return first_of_owen_sobol(sample_, dimension_seed(kTimeDimension)); }

  // Moves on to the slots of the next bounce (the first bounce needs no call).
  void next_bounce() { ++bounce_; }
  int bounce() const { return bounce_; }

  float get_1d(Slot slot) {
    if (bounce_ >= kSobolBounces) return fallback().next_float();
    return first_of_owen_sobol(sample_, dimension_seed(slot_index(slot)));
  }
  glm::vec2 get_2d(Slot slot) {
    if (bounce_ >= kSobolBounces) return fallback().next_2d();
    return owen_sobol_2d(sample_, dimension_seed(slot_index(slot)));
  }

 private:
  std::uint32_t slot_index(Slot slot) const {
    return 2u + static_cast<std::uint32_t>(bounce_) * static_cast<std::uint32_t>(Slot::count) + static_cast<std::uint32_t>(slot);
  }
  // A well-mixed seed per (pixel, dimension): the Murmur3 finaliser of their combination.
  std::uint32_t dimension_seed(std::uint32_t dimension) const {
    std::uint32_t h = pixel_->hash ^ (dimension * 0x9e3779b9u + 0x7f4a7c15u);
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    return h ^ (h >> 16);
  }
  Pcg32& fallback() {
    if (!fallback_) fallback_.emplace(pixel_->seed, mix64(static_cast<std::uint64_t>(sample_) + 0x632be59bd9b4e019ULL));
    return *fallback_;
  }

  const PixelSampler* pixel_;
  std::uint32_t sample_;
  int bounce_ = 0;
  std::optional<Pcg32> fallback_;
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
inline float max_component(const glm::vec3& c) { return std::max(c.x, std::max(c.y, c.z)); }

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
  // Inline: it runs twice for every camera sample.
  float sample(float u) const {
    const float position = u * kTableSize;
    const int index = std::min(kTableSize - 1, static_cast<int>(position));
    const float fraction = position - static_cast<float>(index);
    const auto k = static_cast<std::size_t>(index);
    return inverse_cdf_[k] + fraction * (inverse_cdf_[k + 1] - inverse_cdf_[k]);
  }
  glm::vec2 sample(glm::vec2 u) const { return {sample(u.x), sample(u.y)}; }

 private:
  static constexpr int kTableSize = 256;
  std::array<float, kTableSize + 1> inverse_cdf_{};
};

}  // namespace camanim::render
