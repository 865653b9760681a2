// Image comparison: idiff semantics, metrics checked against independent
// computations, SSIM against a direct (non-separable) implementation, diff images.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <unistd.h>

#include "camanim/base/errors.hpp"
#include "camanim/image/compare.hpp"
#include "camanim/image/frame_output.hpp"
#include "support/lcg.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::Lcg;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// A frame whose PNG (tone map none) holds exactly the 8-bit codes code(x, y, c).
template <class Code>
FrameBuffer frame_from_codes(int width, int height, Code code) {
  FrameBuffer frame;
  frame.width = width;
  frame.height = height;
  frame.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float* p = &frame.rgba[(static_cast<std::size_t>(y) * width + x) * 4];
      for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(srgb_decode(code(x, y, c) / 255.0));
      p[3] = 1.0f;
    }
  return frame;
}

fs::path write_png(const fs::path& file, const FrameBuffer& frame) {
  OutputSettings settings;
  settings.tone_map = ToneMap::none;
  settings.write_alpha = false;
  write_frame(file, frame, settings, FrameMetadata{});
  return file;
}

int pattern(int x, int y, int c) { return (37 * x + 91 * y + 53 * c + (x * y) % 17) % 256; }

LinearImage random_image(int width, int height, int channels, std::uint64_t seed) {
  LinearImage image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  Lcg rng{seed};
  for (int i = 0; i < width * height * channels; ++i) image.pixels.push_back(static_cast<float>(rng.next()));
  return image;
}

// SSIM computed the direct way: a full 11x11 window at every valid position.
double direct_ssim(const LinearImage& a, const LinearImage& b) {
  auto luma = [](const LinearImage& im, int x, int y) {
    auto enc = [](double v) {
      v = std::clamp(v, 0.0, 1.0);
      return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    };
    const float* p = &im.pixels[(static_cast<std::size_t>(y) * im.width + x) * im.channels];
    return 0.2126 * enc(p[0]) + 0.7152 * enc(p[1]) + 0.0722 * enc(p[2]);
  };
  double w[11][11], total = 0.0;
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 11; ++i) total += w[j][i] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / (2 * 1.5 * 1.5));
  double sum = 0.0;
  int count = 0;
  for (int y = 5; y < a.height - 5; ++y)
    for (int x = 5; x < a.width - 5; ++x) {
      double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0;
      for (int j = 0; j < 11; ++j)
        for (int i = 0; i < 11; ++i) {
          const double wt = w[j][i] / total, va = luma(a, x + i - 5, y + j - 5), vb = luma(b, x + i - 5, y + j - 5);
          ma += wt * va;
          mb += wt * vb;
          saa += wt * va * va;
          sbb += wt * vb * vb;
          sab += wt * va * vb;
        }
      const double c1 = 1e-4, c2 = 9e-4;
      sum += ((2 * ma * mb + c1) * (2 * (sab - ma * mb) + c2)) /
             ((ma * ma + mb * mb + c1) * (saa - ma * ma + sbb - mb * mb + c2));
      ++count;
    }
  return sum / count;
}

}  // namespace

TEST_CASE("compare: identical images pass", "[unit][compare]") {
  TempFolder dir("identical");
  const fs::path file = write_png(dir.path / "a.png", frame_from_codes(32, 24, pattern));
  const LinearImage a = read_linear_image(file), b = read_linear_image(file);
  CHECK(a.display_encoded);
  const CompareResult r = compare_images(a, b, CompareThresholds{});
  CHECK(r.verdict == CompareVerdict::pass);
  CHECK(r.max_error == 0.0);
  CHECK(r.pixels_over_fail == 0);
  CHECK(r.pixels_over_warn == 0);
  CHECK(std::isinf(r.psnr));
  CHECK(r.ssim == 1.0);
}

TEST_CASE("compare: sRGB files are decoded to linear values first", "[unit][compare]") {
  TempFolder dir("decode");
  const fs::path file = write_png(dir.path / "a.png", frame_from_codes(4, 4, [](int, int, int) { return 188; }));
  const LinearImage image = read_linear_image(file);
  REQUIRE(image.channels == 3);
  CHECK(image.pixels[0] == Approx(srgb_decode(188 / 255.0)).margin(1e-6));
  CHECK(image.pixels[0] == Approx(0.5).margin(0.003));  // docs/output.md: linear 0.5 is code 188
}

TEST_CASE("compare: a change of 1/255 in one pixel passes by default and fails with --fail 0", "[unit][compare]") {
  TempFolder dir("one_step");
  const auto base = [](int x, int y, int c) { return (x == 5 && y == 3 && c == 1) ? 250 : pattern(x, y, c); };
  const auto bumped = [](int x, int y, int c) { return (x == 5 && y == 3 && c == 1) ? 251 : pattern(x, y, c); };
  const LinearImage a = read_linear_image(write_png(dir.path / "a.png", frame_from_codes(32, 24, base)));
  const LinearImage b = read_linear_image(write_png(dir.path / "b.png", frame_from_codes(32, 24, bumped)));
  // The brightest codes have the largest linear step: 250 -> 251 is about 0.0088 < 0.016.
  const double step = srgb_decode(251 / 255.0) - srgb_decode(250 / 255.0);
  const CompareResult defaults = compare_images(a, b, CompareThresholds{});
  CHECK(defaults.verdict != CompareVerdict::fail);
  CHECK(defaults.verdict == CompareVerdict::warn);  // above idiff's default warn of 1e-6
  CHECK(defaults.max_error == Approx(step).epsilon(1e-4));  // the decode runs in float
  CHECK(defaults.max_x == 5);
  CHECK(defaults.max_y == 3);
  CHECK(defaults.max_channel == 1);
  CHECK(defaults.pixels_over_warn == 1);

  CompareThresholds strict;
  strict.fail = 0.0;
  const CompareResult failed = compare_images(a, b, strict);
  CHECK(failed.verdict == CompareVerdict::fail);
  CHECK(failed.pixels_over_fail == 1);

  // One failing pixel of 768 is 0.13%: allowed by --failpercent 1, not by --hardfail below the step.
  strict.fail_percent = 1.0;
  CHECK(compare_images(a, b, strict).verdict != CompareVerdict::fail);
  strict.hard_fail = step / 2;
  CHECK(compare_images(a, b, strict).verdict == CompareVerdict::fail);
}

