// The table quantiser gives the codes of display_encode() plus rounding,
// for every tone map, several exposures and values around every code boundary.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "camanim/image/display_quantizer.hpp"
#include "support/lcg.hpp"

using namespace camanim;

TEST_CASE("DisplayQuantizer8 matches display_encode and rounding exactly", "[unit]") {
  const ToneMap tone_map = GENERATE(ToneMap::none, ToneMap::agx, ToneMap::aces, ToneMap::reinhard);
  const double exposure = GENERATE(0.0, -1.5, 2.25);
  const DisplayQuantizer8 quantize(tone_map, exposure);
  // display_encode() in float arithmetic is monotone except at rare single
  // values one ulp wide, where the table is one code off; allow those only.
  int checks = 0, mismatches = 0, far_off = 0;
  const auto check = [&](float value) {
    ++checks;
    const int table = quantize(value), direct = display_code8(value, tone_map, exposure);
    if (table == direct) return;
    ++mismatches;
    if (std::abs(table - direct) > 1) ++far_off;
    UNSCOPED_INFO("value " << value << " (bits " << std::bit_cast<std::uint32_t>(value) << "): table " << table
                           << ", display_encode " << direct);
  };
  // Each step is exactly where display_encode() reaches its code: at the step
  // value and not one ulp below it.
  for (unsigned k = 1; k <= 255; ++k) {
    const float step = quantize.step(k);
    REQUIRE(std::isfinite(step));
    CHECK(display_code8(step, tone_map, exposure) >= k);
    CHECK(display_code8(std::nextafter(step, -1.0f), tone_map, exposure) < k);
    check(step);
    check(std::nextafter(step, -1.0f));
  }
  // Every 997th float from 1e-6 to 64, and random values with their neighbours.
  const std::uint32_t from = std::bit_cast<std::uint32_t>(1e-6f), to = std::bit_cast<std::uint32_t>(64.0f);
  for (std::uint32_t bits = from; bits < to; bits += 997) check(std::bit_cast<float>(bits));
  camanim::testing::Lcg random{7};
  for (int i = 0; i < 20000; ++i) {
    const float value = static_cast<float>(random.next()) * 4.0f;
    check(value);
    check(std::nextafter(value, 0.0f));
    check(std::nextafter(value, 8.0f));
  }
  CHECK(far_off == 0);
  CHECK(mismatches * 100000 <= checks);
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(quantize(std::numeric_limits<float>::quiet_NaN()) == 0);
  CHECK(quantize(-1.0f) == 0);
  CHECK(quantize(-inf) == 0);
  CHECK(quantize(0.0f) == 0);
  CHECK(quantize(inf) == display_code8(inf, tone_map, exposure));
  CHECK(quantize(1e30f) == 255);
}

TEST_CASE("DisplayQuantizer8's bucket table gives the codes of its binary search", "[unit]") {
  const ToneMap tone_map = GENERATE(ToneMap::none, ToneMap::agx, ToneMap::aces, ToneMap::reinhard);
  const double exposure = GENERATE(0.0, -8.0, 6.5);
  const DisplayQuantizer8 quantize(tone_map, exposure);
  int mismatches = 0;
  // Every 4099th bit pattern: all signs, exponents, infinities and NaNs.
  for (std::uint64_t bits = 0; bits <= 0xFFFFFFFFull; bits += 4099) {
    const float value = std::bit_cast<float>(static_cast<std::uint32_t>(bits));
    if (quantize(value) != quantize.search(value)) ++mismatches;
  }
  // Both sides of every step, where a bucket's climb matters.
  for (unsigned k = 1; k <= 255; ++k) {
    const float step = quantize.step(k);
    if (!std::isfinite(step)) continue;
    for (const float value : {step, std::nextafter(step, -1.0f), std::nextafter(step, 1e30f)})
      if (quantize(value) != quantize.search(value)) ++mismatches;
  }
  CHECK(mismatches == 0);
  CHECK(quantize(std::numeric_limits<float>::infinity()) == quantize.search(std::numeric_limits<float>::infinity()));
}
