#include "camanim/image/float_image.hpp"

#include "camanim/base/errors.hpp"
#include "camanim/image/linear_image.hpp"

namespace camanim {

FloatImage read_float_image(const std::filesystem::path& file) {
  const LinearImage linear = read_linear_image(file);
  FloatImage image;
  image.width = linear.width;
  image.height = linear.height;
  image.pixels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  const auto channels = static_cast<std::size_t>(linear.channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const float* p = &linear.pixels[i * channels];
    const glm::vec3 rgb = channels >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
    image.pixels[i] = glm::max(rgb, glm::vec3(0.0f));
  }
  return image;
}

}  // namespace camanim
