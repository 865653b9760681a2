// Linear float RGB images read with OpenImageIO (environment maps).
#pragma once

#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

namespace camanim {

// Row 0 at the top; linear RGB as read_linear_image() decodes it (negative values clamped to 0).
struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> pixels;
};

// Throws InputError naming the file when it cannot be read or has no pixels.
FloatImage read_float_image(const std::filesystem::path& file);

}  // namespace camanim
