// Text helpers behind every message: counts in the right number, one-line
// library errors, "did you mean" suggestions.
#include <catch2/catch.hpp>

#include <array>
#include <string_view>

#include "camanim/base/text.hpp"

using namespace camanim;

TEST_CASE("text: counts take the noun in the right number", "[unit]") {
  CHECK(count_of(0, "frame") == "0 frames");
  CHECK(count_of(1, "frame") == "1 frame");
  CHECK(count_of(2, "scene") == "2 scenes");
  CHECK(count_of(1, "BVH build") == "1 BVH build");
}

TEST_CASE("text: first_line keeps the first non-empty line without trailing blanks", "[unit]") {
  CHECK(first_line("\n  \nlibpng error: bad CRC  \nsecond line") == "libpng error: bad CRC");
  CHECK(first_line("", "unknown error") == "unknown error");
}

TEST_CASE("text: closest_match suggests within two edits only", "[unit]") {
  constexpr std::array<std::string_view, 3> options{"--fps", "--frames", "--format"};
  CHECK(closest_match("--fsp", options) == "--fps");
  CHECK(closest_match("--xyzzy", options).empty());
}
