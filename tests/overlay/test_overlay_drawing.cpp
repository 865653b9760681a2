// Overlay drawing: the projected path covers exactly the pixels within the
// line width (checked analytically and against a committed reference), dashes,
// labels, and compositing over the tone-mapped frame in write_frame().
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "camanim/image/canvas.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/overlay/path_overlay.hpp"
#include "camanim/overlay/projection.hpp"

using namespace camanim;
namespace fs = std::filesystem;

namespace {

const fs::path kReference = fs::path(CAMANIM_TEST_DATA) / "overlay" / "data" / "path_stroke.png";

// Distance from p to the polyline.
double distance_to(const std::vector<glm::dvec2>& polyline, glm::dvec2 p) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const glm::dvec2 a = polyline[i], ab = polyline[i + 1] - a;
    const double u = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
    best = std::min(best, glm::length(p - (a + u * ab)));
  }
  return best;
}

// A curve in front of a perspective camera (some of it off the left edge), projected segment by segment.
std::vector<glm::dvec2> projected_test_path(const FrameCamera& camera) {
  std::vector<glm::dvec2> pixels;
  for (int i = 0; i <= 40; ++i) {
    const double u = i / 40.0;
    const glm::dvec3 a(-3.2 + 5.0 * u, 1.2 * std::sin(5.0 * u), -4.0 - 3.0 * u);
    const double v = (i + 1) / 40.0;
    const glm::dvec3 b(-3.2 + 5.0 * v, 1.2 * std::sin(5.0 * v), -4.0 - 3.0 * v);
    const auto segment = project_segment(camera, a, b);
    REQUIRE(segment);
    if (pixels.empty()) pixels.push_back(segment->first);
    if (i < 40) pixels.push_back(segment->second);
  }
  return pixels;
}

FrameCamera test_camera() {
  CameraPose pose;
  pose.vfov_degrees = 60.0;
  return make_frame_camera(pose, 96, 64);
}

std::vector<std::uint8_t> alpha_bytes(const Canvas& canvas) {
  std::vector<std::uint8_t> bytes;
  for (std::size_t p = 3; p < canvas.rgba.size(); p += 4)
    bytes.push_back(static_cast<std::uint8_t>(std::lround(std::clamp(canvas.rgba[p], 0.0f, 1.0f) * 255.0f)));
  return bytes;
}

void write_grey(const fs::path& file, int width, int height, const std::vector<std::uint8_t>& bytes) {
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(file.string());
  REQUIRE(out);
  REQUIRE(out->open(file.string(), OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::UINT8)));
  REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, bytes.data()));
  out->close();
}

std::vector<std::uint8_t> read_image(const fs::path& file, int& width, int& height, int& channels) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(file.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  height = spec.height;
  channels = spec.nchannels;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels));
  in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, bytes.data());
  in->close();
  return bytes;
}

}  // namespace

TEST_CASE("overlay: path pixels appear where the path projects and nowhere else", "[unit]") {
  const FrameCamera camera = test_camera();
  const std::vector<glm::dvec2> path = projected_test_path(camera);
  const double width = 3.0, radius = width / 2.0;
  Canvas canvas(camera.width, camera.height);
  const Colour white(1.0f);
  draw_polyline(canvas, path, std::span<const Colour>(&white, 1), StrokeStyle{width});

  // Analytic: coverage is a 1-pixel ramp centred on the stroke's edge, so any
  // covered pixel centre lies within radius + 0.5 of the polyline, and every
  // pixel centre within radius - 0.5 is fully covered.
  int covered = 0, stray = 0, holes = 0;
  for (int y = 0; y < canvas.height; ++y) {
    for (int x = 0; x < canvas.width; ++x) {
      const double d = distance_to(path, {x + 0.5, y + 0.5});
      const float alpha = canvas.at(x, y).a;
      covered += alpha > 0.0f ? 1 : 0;
      if (alpha > 0.0f && d > radius + 0.5 + 1e-9) ++stray;
      if (d <= radius - 0.5 && alpha < 0.999f) ++holes;
    }
  }
  CHECK(covered > 150);
  CHECK(stray == 0);
  CHECK(holes == 0);

  // Against the committed reference (alpha as 8-bit grey): per pixel at most
  // 2/255 off, except up to 0.5% of pixels, none more than 16/255 off.
  const std::vector<std::uint8_t> actual = alpha_bytes(canvas);
  if (std::getenv("CAMANIM_UPDATE_REFERENCES")) {
    write_grey(kReference, canvas.width, canvas.height, actual);
    WARN("reference rewritten: " << kReference);
    return;
  }
  int ref_width = 0, ref_height = 0, ref_channels = 0;
  const std::vector<std::uint8_t> reference = read_image(kReference, ref_width, ref_height, ref_channels);
  REQUIRE(!reference.empty());
  REQUIRE(ref_width == canvas.width);
  REQUIRE(ref_height == canvas.height);
  REQUIRE(ref_channels == 1);
  int over = 0, worst = 0;
  std::vector<std::uint8_t> diff(actual.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const int d = std::abs(int(actual[i]) - int(reference[i]));
    diff[i] = static_cast<std::uint8_t>(std::min(255, d * 16));
    over += d > 2 ? 1 : 0;
    worst = std::max(worst, d);
  }
  const bool ok = over <= static_cast<int>(actual.size() / 200) && worst <= 16;
  if (!ok) {
    const fs::path out = CAMANIM_OVERLAY_TEST_OUTPUT;
    write_grey(out / "path_stroke.actual.png", canvas.width, canvas.height, actual);
    write_grey(out / "path_stroke.diff.png", canvas.width, canvas.height, diff);
    FAIL_CHECK("overlay stroke differs from " << kReference << ": " << over << " pixels over 2/255, worst " << worst
                                              << "/255; wrote " << (out / "path_stroke.actual.png") << " and "
                                              << (out / "path_stroke.diff.png")
                                              << ". If the change is intended, regenerate the reference with "
                                                 "CAMANIM_UPDATE_REFERENCES=1 camanim_tests \"overlay: path pixels*\"");
  }
}

