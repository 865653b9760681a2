// An 8-bit RGBA texture as the image decoder produces it and the glTF scene stores it.
// A plain value type, so the image module needs nothing from the scene module.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace camanim {

// A decoded texture image, 8 bits per channel, always expanded to RGBA.
// Texels are raw (not yet sRGB-decoded): the material slot decides the decoding.
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 at the top (as glTF UVs expect)
  std::string name;                // uri or image name, for messages
};

}  // namespace camanim
