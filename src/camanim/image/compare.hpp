// Image comparison for regression tests: idiff-style per-channel thresholds on
// linear values (through OpenImageIO's ImageBufAlgo::compare), SSIM, diff images.
//
// Semantics follow OpenImageIO's idiff: a pixel "fails" when the absolute
// difference of any of its channels exceeds `fail`, and "warns" above `warn`.
// The comparison fails when more than `fail_percent` % of the pixels fail, when
// any channel differs by more than `hard_fail`, or when SSIM is below `min_ssim`.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "camanim/image/linear_image.hpp"

namespace camanim {

struct CompareThresholds {
  double fail = 0.016;        // per-channel |A - B|, linear; above it a pixel fails (Blender's 0.016)
  double fail_percent = 0.0;  // % of pixels allowed to fail
  double hard_fail = std::numeric_limits<double>::infinity();  // any channel above this fails outright
  double warn = 1e-6;         // per-channel warning threshold (idiff's default)
  double warn_percent = 0.0;  // % of pixels allowed over `warn` before warning
  std::optional<double> min_ssim;  // fail when SSIM < min_ssim
};

enum class CompareVerdict { pass, warn, fail };

struct CompareResult {
  int width = 0, height = 0, channels = 0;
  double mean_error = 0.0;  // mean of |A - B| over every pixel and channel
  double rms_error = 0.0;   // sqrt of the mean of (A - B)^2 over every pixel and channel
  double psnr = std::numeric_limits<double>::infinity();  // 20 log10(1 / rms), dB; inf when identical
  double max_error = 0.0;
  int max_x = 0, max_y = 0, max_channel = 0;  // where max_error is
  std::size_t pixels = 0;
  std::size_t pixels_over_fail = 0;  // pixels with any channel > fail
  std::size_t pixels_over_warn = 0;  // pixels with any channel > warn
  double ssim = 1.0;                 // mean SSIM of the luma of the display-encoded images
  CompareVerdict verdict = CompareVerdict::pass;
  std::string reason;  // why it failed or warned, one line; empty when it passed cleanly

  double percent_over_fail() const { return pixels ? 100.0 * static_cast<double>(pixels_over_fail) / static_cast<double>(pixels) : 0.0; }
  double percent_over_warn() const { return pixels ? 100.0 * static_cast<double>(pixels_over_warn) / static_cast<double>(pixels) : 0.0; }
};

// Compares two images of the same size and channel count.
// Throws InputError when the sizes or channel counts differ (exit code 2 in the CLI).
CompareResult compare_images(const LinearImage& a, const LinearImage& b, const CompareThresholds& thresholds);

// Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) of the luma of two images:
// colour channels are clamped to [0, 1] and sRGB-encoded (a 1- or 2-channel image
// uses its first channel), luma Y' = 0.2126 R' + 0.7152 G' + 0.0722 B', an 11 x 11
// Gaussian window with sigma 1.5, K1 = 0.01, K2 = 0.03, L = 1, averaged over the
// window positions that lie inside the image (the paper's "valid" region); images
// smaller than 11 pixels use a window cut to their size. Identical images give 1.
// The sizes must match (checked by compare_images()).
double ssim_luma(const LinearImage& a, const LinearImage& b);

// Writes |A - B| * scale per colour channel, opaque, as an 8-bit image (PNG
// stores the values sRGB-encoded, so small differences stay visible), atomically.
// Throws OutputError when the file cannot be written, InputError on a size mismatch.
void write_diff_image(const std::filesystem::path& file, const LinearImage& a, const LinearImage& b, float scale);

}  // namespace camanim
