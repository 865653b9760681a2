// Frame output: display transform values, round trips through every format
// (read back with OpenImageIO directly), metadata, AOVs and atomic writes.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include "camanim/base/errors.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/image/srgb.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

// A fresh empty directory, removed with its contents afterwards.

std::vector<std::string> names_in(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(directory))
    names.push_back(fs::relative(entry.path(), directory).string());
  std::sort(names.begin(), names.end());
  return names;
}

FrameBuffer flat_frame(int width, int height, float r, float g, float b, float a) {
  FrameBuffer buffer;
  buffer.width = width;
  buffer.height = height;
  for (int i = 0; i < width * height; ++i) buffer.rgba.insert(buffer.rgba.end(), {r, g, b, a});
  return buffer;
}

FrameMetadata example_metadata() {
  FrameMetadata metadata;
  metadata.frame = 11;
  metadata.time = 0.4583333333333333;
  metadata.fps = 24.0;
  metadata.position = {1.5, -2.25, 10.0};
  metadata.rotation_xyzw = {0.0, 0.3826834323650898, 0.0, 0.9238795325112867};
  metadata.vfov_degrees = 40.0;
  metadata.fingerprint = "0123456789abcdef";
  metadata.settings = "spp=4 size=4x2\nsecond line";
  return metadata;
}

struct ReadBack {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;  // interleaved, converted to float by OIIO
};

ReadBack read_back(const fs::path& file, OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(file.string());
  REQUIRE(in);
  ReadBack result;
  result.spec = in->spec();
  const std::size_t count = static_cast<std::size_t>(result.spec.width) *
                            static_cast<std::size_t>(result.spec.height) *
                            static_cast<std::size_t>(result.spec.nchannels);
  result.pixels.resize(count);
  if (type == OIIO::TypeDesc::FLOAT) {
    REQUIRE(in->read_image(0, 0, 0, result.spec.nchannels, OIIO::TypeDesc::FLOAT, result.pixels.data()));
  }
  return result;
}

// Integer pixel values as stored (8 or 16 bits), without float conversion and
// without OIIO's default premultiplication of PNG/TIFF colour by alpha on read.
std::vector<unsigned> read_integers(const fs::path& file, int bits) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(file.string(), &config);
  REQUIRE(in);
  const OIIO::ImageSpec& spec = in->spec();
  const std::size_t count = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                            static_cast<std::size_t>(spec.nchannels);
  std::vector<unsigned> values(count);
  if (bits == 16) {
    std::vector<std::uint16_t> raw(count);
    REQUIRE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, raw.data()));
    std::copy(raw.begin(), raw.end(), values.begin());
  } else {
    std::vector<std::uint8_t> raw(count);
    REQUIRE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data()));
    std::copy(raw.begin(), raw.end(), values.begin());
  }
  return values;
}

