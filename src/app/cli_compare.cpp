// `camanim compare A B`: idiff-style image comparison with SSIM and a diff image.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/compare.hpp"

namespace camanim::app {

namespace {

struct CompareOptions {
  std::string a, b;
  CompareThresholds thresholds;
  double min_ssim = -2.0;  // below -1: not set
  std::string diff;
  float diff_scale = 16.0f;
};

std::string channel_name(const LinearImage& image, int channel) {
  if (channel >= 0 && channel < static_cast<int>(image.channel_names.size())) return image.channel_names[channel];
  return std::to_string(channel);
}

int run_compare(CompareOptions& o) {
  if (o.min_ssim >= -1.0) o.thresholds.min_ssim = o.min_ssim;
  const LinearImage a = read_linear_image(o.a);
  const LinearImage b = read_linear_image(o.b);
  CompareResult r;
  try {
    r = compare_images(a, b, o.thresholds);
  } catch (const InputError& e) {
    throw InputError(o.a + " vs " + o.b + ": " + e.what());
  }
  const CompareThresholds& t = o.thresholds;
  std::cout << o.a << " vs " << o.b << ": " << r.width << "x" << r.height << ", " << r.channels << " channels"
            << (a.display_encoded || b.display_encoded ? " (sRGB decoded to linear)" : "") << '\n'
            << "  mean error  " << format_double(r.mean_error) << '\n'
            << "  RMS error   " << format_double(r.rms_error) << '\n'
            << "  PSNR        " << (std::isinf(r.psnr) ? std::string("inf") : format_double(r.psnr)) << " dB\n"
            << "  max error   " << format_double(r.max_error) << " at pixel (" << r.max_x << ", " << r.max_y << ") channel "
            << channel_name(a, r.max_channel) << '\n'
            << "  SSIM        " << format_double(r.ssim) << '\n'
            << "  over --fail " << format_double(t.fail) << ": " << r.pixels_over_fail << " pixels ("
            << format_double(r.percent_over_fail()) << "%)\n"
            << "  over --warn " << format_double(t.warn) << ": " << r.pixels_over_warn << " pixels ("
            << format_double(r.percent_over_warn()) << "%)\n";
  if (!o.diff.empty()) {
    write_diff_image(o.diff, a, b, o.diff_scale);
    std::cout << "  diff image  " << o.diff << " (|A - B| x " << format_double(o.diff_scale) << ")\n";
  }
  switch (r.verdict) {
    case CompareVerdict::pass: std::cout << "PASS\n"; return static_cast<int>(ExitCode::ok);
    case CompareVerdict::warn: std::cout << "PASS with warning: " << r.reason << '\n'; return static_cast<int>(ExitCode::ok);
    case CompareVerdict::fail: std::cout << "FAIL: " << r.reason << '\n'; return static_cast<int>(ExitCode::check_failed);
  }
  return static_cast<int>(ExitCode::internal);
}

}  // namespace

void add_compare_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand("compare", "Compare two images with idiff-style thresholds (and SSIM)");
  command->add_option("A", o->a, "New image (any format OpenImageIO reads)")->required();
  command->add_option("B", o->b, "Reference image, same size and channels")->required();
  command->add_option("--fail", o->thresholds.fail, "Per-channel |A - B| (linear) above which a pixel fails")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--failpercent", o->thresholds.fail_percent, "Percentage of pixels allowed to fail")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  command->add_option("--hardfail", o->thresholds.hard_fail, "Fail if any channel differs by more than this (default: off)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--warn", o->thresholds.warn, "Per-channel warning threshold")->check(CLI::NonNegativeNumber)->capture_default_str();
  command->add_option("--warnpercent", o->thresholds.warn_percent, "Percentage of pixels allowed over --warn")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  command->add_option("--min-ssim", o->min_ssim, "Fail if the luma SSIM is below this (e.g. 0.98; default: off)")
      ->check(CLI::Range(-1.0, 1.0));
  command->add_option("--diff", o->diff, "Write |A - B| x --diff-scale to this image (e.g. diff.png)");
  command->add_option("--diff-scale", o->diff_scale, "Amplification of the diff image")->check(CLI::PositiveNumber)->capture_default_str();
  command->footer(
      "Differences are per channel, in linear values: 8- and 16-bit files are sRGB-decoded first, float files (EXR) "
      "are taken as they are. A pixel fails when any channel differs by more than --fail; the comparison fails when "
      "more than --failpercent of the pixels fail, when any difference exceeds --hardfail, or when SSIM < --min-ssim "
      "(SSIM: 11x11 Gaussian window on sRGB luma, Wang et al. 2004).\n"
      "Exit codes: 0 pass (warnings included), 1 fail, 2 unreadable file or size/channel mismatch, 3 internal error.");
  command->callback([o, &action] { action = [o] { return run_compare(*o); }; });
}

}  // namespace camanim::app
