// Images read back as linear light, for comparisons and environment maps: the
// one place that decides whether a file's values are display-encoded.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace camanim {

// A decoded image in linear values, row 0 at the top, `channels` floats per pixel.
struct LinearImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
  std::vector<std::string> channel_names;  // e.g. R G B A
  bool display_encoded = false;            // the file held sRGB-encoded values (decoded here)
};

// Reads any image OpenImageIO reads. Whether a file is display-encoded is decided
// here once, for every reader in camanim: integer files (8- and 16-bit PNG, JPEG,
// TIFF, ...) hold sRGB-encoded values and are decoded on their colour channels
// (srgb_eotf, the inverse of docs/output.md step 3) unless their oiio:ColorSpace
// says "Linear"; float files (EXR, HDR, float TIFF) are linear. Alpha is never
// decoded. Throws InputError naming the file when it cannot be read.
LinearImage read_linear_image(const std::filesystem::path& file);

// Whether a channel name is an alpha channel ("A", "a", "alpha").
bool is_alpha_channel_name(const std::string& name);

}  // namespace camanim