TEST_CASE("compare: a shifted image fails", "[unit][compare]") {
  TempFolder dir("shifted");
  const LinearImage a = read_linear_image(write_png(dir.path / "a.png", frame_from_codes(40, 30, pattern)));
  const LinearImage b = read_linear_image(write_png(
      dir.path / "b.png", frame_from_codes(40, 30, [](int x, int y, int c) { return pattern(x + 1, y, c); })));
  const CompareResult r = compare_images(a, b, CompareThresholds{});
  CHECK(r.verdict == CompareVerdict::fail);
  CHECK(r.percent_over_fail() > 50.0);
  CHECK(r.ssim < 0.9);
  CompareThresholds loose;
  loose.fail = 1.0;
  loose.min_ssim = 0.95;
  const CompareResult by_ssim = compare_images(a, b, loose);
  CHECK(by_ssim.verdict == CompareVerdict::fail);
  CHECK_THAT(by_ssim.reason, Catch::Contains("SSIM"));
}

TEST_CASE("compare: size and channel mismatches are input errors", "[unit][compare]") {
  const LinearImage a = random_image(8, 8, 3, 1), b = random_image(8, 9, 3, 2), c = random_image(8, 8, 4, 3);
  CHECK_THROWS_AS(compare_images(a, b, CompareThresholds{}), InputError);
  CHECK_THROWS_AS(compare_images(a, c, CompareThresholds{}), InputError);
  CHECK_THROWS_AS(read_linear_image("no/such/image.png"), InputError);
}

TEST_CASE("compare: counts and metrics match an independent computation", "[unit][compare]") {
  const LinearImage a = random_image(37, 23, 3, 11);
  LinearImage b = a;
  Lcg rng{99};
  for (float& v : b.pixels) v += static_cast<float>(0.03 * rng.gaussian());
  CompareThresholds t;
  t.fail = 0.05;
  t.warn = 0.01;
  const CompareResult r = compare_images(a, b, t);

  double sum = 0.0, sum_sq = 0.0, max_error = -1.0;
  int max_x = -1, max_y = -1, max_c = -1;
  std::size_t over_fail = 0, over_warn = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      bool fail = false, warn = false;
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 3 + c;
        const double d = std::abs(static_cast<double>(a.pixels[i]) - b.pixels[i]);
        sum += d;
        sum_sq += d * d;
        if (d > max_error) {
          max_error = d;
          max_x = x;
          max_y = y;
          max_c = c;
        }
        fail = fail || d > t.fail;
        warn = warn || d > t.warn;
      }
      over_fail += fail;
      over_warn += warn;
    }
  const double n = static_cast<double>(a.pixels.size());
  CHECK(r.mean_error == Approx(sum / n).epsilon(1e-6));
  CHECK(r.rms_error == Approx(std::sqrt(sum_sq / n)).epsilon(1e-6));
  CHECK(r.psnr == Approx(20.0 * std::log10(1.0 / std::sqrt(sum_sq / n))).epsilon(1e-6));
  CHECK(r.max_error == Approx(max_error).epsilon(1e-6));
  CHECK(r.max_x == max_x);
  CHECK(r.max_y == max_y);
  CHECK(r.max_channel == max_c);
  CHECK(r.pixels_over_fail == over_fail);
  CHECK(r.pixels_over_warn == over_warn);
  CHECK(r.pixels == 37u * 23u);
  CHECK(r.ssim == Approx(direct_ssim(a, b)).epsilon(1e-9));
  CHECK(r.verdict == CompareVerdict::fail);
}

TEST_CASE("compare: SSIM is 1 for identical images and drops with noise", "[unit][compare]") {
  const LinearImage a = random_image(30, 20, 3, 5);
  CHECK(ssim_luma(a, a) == Approx(1.0));
  LinearImage b = a;
  Lcg rng{7};
  for (float& v : b.pixels) v = std::clamp(v + static_cast<float>(0.1 * rng.gaussian()), 0.0f, 1.0f);
  const double noisy = ssim_luma(a, b);
  CHECK(noisy < 0.95);
  CHECK(noisy == Approx(direct_ssim(a, b)).epsilon(1e-9));
}

TEST_CASE("compare: diff images are written and amplified", "[unit][compare]") {
  TempFolder dir("diff");
  LinearImage a = random_image(16, 8, 3, 3), b = a;
  b.pixels[0] += 0.01f;
  write_diff_image(dir.path / "diff.png", a, b, 16.0f);
  const LinearImage diff = read_linear_image(dir.path / "diff.png");
  REQUIRE(diff.width == 16);
  CHECK(diff.pixels[0] == Approx(0.16).margin(0.01));  // 0.01 x 16, back to linear
  CHECK(diff.pixels[3] == 0.0f);
}