std::string file_bytes(const fs::path& file) {
  std::ifstream stream(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

double reference_srgb(double y) { return y <= 0.0031308 ? 12.92 * y : 1.055 * std::pow(y, 1.0 / 2.4) - 0.055; }

OutputSettings no_tone_map(int bits = 0) {
  OutputSettings settings;
  settings.tone_map = ToneMap::none;
  settings.bits = bits;
  return settings;
}

}  // namespace

TEST_CASE("image: tone map names round trip through the table", "[unit][image]") {
  for (const ToneMapInfo& info : kToneMaps) {
    CHECK(to_string(info.value) == info.name);
    CHECK(parse_tone_map(info.name) == info.value);
    CHECK_FALSE(info.help.empty());
  }
  CHECK_FALSE(parse_tone_map("filmic").has_value());
  CHECK(OutputSettings{}.tone_map == ToneMap::agx);
}

TEST_CASE("image: sRGB OETF and tone maps at known points", "[unit][image]") {
  // The piecewise sRGB curve, not a 2.2 gamma: linear 0.5 encodes to 0.7354 (188/255).
  CHECK(srgb_oetf(0.5f) == Approx(0.735356983).epsilon(1e-6));
  CHECK(std::lround(display_encode(0.5f, ToneMap::none, 0.0) * 255.0f) == 188);
  CHECK(std::lround(display_encode(0.18f, ToneMap::none, 0.0) * 255.0f) == 118);
  CHECK(std::lround(display_encode(0.001f, ToneMap::none, 0.0) * 255.0f) == 3);  // linear segment: 12.92 x
  CHECK(srgb_oetf(0.0031308f) == Approx(0.04045).epsilon(1e-4));                  // the two pieces meet
  CHECK(srgb_oetf(0.0f) == 0.0f);
  CHECK(srgb_oetf(1.0f) == Approx(1.0f));
  CHECK(srgb_oetf(2.0f) == Approx(1.0f));

  CHECK(tone_map_value(3.0f, ToneMap::none) == 1.0f);
  CHECK(tone_map_value(-1.0f, ToneMap::none) == 0.0f);
  CHECK(tone_map_value(1.0f, ToneMap::reinhard) == 0.5f);
  CHECK(tone_map_value(3.0f, ToneMap::reinhard) == 0.75f);
  // Narkowicz at x = 1: (2.51 + 0.03) / (2.43 + 0.59 + 0.14) = 2.54 / 3.16.
  CHECK(tone_map_value(1.0f, ToneMap::aces) == Approx(2.54 / 3.16).epsilon(1e-6));
  CHECK(tone_map_value(0.0f, ToneMap::aces) == 0.0f);
  CHECK(tone_map_value(1e6f, ToneMap::aces) == 1.0f);
  CHECK(tone_map_value(std::numeric_limits<float>::infinity(), ToneMap::aces) == 1.0f);
  CHECK(tone_map_value(std::numeric_limits<float>::infinity(), ToneMap::reinhard) == 1.0f);
  CHECK(display_encode(std::nanf(""), ToneMap::aces, 0.0) == 0.0f);

  // Exposure is a power of two applied before the tone map.
  CHECK(display_encode(0.25f, ToneMap::aces, 1.0) == display_encode(0.5f, ToneMap::aces, 0.0));
  CHECK(display_encode(1.0f, ToneMap::none, -1.0) == display_encode(0.5f, ToneMap::none, 0.0));
}

TEST_CASE("image: 8-bit PNG round trip stores sRGB values, row 0 at the top", "[unit][image]") {
  TempFolder dir;
  FrameBuffer buffer;
  buffer.width = 2;
  buffer.height = 2;
  buffer.rgba = {0.5f, 0.0f, 1.0f, 1.0f,   0.18f, 0.001f, 4.0f, 1.0f,   // top row
                 0.0f, 0.0f, 0.0f, 0.0f,   0.25f, 0.25f, 0.25f, 0.5f};  // bottom: empty, half coverage
  const fs::path file = dir / "frame_0011.png";
  const WriteReport report = write_frame(file, buffer, no_tone_map(), example_metadata());
  CHECK(report.nonfinite_values == 0);
  CHECK(report.files == std::vector<fs::path>{file});

  const std::vector<unsigned> values = read_integers(file, 8);
  REQUIRE(values.size() == 16);
  CHECK(std::vector<unsigned>(values.begin(), values.begin() + 8) ==
        std::vector<unsigned>{188, 0, 255, 255, 118, 3, 255, 255});
  // Unassociated alpha in PNG: (0.25, 0.5) is colour 0.5 at half coverage.
  CHECK(std::vector<unsigned>(values.begin() + 8, values.end()) ==
        std::vector<unsigned>{0, 0, 0, 0, 188, 188, 188, 128});
  CHECK(names_in(dir.path) == std::vector<std::string>{"frame_0011.png"});
}

TEST_CASE("image: 16-bit PNG and TIFF quantise with rounding", "[unit][image]") {
  TempFolder dir;
  const FrameBuffer buffer = flat_frame(3, 2, 0.5f, 0.18f, 0.0f, 1.0f);
  const auto expected = [](double linear) {
    return static_cast<unsigned>(std::lround(reference_srgb(linear) * 65535.0));
  };
  for (const char* name : {"f.png", "f.tif", "f.tiff"}) {
    const fs::path file = dir / name;
    write_frame(file, buffer, no_tone_map(16), example_metadata());
    const std::vector<unsigned> values = read_integers(file, 16);
    REQUIRE(values.size() == 24);
    CHECK(values[0] == expected(0.5));
    CHECK(values[1] == expected(0.18));
    CHECK(values[2] == 0);
    CHECK(values[3] == 65535);
    CHECK(read_back(file).spec.format == OIIO::TypeDesc::UINT16);
  }
  // 8-bit TIFF by default.
  write_frame(dir / "g.tif", buffer, no_tone_map(), example_metadata());
  CHECK(read_back(dir / "g.tif").spec.format == OIIO::TypeDesc::UINT8);
  CHECK(read_integers(dir / "g.tif", 8)[0] == 188);
}

TEST_CASE("image: tone maps and exposure reach the LDR pixels", "[unit][image]") {
  TempFolder dir;
  const FrameBuffer buffer = flat_frame(1, 1, 1.0f, 0.5f, 3.0f, 1.0f);
  OutputSettings settings;
  settings.tone_map = ToneMap::reinhard;
  settings.exposure_ev = 1.0;  // 1, 0.5, 3 become 2, 1, 6 -> 2/3, 1/2, 6/7
  write_frame(dir / "r.png", buffer, settings, example_metadata());
  const auto values = read_integers(dir / "r.png", 8);
  CHECK(values[0] == std::lround(reference_srgb(2.0 / 3.0) * 255.0));
  CHECK(values[1] == std::lround(reference_srgb(0.5) * 255.0));
  CHECK(values[2] == std::lround(reference_srgb(6.0 / 7.0) * 255.0));

  settings = OutputSettings{};
  settings.tone_map = ToneMap::aces;
  write_frame(dir / "a.png", buffer, settings, example_metadata());
  CHECK(read_integers(dir / "a.png", 8)[0] == std::lround(reference_srgb(2.54 / 3.16) * 255.0));
}

TEST_CASE("image: JPEG has no alpha and is close to the sRGB value", "[unit][image]") {
  TempFolder dir;
  const FrameBuffer buffer = flat_frame(16, 16, 0.5f, 0.5f, 0.5f, 0.5f);
  for (const char* name : {"f.jpg", "f.JPEG"}) {
    write_frame(dir / name, buffer, no_tone_map(), example_metadata());
    const ReadBack back = read_back(dir / name);
    CHECK(back.spec.nchannels == 3);
    // No alpha: the frame over black, which is the associated colour itself.
    CHECK(back.pixels[0] * 255.0f == Approx(reference_srgb(0.5) * 255.0).margin(2.0));
  }
  const OutputSettings sixteen = no_tone_map(16);
  CHECK_THROWS_AS(write_frame(dir / "g.jpg", buffer, sixteen, example_metadata()), InputError);
}

TEST_CASE("image: write_alpha=false writes RGB over black", "[unit][image]") {
  TempFolder dir;
  OutputSettings settings = no_tone_map();
  settings.write_alpha = false;
  write_frame(dir / "f.png", flat_frame(1, 1, 0.25f, 0.25f, 0.25f, 0.5f), settings, example_metadata());
  const auto values = read_integers(dir / "f.png", 8);
  CHECK(values == std::vector<unsigned>(3, static_cast<unsigned>(std::lround(reference_srgb(0.25) * 255.0))));
  write_frame(dir / "f.exr", flat_frame(1, 1, 0.25f, 0.25f, 0.25f, 0.5f), settings, example_metadata());
  CHECK(read_back(dir / "f.exr").spec.nchannels == 3);
}

TEST_CASE("image: EXR keeps linear values, exposed but never tone mapped", "[unit][image]") {
  TempFolder dir;
  FrameBuffer buffer;
  buffer.width = 2;
  buffer.height = 1;
  const float third = 1.0f / 3.0f;
  buffer.rgba = {third, 0.1f, 1234.5678f, 1.0f, 1e-7f, 7.25f, 0.0f, 0.5f};

  SECTION("float is bit-exact") {
    OutputSettings settings;  // aces: must not apply to EXR
    settings.bits = 32;
    write_frame(dir / "f.exr", buffer, settings, example_metadata());
    const ReadBack back = read_back(dir / "f.exr");
    CHECK(back.spec.format == OIIO::TypeDesc::FLOAT);
    CHECK(back.spec.channelnames == std::vector<std::string>{"R", "G", "B", "A"});
    CHECK(back.pixels == buffer.rgba);
  }
  SECTION("half (the default) is within half precision") {
    write_frame(dir / "h.exr", buffer, OutputSettings{}, example_metadata());
    const ReadBack back = read_back(dir / "h.exr");
    CHECK(back.spec.format == OIIO::TypeDesc::HALF);
    REQUIRE(back.pixels.size() == buffer.rgba.size());
    for (std::size_t i = 0; i < buffer.rgba.size(); ++i) {
      CHECK(back.pixels[i] == static_cast<float>(half(buffer.rgba[i])));  // round to nearest half
      CHECK(back.pixels[i] == Approx(buffer.rgba[i]).epsilon(1.0 / 1024).margin(1e-7));
    }
  }
  SECTION("exposure scales colour, not alpha") {
    OutputSettings settings;
    settings.bits = 32;
    settings.exposure_ev = -2.0;
    write_frame(dir / "e.exr", buffer, settings, example_metadata());
    const ReadBack back = read_back(dir / "e.exr");
    CHECK(back.pixels[0] == third / 4.0f);
    CHECK(back.pixels[2] == 1234.5678f / 4.0f);
    CHECK(back.pixels[3] == 1.0f);
    CHECK(back.pixels[7] == 0.5f);
    CHECK(back.spec.get_string_attribute("camanim:transform") == "exposure_ev=-2 linear bits=32");
  }
}

TEST_CASE("image: metadata is stored in PNG text chunks and read back", "[unit][image]") {
  TempFolder dir;
  const fs::path file = dir / "frame_0011.png";
  write_frame(file, flat_frame(4, 2, 0.5f, 0.5f, 0.5f, 1.0f), OutputSettings{}, example_metadata());

  // The file itself holds tEXt chunks "keyword\0text", independently of OIIO's reader.
  const std::string bytes = file_bytes(file);
  CHECK(bytes.find(std::string("tEXtcamanim:fingerprint\0", 24) + "0123456789abcdef") != std::string::npos);
  CHECK(bytes.find(std::string("tEXtcamanim:frame\0", 18) + "11") != std::string::npos);

  const auto metadata = read_frame_metadata(file);
  CHECK(metadata.at("camanim:frame") == "11");
  CHECK(metadata.at("camanim:time") == "0.4583333333333333");
  CHECK(metadata.at("camanim:fps") == "24");
  CHECK(metadata.at("camanim:position") == "[1.5, -2.25, 10]");
  CHECK(metadata.at("camanim:rotation") == "[0, 0.3826834323650898, 0, 0.9238795325112867]");
  CHECK(metadata.at("camanim:vfov") == "40");
  CHECK(metadata.at("camanim:fingerprint") == "0123456789abcdef");
  CHECK(metadata.at("camanim:settings") == "spp=4 size=4x2\nsecond line");
  CHECK(metadata.at("camanim:transform") == "exposure_ev=0 tone_map=agx oetf=srgb bits=8");
  CHECK(metadata.at("camanim:version") == CAMANIM_VERSION);
  CHECK(metadata.at("Software") == std::string("camanim ") + CAMANIM_VERSION);
  CHECK(read_frame_fingerprint(file) == std::optional<std::string>("0123456789abcdef"));
}

TEST_CASE("image: metadata and fingerprint read back from EXR, TIFF and JPEG", "[unit][image]") {
  TempFolder dir;
  for (const char* name : {"f.exr", "f.tif", "f.jpg"}) {
    const fs::path file = dir / name;
    write_frame(file, flat_frame(8, 8, 0.5f, 0.5f, 0.5f, 1.0f), OutputSettings{}, example_metadata());
    const auto metadata = read_frame_metadata(file);
    INFO(name);
    CHECK(metadata.at("camanim:frame") == "11");
    CHECK(metadata.at("camanim:position") == "[1.5, -2.25, 10]");
    CHECK(metadata.at("camanim:settings") == "spp=4 size=4x2\nsecond line");  // escaped in TIFF/JPEG
    CHECK(metadata.at("camanim:version") == CAMANIM_VERSION);
    CHECK(read_frame_fingerprint(file) == std::optional<std::string>("0123456789abcdef"));
  }
  const ReadBack exr = read_back(dir / "f.exr");
  CHECK(exr.spec.get_string_attribute("camanim:vfov") == "40");  // a real EXR attribute
}

TEST_CASE("image: read_frame_fingerprint is nullopt for missing, foreign or unmarked files", "[unit][image]") {
  TempFolder dir;
  CHECK_FALSE(read_frame_fingerprint(dir / "missing.png"));
  {
    std::ofstream(dir / "not_an_image.png") << "hello";
  }
  CHECK_FALSE(read_frame_fingerprint(dir / "not_an_image.png"));
  CHECK_FALSE(read_frame_fingerprint(dir.path));  // a directory
  FrameMetadata unmarked = example_metadata();
  unmarked.fingerprint.clear();
  write_frame(dir / "unmarked.png", flat_frame(1, 1, 0, 0, 0, 1), OutputSettings{}, unmarked);
  CHECK_FALSE(read_frame_fingerprint(dir / "unmarked.png"));
}

TEST_CASE("image: non-finite values are counted and written as zero", "[unit][image]") {
  TempFolder dir;
  const float inf = std::numeric_limits<float>::infinity();
  FrameBuffer buffer = flat_frame(2, 1, 0.5f, 0.5f, 0.5f, 1.0f);
  buffer.rgba[0] = std::nanf("");
  buffer.rgba[5] = inf;
  buffer.rgba[6] = -inf;
  buffer.depth = {inf, std::nanf("")};              // +inf is a miss and stays; NaN is zeroed
  buffer.normal = {0, 1, 0, 0, 0, inf};
  OutputSettings settings;
  settings.bits = 32;
  const WriteReport report = write_frame(dir / "f.exr", buffer, settings, example_metadata());
  CHECK(report.nonfinite_values == 3);
  CHECK(report.nonfinite_aov_values == 2);
  const ReadBack back = read_back(dir / "f.exr");
  const std::vector<std::string> expected_channels{"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z"};
  REQUIRE(back.spec.channelnames == expected_channels);
  const auto at = [&](int pixel, int channel) { return back.pixels[static_cast<std::size_t>(pixel * 8 + channel)]; };
  CHECK(at(0, 0) == 0.0f);
  CHECK(at(1, 1) == 0.0f);
  CHECK(at(1, 2) == 0.0f);
  CHECK(at(0, 4) == inf);
  CHECK(at(1, 4) == 0.0f);
  CHECK(at(1, 7) == 0.0f);
  // The caller's buffer is left alone.
  CHECK(std::isnan(buffer.rgba[0]));

  // LDR: a NaN pixel becomes black, not a random byte.
  FrameBuffer ldr = flat_frame(1, 1, std::nanf(""), 0.5f, inf, 1.0f);
  CHECK(write_frame(dir / "f.png", ldr, no_tone_map(), example_metadata()).nonfinite_values == 2);
  CHECK(read_integers(dir / "f.png", 8) == std::vector<unsigned>{0, 188, 0, 255});
}

TEST_CASE("image: AOVs are EXR channels in the same file", "[unit][image]") {
  TempFolder dir;
  FrameBuffer buffer = flat_frame(2, 1, 0.5f, 0.5f, 0.5f, 1.0f);
  buffer.depth = {12.345678f, std::numeric_limits<float>::infinity()};
  buffer.normal = {0.0f, 1.0f, 0.0f, 0.6f, 0.0f, 0.8f};
  buffer.albedo = {0.8f, 0.2f, 0.1f, 0.5f, 0.5f, 0.5f};
  const WriteReport report = write_frame(dir / "f.exr", buffer, OutputSettings{}, example_metadata());
  CHECK(report.files == std::vector<fs::path>{dir / "f.exr"});
  const ReadBack back = read_back(dir / "f.exr");
  const std::vector<std::string> expected{"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z",
                                          "albedo.R", "albedo.G", "albedo.B"};
  REQUIRE(back.spec.channelnames == expected);
  CHECK(back.spec.z_channel == 4);
  CHECK(back.spec.alpha_channel == 3);
  // Depth stays 32-bit float in a half file.
  CHECK(back.spec.channelformat(4) == OIIO::TypeDesc::FLOAT);
  CHECK(back.spec.channelformat(5) == OIIO::TypeDesc::HALF);
  CHECK(back.pixels[4] == 12.345678f);
  CHECK(back.pixels[11 + 4] == std::numeric_limits<float>::infinity());
  CHECK(back.pixels[11 + 5] == Approx(0.6f).epsilon(1e-3));
  CHECK(back.pixels[8] == Approx(0.8f).epsilon(1e-3));
  CHECK(names_in(dir.path) == std::vector<std::string>{"f.exr"});
}

TEST_CASE("image: AOVs of an LDR frame go to EXR files next to it", "[unit][image]") {
  TempFolder dir;
  FrameBuffer buffer = flat_frame(2, 1, 0.5f, 0.5f, 0.5f, 1.0f);
  buffer.depth = {3.5f, std::numeric_limits<float>::infinity()};
  buffer.normal = {0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f};
  buffer.albedo = {0.25f, 0.5f, 0.75f, 1.0f, 1.0f, 1.0f};
  const fs::path file = dir / "out" / "frame_0001.png";
  const WriteReport report = write_frame(file, buffer, OutputSettings{}, example_metadata());
  CHECK(aov_path(file, "depth") == dir / "out" / "frame_0001.depth.exr");
  CHECK(report.files == std::vector<fs::path>{aov_path(file, "depth"), aov_path(file, "normal"),
                                              aov_path(file, "albedo"), file});
  CHECK(names_in(dir / "out") == std::vector<std::string>{"frame_0001.albedo.exr", "frame_0001.depth.exr",
                                                          "frame_0001.normal.exr", "frame_0001.png"});

  const ReadBack depth = read_back(aov_path(file, "depth"));
  CHECK(depth.spec.channelnames == std::vector<std::string>{"Z"});
  CHECK(depth.spec.format == OIIO::TypeDesc::FLOAT);
  CHECK(depth.pixels == std::vector<float>{3.5f, std::numeric_limits<float>::infinity()});
  const ReadBack normal = read_back(aov_path(file, "normal"));
  CHECK(normal.spec.channelnames == std::vector<std::string>{"N.X", "N.Y", "N.Z"});
  CHECK(normal.pixels == buffer.normal);  // exact in half
  const ReadBack albedo = read_back(aov_path(file, "albedo"));
  CHECK(albedo.spec.channelnames == std::vector<std::string>{"albedo.R", "albedo.G", "albedo.B"});
  CHECK(albedo.pixels == buffer.albedo);
  CHECK(read_frame_fingerprint(aov_path(file, "albedo")) == std::optional<std::string>("0123456789abcdef"));
  CHECK(read_back(file).spec.nchannels == 4);  // the PNG itself has only RGBA
}

TEST_CASE("image: writes are atomic and leave no temporaries", "[unit][image]") {
  TempFolder dir;
  const FrameBuffer buffer = flat_frame(4, 4, 0.5f, 0.5f, 0.5f, 1.0f);

  SECTION("missing parent directories are created; only the target remains") {
    const fs::path file = dir / "a" / "b" / "frame_0001.png";
    write_frame(file, buffer, OutputSettings{}, example_metadata());
    CHECK(names_in(dir.path) == std::vector<std::string>{"a", "a/b", "a/b/frame_0001.png"});
  }
  SECTION("an existing frame is replaced whole") {
    const fs::path file = dir / "frame_0001.png";
    write_frame(file, flat_frame(4, 4, 0, 0, 0, 1), no_tone_map(), example_metadata());
    write_frame(file, buffer, no_tone_map(), example_metadata());
    CHECK(read_integers(file, 8)[0] == 188);
    CHECK(names_in(dir.path) == std::vector<std::string>{"frame_0001.png"});
  }
  SECTION("a parent that is a file: OutputError naming the directory, nothing written") {
    { std::ofstream(dir / "blocker") << "x"; }
    const fs::path file = dir / "blocker" / "sub" / "frame_0001.png";
    try {
      write_frame(file, buffer, OutputSettings{}, example_metadata());
      FAIL("expected OutputError");
    } catch (const OutputError& error) {
      CHECK_THAT(error.what(), Catch::Contains((dir / "blocker" / "sub").string()));
    }
    CHECK(names_in(dir.path) == std::vector<std::string>{"blocker"});
  }
  SECTION("a target that cannot be replaced: OutputError naming it, the temporary deleted") {
    fs::create_directories(dir / "frame_0001.png" / "inside");  // a non-empty directory in the way
    FrameBuffer with_aov = buffer;
    with_aov.depth.assign(16, 1.0f);
    try {
      write_frame(dir / "frame_0001.png", with_aov, OutputSettings{}, example_metadata());
      FAIL("expected OutputError");
    } catch (const OutputError& error) {
      CHECK_THAT(error.what(), Catch::StartsWith((dir / "frame_0001.png").string() + ": "));
    }
    // The AOV was renamed before the frame failed; no temporaries remain.
    CHECK(names_in(dir.path) ==
          std::vector<std::string>{"frame_0001.depth.exr", "frame_0001.png", "frame_0001.png/inside"});
  }
  SECTION("a read-only directory: OutputError, nothing left") {
    if (::geteuid() == 0) {
      WARN("running as root, which ignores directory permissions: read-only case skipped");
    } else {
      fs::create_directories(dir / "ro");
      fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
      CHECK_THROWS_AS(write_frame(dir / "ro" / "f.png", buffer, OutputSettings{}, example_metadata()),
                      OutputError);
      CHECK_THROWS_AS(write_frame(dir / "ro" / "f.exr", buffer, OutputSettings{}, example_metadata()),
                      OutputError);
      fs::permissions(dir / "ro", fs::perms::owner_all);
      CHECK(names_in(dir / "ro").empty());
    }
  }
}

TEST_CASE("image: bad extensions, bit depths and buffers are rejected before writing", "[unit][image]") {
  TempFolder dir;
  const FrameBuffer buffer = flat_frame(2, 2, 0.5f, 0.5f, 0.5f, 1.0f);
  try {
    write_frame(dir / "new" / "frame.bmp", buffer, OutputSettings{}, example_metadata());
    FAIL("expected InputError");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), Catch::StartsWith((dir / "new" / "frame.bmp").string() + ": "));
    CHECK_THAT(error.what(), Catch::Contains("'.bmp'"));
  }
  CHECK_THROWS_AS(write_frame(dir / "new" / "frame", buffer, OutputSettings{}, example_metadata()), InputError);
  CHECK_THROWS_WITH(write_frame(dir / "new" / "f.png", buffer, no_tone_map(32), example_metadata()),
                    Catch::Contains("bits: png takes 8 or 16 bits, not 32"));
  CHECK_THROWS_WITH(write_frame(dir / "new" / "f.exr", buffer, no_tone_map(8), example_metadata()),
                    Catch::Contains("exr takes 16 (half) or 32 (float) bits, not 8"));
  CHECK_NOTHROW(validate_output_settings("x.TIFF", no_tone_map(16)));
  CHECK(frame_format("a/b.JPG") == FrameFormat::jpeg);
  CHECK(names_in(dir.path).empty());  // nothing created, not even the directory

  FrameBuffer short_buffer = buffer;
  short_buffer.rgba.pop_back();
  CHECK_THROWS_AS(write_frame(dir / "f.png", short_buffer, OutputSettings{}, example_metadata()), InternalError);
  FrameBuffer bad_depth = buffer;
  bad_depth.depth = {1.0f};
  CHECK_THROWS_AS(write_frame(dir / "f.png", bad_depth, OutputSettings{}, example_metadata()), InternalError);
}

