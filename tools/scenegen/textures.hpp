// Procedural textures for the colonnade floor (checkered marble tiles with
// grout) and their PNG encoding. Everything derives from fixed seeds.
#pragma once

#include <cstdint>
#include <vector>

namespace scenegen {

// 8-bit RGB pixels, row 0 at the top (glTF's v = 0).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 3
};

// The three maps of one floor material, all the same size and covering
// `tiles_per_side` x `tiles_per_side` square tiles (the texture repeats).
struct FloorTextures {
  RgbImage base_color;          // sRGB
  RgbImage metallic_roughness;  // glTF: G = roughness, B = metallic (R unused, 255)
  RgbImage normal;              // tangent space, +Y toward the image top
};
FloorTextures make_floor_textures(int size, int tiles_per_side);

// Lossless PNG bytes. Throws std::runtime_error if OpenImageIO fails.
std::vector<unsigned char> encode_png(const RgbImage& image);

}  // namespace scenegen
