#include "camanim/image/float_image.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "camanim/base/errors.hpp"

namespace camanim {

FloatImage read_float_image(const std::filesystem::path& file) {
  OIIO::ImageBuf source(file.string());
  if (!source.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw InputError(located_message(file.string(), "", "cannot read image: " + source.geterror()));
  OIIO::ImageBuf linear = source;
  const OIIO::ImageSpec& spec = source.spec();
  const std::string colorspace = spec.get_string_attribute("oiio:ColorSpace");
  if (spec.format.basetype == OIIO::TypeDesc::UINT8 || colorspace == "sRGB") {
    linear = OIIO::ImageBufAlgo::colorconvert(source, "sRGB", "linear");
    if (linear.has_error()) throw InputError(located_message(file.string(), "", "cannot decode sRGB: " + linear.geterror()));
  }
  FloatImage image;
  image.width = spec.width;
  image.height = spec.height;
  if (image.width <= 0 || image.height <= 0) throw InputError(located_message(file.string(), "", "image has no pixels"));
  image.pixels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  const int channels = spec.nchannels;
  std::vector<float> row(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(channels));
  for (int y = 0; y < image.height; ++y) {
    const OIIO::ROI roi(0, image.width, y, y + 1, 0, 1, 0, channels);
    if (!linear.get_pixels(roi, OIIO::TypeDesc::FLOAT, row.data()))
      throw InputError(located_message(file.string(), "", "cannot read pixels: " + linear.geterror()));
    for (int x = 0; x < image.width; ++x) {
      const float* p = &row[static_cast<std::size_t>(x) * static_cast<std::size_t>(channels)];
      const glm::vec3 rgb = channels >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
      image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)] =
          glm::max(rgb, glm::vec3(0.0f));
    }
  }
  return image;
}

}  // namespace camanim
