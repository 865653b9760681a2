#include "camanim/render/sampling.hpp"

#include <algorithm>
#include <vector>

namespace camanim::render {

namespace {

// 4-term Blackman-Harris window over [-radius, radius] (the filter Cycles uses, 1.5 px wide here).
double blackman_harris(double x, double radius) {
  const double t = (x + radius) / (2.0 * radius);  // 0..1
  const double two_pi_t = 2.0 * 3.14159265358979323846 * t;
  return 0.35875 - 0.48829 * std::cos(two_pi_t) + 0.14128 * std::cos(2 * two_pi_t) -
         0.01168 * std::cos(3 * two_pi_t);
}

}  // namespace

FilterSampler::FilterSampler() {
  constexpr int kFine = 4096;
  std::vector<double> cdf(kFine + 1, 0.0);
  for (int i = 0; i < kFine; ++i) {
    const double x = -kRadius + 2.0 * kRadius * (i + 0.5) / kFine;
    cdf[static_cast<std::size_t>(i) + 1] = cdf[static_cast<std::size_t>(i)] + blackman_harris(x, kRadius);
  }
  for (double& value : cdf) value /= cdf.back();
  for (int k = 0; k <= kTableSize; ++k) {
    const double target = static_cast<double>(k) / kTableSize;
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
    const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - cdf.begin()));
    const double lo = cdf[index - 1], hi = cdf[std::min(index, cdf.size() - 1)];
    const double fraction = hi > lo ? (target - lo) / (hi - lo) : 0.0;
    const double x = -kRadius + 2.0 * kRadius * (static_cast<double>(index - 1) + fraction) / kFine;
    inverse_cdf_[static_cast<std::size_t>(k)] = static_cast<float>(x);
  }
  inverse_cdf_[0] = -kRadius;
  inverse_cdf_[kTableSize] = kRadius;
}

namespace {

// The byte swap is one instruction; three mask steps reverse the bits within each byte.
std::uint32_t reverse_bits(std::uint32_t x) {
  x = __builtin_bswap32(x);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  return ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
}

// Laine and Karras' hash-based permutation: each bit depends only on lower bits.
std::uint32_t laine_karras(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Owen scrambling of a base-2 fraction (its bits reversed, so higher bits decide lower).
std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits(laine_karras(reverse_bits(x), seed));
}

// Sobol's second dimension (the Pascal-matrix generator) for each byte of the
// index, so a 32-bit index costs four lookups instead of a loop over its bits.
struct SobolSecondDimension {
  std::array<std::array<std::uint32_t, 256>, 4> table{};
  SobolSecondDimension() {
    for (std::size_t byte = 0; byte < 4; ++byte)
      for (std::uint32_t value = 0; value < 256; ++value) {
        std::uint32_t result = 0, v = 1u << 31;
        for (std::uint32_t bit = 0; bit < 8 * byte; ++bit) v ^= v >> 1;  // the generator column of bit 8 byte
        for (std::uint32_t index = value; index != 0; index >>= 1, v ^= v >> 1)
          if (index & 1u) result ^= v;
        table[byte][value] = result;
      }
  }
  std::uint32_t operator()(std::uint32_t index) const {
    return table[0][index & 0xffu] ^ table[1][(index >> 8) & 0xffu] ^ table[2][(index >> 16) & 0xffu] ^ table[3][index >> 24];
  }
};

const SobolSecondDimension kSobolSecondDimension;

// Burley's hash_combine: cheap, enough to separate the seeds of one dimension's three scrambles.
std::uint32_t combine(std::uint32_t seed, std::uint32_t value) {
  return seed ^ (value + 0x9e3779b9u + (seed << 6) + (seed >> 2));
}

// The index shuffled by an Owen scramble of its own, so that different
// dimension pairs visit the same points in decorrelated orders.
std::uint32_t shuffled_index(std::uint32_t index, std::uint32_t seed) { return nested_uniform_scramble(index, combine(seed, 0)); }

float to_unit(std::uint32_t fraction) { return static_cast<float>(fraction >> 8) * 0x1p-24f; }

}  // namespace

// Dimension 0 is the van der Corput sequence reverse_bits(i); scrambling it is
// reverse_bits(laine_karras(reverse_bits(reverse_bits(i)))), so one reversal suffices.
float first_of_owen_sobol(std::uint32_t index, std::uint32_t seed) {
  return to_unit(reverse_bits(laine_karras(shuffled_index(index, seed), combine(seed, 1))));
}

glm::vec2 owen_sobol_2d(std::uint32_t index, std::uint32_t seed) {
  const std::uint32_t shuffled = shuffled_index(index, seed);
  const std::uint32_t x = reverse_bits(laine_karras(shuffled, combine(seed, 1)));
  const std::uint32_t y = nested_uniform_scramble(kSobolSecondDimension(shuffled), combine(seed, 2));
  return {to_unit(x), to_unit(y)};
}


}  // namespace camanim::render