TEST_CASE("image: one FrameWriter across frames and settings writes what write_frame writes", "[unit][image]") {
  const TempFolder folder("frame_writer");
  FrameWriter writer;
  const auto bytes = [](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  struct Case {
    const char* name;
    int width, height;
    OutputSettings settings;
  };
  OutputSettings exposed;
  exposed.tone_map = ToneMap::none;
  exposed.exposure_ev = 1.5;
  OutputSettings sixteen;
  sixteen.bits = 16;
  OutputSettings no_alpha;
  no_alpha.write_alpha = false;
  const Case cases[] = {{"a.png", 9, 5, {}},        {"b.png", 9, 5, exposed}, {"c.png", 4, 7, sixteen},
                        {"d.png", 9, 5, no_alpha},  {"e.exr", 6, 3, {}},      {"f.png", 9, 5, {}}};
  int index = 0;
  for (const Case& c : cases) {
    FrameBuffer buffer;
    buffer.width = c.width;
    buffer.height = c.height;
    for (int i = 0; i < c.width * c.height; ++i) {
      const float v = 0.07f * static_cast<float>(i + index);
      buffer.rgba.insert(buffer.rgba.end(), {v, v * 0.5f, 2.0f - v, std::min(1.0f, 0.2f * static_cast<float>(i % 6))});
    }
    buffer.rgba[5] = std::numeric_limits<float>::quiet_NaN();
    buffer.rgba[8] = std::numeric_limits<float>::infinity();
    const FrameMetadata metadata = example_metadata();
    const WriteReport reused = writer.write(folder / "reused" / c.name, buffer, c.settings, metadata);
    const WriteReport fresh = write_frame(folder / "fresh" / c.name, buffer, c.settings, metadata);
    CHECK(reused.nonfinite_values == 2);
    CHECK(reused.nonfinite_values == fresh.nonfinite_values);
    if (fs::path(c.name).extension() == ".png") {
      CHECK(bytes(folder / "reused" / c.name) == bytes(folder / "fresh" / c.name));
    } else {
      CHECK(read_back(folder / "reused" / c.name).pixels == read_back(folder / "fresh" / c.name).pixels);
    }
    ++index;
  }
}