TEST_CASE("overlay: a dashed stroke leaves gaps along the line, a single point draws a dot", "[unit]") {
  Canvas canvas(80, 20);
  const Colour white(1.0f);
  draw_line(canvas, {5.0, 10.0}, {75.0, 10.0}, white, StrokeStyle{2.0, 6.0, 4.0});
  int on = 0, off = 0;
  for (int x = 6; x < 74; ++x) (canvas.at(x, 9).a > 0.5f ? on : off) += 1;
  CHECK(on > 30);
  CHECK(off > 20);
  // Periodic: pixel 5 + 0.5 + k*10 along the dash pattern starts a dash each period.
  CHECK(canvas.at(7, 9).a > 0.9f);
  CHECK(canvas.at(17, 9).a > 0.9f);
  CHECK(canvas.at(13, 9).a < 0.1f);

  Canvas dot(20, 20);
  const glm::dvec2 point[] = {{10.0, 10.0}};
  draw_polyline(dot, point, std::span<const Colour>(&white, 1), StrokeStyle{6.0});
  CHECK(dot.at(9, 9).a == Approx(1.0f));
  CHECK(dot.at(0, 0).a == 0.0f);
}

TEST_CASE("overlay: a translucent stroke is blended once, also where segments overlap", "[unit]") {
  Canvas canvas(40, 40);
  const Colour half(1.0f, 1.0f, 1.0f, 0.5f);
  const std::vector<glm::dvec2> zigzag = {{5.0, 20.0}, {35.0, 20.0}, {5.0, 20.5}};  // doubles back over itself
  draw_polyline(canvas, zigzag, std::span<const Colour>(&half, 1), StrokeStyle{4.0});
  CHECK(canvas.at(20, 20).a == Approx(0.5f));
}

TEST_CASE("overlay: labels draw inside their box with the DejaVu font", "[unit]") {
  REQUIRE(fs::exists(default_font()));
  Canvas canvas(200, 60);
  const TextBox box = draw_label(canvas, "K3  4.60 s", 16, {10.0, 10.0}, TextAnchor::top_left);
  CHECK(box.corner0.x == 10.0);
  CHECK(box.corner1.x > 60.0);
  int bright = 0, outside = 0;
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x) {
      const glm::vec4 p = canvas.at(x, y);
      const bool inside = x >= box.corner0.x - 1 && x < box.corner1.x + 1 && y >= box.corner0.y - 1 && y < box.corner1.y + 1;
      if (!inside && p.a > 0.0f) ++outside;
      if (inside && p.r > 0.8f) ++bright;  // white glyph pixels over the dark box
    }
  CHECK(outside == 0);
  CHECK(bright > 20);
}

TEST_CASE("overlay: write_frame composites the overlay over the tone-mapped frame", "[unit]") {
  const fs::path dir = fs::temp_directory_path() / ("camanim-test-overlay-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  FrameBuffer frame;
  frame.width = 4;
  frame.height = 1;
  frame.rgba = {0.18f, 0.18f, 0.18f, 1.0f, 0.18f, 0.18f, 0.18f, 1.0f, 0.18f, 0.18f, 0.18f, 1.0f, 0.18f, 0.18f, 0.18f, 1.0f};
  Canvas overlay(4, 1);
  const float opaque_red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  const float half_white[4] = {0.5f, 0.5f, 0.5f, 0.5f};  // premultiplied
  std::copy(opaque_red, opaque_red + 4, overlay.rgba.begin() + 4);
  std::copy(half_white, half_white + 4, overlay.rgba.begin() + 8);
  OutputSettings settings;
  settings.write_alpha = false;
  write_frame(dir / "frame.png", frame, settings, FrameMetadata{}, &overlay);
  int width = 0, height = 0, channels = 0;
  const std::vector<std::uint8_t> pixels = read_image(dir / "frame.png", width, height, channels);
  REQUIRE(pixels.size() == 12);
  const float base = display_encode(0.18f, settings.tone_map, 0.0);
  CHECK(int(pixels[0]) == std::lround(base * 255.0f));      // no overlay: the frame unchanged
  CHECK(int(pixels[3]) == 255);                              // opaque overlay replaces it
  CHECK(int(pixels[4]) == 0);
  CHECK(int(pixels[6]) == std::lround((0.5f + 0.5f * base) * 255.0f));  // half over, in display space
  CHECK_THROWS(write_frame(dir / "bad.png", frame, settings, FrameMetadata{}, std::make_unique<Canvas>(3, 1).get()));
  fs::remove_all(dir);
}
