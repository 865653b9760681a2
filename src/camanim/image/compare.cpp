// Image comparison with OpenImageIO: decoding to linear values, ImageBufAlgo::compare
// for the idiff-style statistics, SSIM computed here, diff images written atomically.
#include "camanim/image/compare.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/srgb.hpp"

namespace camanim {
namespace fs = std::filesystem;

namespace {

OIIO::ImageBuf to_image_buf(const LinearImage& image) {
  OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buffer(spec);
  buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
  return buffer;
}

void check_same_shape(const LinearImage& a, const LinearImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw InputError(located_message("", "", "image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                                 " vs " + std::to_string(b.width) + "x" + std::to_string(b.height)));
  if (a.channels != b.channels)
    throw InputError(located_message("", "", "channel counts differ: " + std::to_string(a.channels) + " vs " +
                                                 std::to_string(b.channels)));
}

int colour_channels(const LinearImage& image) {
  int count = 0;
  for (int c = 0; c < image.channels && count < 3; ++c) {
    const bool alpha = c < static_cast<int>(image.channel_names.size()) && is_alpha_channel_name(image.channel_names[c]);
    if (!alpha) ++count;
  }
  return std::max(count, 1);
}

std::vector<double> luma(const LinearImage& image) {
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  std::vector<double> out(pixels);
  const bool rgb = colour_channels(image) >= 3;
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* p = &image.pixels[i * image.channels];
    const auto encoded = [p](int c) { return srgb_oetf(static_cast<double>(p[c])); };
    out[i] = rgb ? 0.2126 * encoded(0) + 0.7152 * encoded(1) + 0.0722 * encoded(2) : encoded(0);
  }
  return out;
}

std::vector<double> gaussian_weights(int radius, double sigma) {
  std::vector<double> weights(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) sum += weights[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& w : weights) w /= sum;
  return weights;
}

// Separable filtering over the "valid" region: output is (w - 2rx) x (h - 2ry).
std::vector<double> filter_valid(const std::vector<double>& image, int width, int height, const std::vector<double>& wx,
                                 const std::vector<double>& wy) {
  const int rx = static_cast<int>(wx.size() / 2), ry = static_cast<int>(wy.size() / 2);
  const int out_w = width - 2 * rx, out_h = height - 2 * ry;
  std::vector<double> rows(static_cast<std::size_t>(out_w) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < out_w; ++x) {
      double sum = 0.0;
      for (int i = 0; i <= 2 * rx; ++i) sum += wx[i] * image[static_cast<std::size_t>(y) * width + x + i];
      rows[static_cast<std::size_t>(y) * out_w + x] = sum;
    }
  std::vector<double> out(static_cast<std::size_t>(out_w) * out_h);
  for (int y = 0; y < out_h; ++y)
    for (int x = 0; x < out_w; ++x) {
      double sum = 0.0;
      for (int j = 0; j <= 2 * ry; ++j) sum += wy[j] * rows[static_cast<std::size_t>(y + j) * out_w + x];
      out[static_cast<std::size_t>(y) * out_w + x] = sum;
    }
  return out;
}

std::string format_short(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value;
  return text.str();
}

}  // namespace

double ssim_luma(const LinearImage& a, const LinearImage& b) {
  check_same_shape(a, b);
  constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;  // (K1 L)^2, (K2 L)^2 with L = 1
  const int width = a.width, height = a.height;
  const std::vector<double> wx = gaussian_weights(std::min(5, (width - 1) / 2), 1.5);
  const std::vector<double> wy = gaussian_weights(std::min(5, (height - 1) / 2), 1.5);
  const std::vector<double> la = luma(a), lb = luma(b);
  std::vector<double> aa(la.size()), bb(la.size()), ab(la.size());
  for (std::size_t i = 0; i < la.size(); ++i) {
    aa[i] = la[i] * la[i];
    bb[i] = lb[i] * lb[i];
    ab[i] = la[i] * lb[i];
  }
  const auto mu_a = filter_valid(la, width, height, wx, wy), mu_b = filter_valid(lb, width, height, wx, wy);
  const auto e_aa = filter_valid(aa, width, height, wx, wy), e_bb = filter_valid(bb, width, height, wx, wy);
  const auto e_ab = filter_valid(ab, width, height, wx, wy);
  double sum = 0.0;
  for (std::size_t i = 0; i < mu_a.size(); ++i) {
    const double var_a = e_aa[i] - mu_a[i] * mu_a[i], var_b = e_bb[i] - mu_b[i] * mu_b[i];
    const double cov = e_ab[i] - mu_a[i] * mu_b[i];
    sum += ((2.0 * mu_a[i] * mu_b[i] + kC1) * (2.0 * cov + kC2)) /
           ((mu_a[i] * mu_a[i] + mu_b[i] * mu_b[i] + kC1) * (var_a + var_b + kC2));
  }
  return mu_a.empty() ? 1.0 : sum / static_cast<double>(mu_a.size());
}

CompareResult compare_images(const LinearImage& a, const LinearImage& b, const CompareThresholds& t) {
  check_same_shape(a, b);
  const OIIO::ImageBuf buf_a = to_image_buf(a), buf_b = to_image_buf(b);
  // OIIO 2.4.7 sets CompareResults::error even when the comparison succeeded (the
  // statistics are right: tests/regress/test_compare.cpp checks them), so errors are
  // taken from the buffers instead. Sizes and channels were checked above.
  const OIIO::ImageBufAlgo::CompareResults stats =
      OIIO::ImageBufAlgo::compare(buf_a, buf_b, static_cast<float>(t.fail), static_cast<float>(t.warn));
  if (buf_a.has_error() || buf_b.has_error())
    throw InternalError("image comparison failed: " + first_line(buf_a.geterror() + buf_b.geterror(), "unknown error"));

  CompareResult r;
  r.width = a.width;
  r.height = a.height;
  r.channels = a.channels;
  r.pixels = static_cast<std::size_t>(a.width) * a.height;
  r.mean_error = stats.meanerror;
  r.rms_error = stats.rms_error;
  r.psnr = stats.rms_error > 0.0 ? 20.0 * std::log10(1.0 / stats.rms_error) : std::numeric_limits<double>::infinity();
  r.max_error = stats.maxerror;
  r.max_x = stats.maxx;
  r.max_y = stats.maxy;
  r.max_channel = stats.maxc;
  r.pixels_over_fail = static_cast<std::size_t>(stats.nfail);
  r.pixels_over_warn = static_cast<std::size_t>(stats.nwarn);
  r.ssim = r.max_error > 0.0 ? ssim_luma(a, b) : 1.0;

  const double allowed_fail = t.fail_percent / 100.0 * static_cast<double>(r.pixels);
  const double allowed_warn = t.warn_percent / 100.0 * static_cast<double>(r.pixels);
  std::vector<std::string> failures;
  if (static_cast<double>(r.pixels_over_fail) > allowed_fail)
    failures.push_back(std::to_string(r.pixels_over_fail) + " pixels (" + format_short(r.percent_over_fail()) +
                       "%) over --fail " + format_short(t.fail) + ", allowed " + format_short(t.fail_percent) + "%");
  if (r.max_error > t.hard_fail)
    failures.push_back("max error " + format_short(r.max_error) + " over --hardfail " + format_short(t.hard_fail));
  if (t.min_ssim && r.ssim < *t.min_ssim)
    failures.push_back("SSIM " + format_double(std::round(r.ssim * 1e6) / 1e6) + " below --min-ssim " + format_short(*t.min_ssim));
  if (!failures.empty()) {
    r.verdict = CompareVerdict::fail;
    for (const std::string& failure : failures) r.reason += (r.reason.empty() ? "" : "; ") + failure;
  } else if (static_cast<double>(r.pixels_over_warn) > allowed_warn) {
    r.verdict = CompareVerdict::warn;
    r.reason = std::to_string(r.pixels_over_warn) + " pixels (" + format_short(r.percent_over_warn()) + "%) over --warn " +
               format_short(t.warn);
  }
  return r;
}

void write_diff_image(const fs::path& file, const LinearImage& a, const LinearImage& b, float scale) {
  check_same_shape(a, b);
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  const int colours = std::min(colour_channels(a), 3);
  std::vector<float> rgb(pixels * 3, 0.0f);
  for (std::size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < 3; ++c) {
      const int source = std::min(c, colours - 1);
      const float difference = std::abs(a.pixels[i * a.channels + source] - b.pixels[i * b.channels + source]);
      rgb[i * 3 + c] = std::min(1.0f, static_cast<float>(srgb_oetf(difference * scale)));
    }

  create_parent_folders(file);
  AtomicFiles pending;
  const fs::path temporary = pending.add(file);
  auto output = OIIO::ImageOutput::create(temporary.string());
  if (!output) throw OutputError(located_message(file.string(), "", "cannot write image: " + first_line(OIIO::geterror(), "unknown format")));
  OIIO::ImageSpec spec(a.width, a.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  spec.attribute("Software", std::string("camanim ") + CAMANIM_VERSION);
  const bool ok = output->open(temporary.string(), spec) && output->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) && output->close();
  if (!ok) throw OutputError(located_message(file.string(), "", "cannot write image: " + first_line(output->geterror(), "encoder error")));
  pending.commit();
}

}  // namespace camanim
