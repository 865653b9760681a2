// Image decoding to RGBA8: channel expansion, bit-depth conversion, unassociated
// alpha and clean errors. PNGs written by tests/scene/data/make_test_files.py.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "camanim/base/errors.hpp"
#include "camanim/image/image_decode.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

fs::path data_file(const char* name) { return fs::path(CAMANIM_TEST_DATA) / "scene" / "data" / name; }

}  // namespace

TEST_CASE("scene: image decode keeps RGBA8 texels exactly, row 0 at the top, alpha unassociated", "[unit]") {
  const camanim::TextureImage image = camanim::read_texture_file(data_file("rgba8.png"));
  REQUIRE(image.width == 2);
  REQUIRE(image.height == 2);
  CHECK(image.rgba == std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 255, 255, 255, 0});
  CHECK(image.name == data_file("rgba8.png").string());
}

TEST_CASE("scene: image decode expands grey, grey+alpha and 16-bit RGB to RGBA8", "[unit]") {
  CHECK(camanim::read_texture_file(data_file("grey8.png")).rgba ==
        std::vector<std::uint8_t>{10, 10, 10, 255, 200, 200, 200, 255});
  CHECK(camanim::read_texture_file(data_file("grey_alpha8.png")).rgba == std::vector<std::uint8_t>{100, 100, 100, 50});
  // (65535, 32896, 0) / 257 = (255, 128, 0)
  CHECK(camanim::read_texture_file(data_file("rgb16.png")).rgba == std::vector<std::uint8_t>{255, 128, 0, 255});
}

TEST_CASE("scene: image decode refuses bad data with a one-line InputError", "[unit]") {
  const std::vector<std::uint8_t> garbage{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
  auto message_of = [](auto&& call) {
    try {
      call();
    } catch (const camanim::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string bad = message_of([&] { camanim::decode_texture(garbage, "bad.png"); });
  CHECK_THAT(bad, Contains("bad.png") && Contains("cannot decode"));
  CHECK(bad.find('\n') == std::string::npos);
  CHECK_THAT(message_of([&] { camanim::decode_texture({}, "empty.png"); }), Contains("empty.png") && Contains("empty"));
  // A truncated PNG: the signature and header only.
  const camanim::TextureImage good = camanim::read_texture_file(data_file("rgba8.png"));
  (void)good;
  std::vector<std::uint8_t> truncated;
  {
    std::FILE* f = std::fopen(data_file("rgba8.png").c_str(), "rb");
    REQUIRE(f != nullptr);
    truncated.resize(40);
    truncated.resize(std::fread(truncated.data(), 1, truncated.size(), f));
    std::fclose(f);
  }
  const std::string cut = message_of([&] { camanim::decode_texture(truncated, "cut.png"); });
  CHECK_THAT(cut, Contains("cut.png"));
  CHECK(cut.find('\n') == std::string::npos);
  CHECK_THAT(message_of([&] { camanim::read_texture_file(data_file("nothing-here.png")); }),
             Contains("nothing-here.png"));
}
