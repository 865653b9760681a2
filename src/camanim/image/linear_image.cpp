#include "camanim/image/linear_image.hpp"

#include <OpenImageIO/imageio.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/srgb.hpp"

namespace camanim {
namespace fs = std::filesystem;

bool is_alpha_channel_name(const std::string& name) { return name == "A" || name == "a" || name == "alpha"; }

LinearImage read_linear_image(const fs::path& file) {
  auto input = OIIO::ImageInput::open(file.string());
  if (!input) throw InputError(located_message(file.string(), "", "cannot read image: " + first_line(OIIO::geterror(), "unknown error")));
  const OIIO::ImageSpec& spec = input->spec();
  LinearImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  if (image.width < 1 || image.height < 1 || image.channels < 1 || spec.depth > 1)
    throw InputError(located_message(file.string(), "", "not a 2D image with pixels"));
  image.channel_names = spec.channelnames;
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height * image.channels);
  if (!input->read_image(0, 0, 0, image.channels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw InputError(located_message(file.string(), "", "cannot decode image: " + first_line(input->geterror(), "unknown error")));
  input->close();
  const std::string colour_space = spec.get_string_attribute("oiio:ColorSpace");
  const bool is_float = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF ||
                        spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  image.display_encoded = !is_float && colour_space != "Linear" && colour_space != "linear";
  if (image.display_encoded) {
    for (int c = 0; c < image.channels; ++c) {
      if (c == spec.alpha_channel || (c < static_cast<int>(image.channel_names.size()) && is_alpha_channel_name(image.channel_names[c])))
        continue;
      for (std::size_t i = static_cast<std::size_t>(c); i < image.pixels.size(); i += static_cast<std::size_t>(image.channels))
        image.pixels[i] = srgb_eotf(image.pixels[i]);
    }
  }
  return image;
}

}  // namespace camanim
