#include "textures.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace scenegen {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// --- deterministic noise -------------------------------------------------------
// Integer hashing rather than <random>: the standard distributions are not
// specified bit for bit, and the committed scene must not change between
// standard libraries.

std::uint32_t hash32(std::uint32_t x) {  // "lowbias32" finaliser
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

float hash_to_unit(std::uint32_t a, std::uint32_t b, std::uint32_t seed) {
  const std::uint32_t h = hash32(a * 0x9e3779b1u ^ hash32(b + seed * 0x85ebca6bu));
  return float(h >> 8) / float(1u << 24);  // [0, 1), exactly representable
}

float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

// Value noise on the integer lattice, in [0, 1).
float value_noise(float x, float y, std::uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::uint32_t>(static_cast<std::int32_t>(fx));
  const auto iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(fy));
  const float tx = smooth(x - fx), ty = smooth(y - fy);
  const float v00 = hash_to_unit(ix, iy, seed), v10 = hash_to_unit(ix + 1, iy, seed);
  const float v01 = hash_to_unit(ix, iy + 1, seed), v11 = hash_to_unit(ix + 1, iy + 1, seed);
  return (v00 + (v10 - v00) * tx) + ((v01 + (v11 - v01) * tx) - (v00 + (v10 - v00) * tx)) * ty;
}

// Fractal sum of `octaves` noise layers, normalised to [0, 1).
float fbm(float x, float y, std::uint32_t seed, int octaves) {
  float sum = 0.0f, amplitude = 1.0f, total = 0.0f, frequency = 1.0f;
  for (int octave = 0; octave < octaves; ++octave) {
    sum += amplitude * value_noise(x * frequency, y * frequency, seed + std::uint32_t(octave));
    total += amplitude;
    amplitude *= 0.5f;
    frequency *= 2.0f;
  }
  return sum / total;
}

struct Rgb {
  float r, g, b;
};
Rgb mix(Rgb a, Rgb b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
Rgb scale(Rgb c, float s) { return {c.r * s, c.g * s, c.b * s}; }

std::uint8_t to_byte(float value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

// --- marble --------------------------------------------------------------------

// Two stones for the checkerboard: pale Carrara with grey veins and a dark
// green Verde Alpi with pale veins. Colours are sRGB.
struct Stone {
  Rgb base;
  Rgb vein;
  float roughness;
};
constexpr Stone kCarrara = {{0.90f, 0.89f, 0.86f}, {0.40f, 0.41f, 0.45f}, 0.22f};
constexpr Stone kVerde = {{0.09f, 0.15f, 0.12f}, {0.60f, 0.69f, 0.63f}, 0.16f};
constexpr Rgb kGrout = {0.56f, 0.54f, 0.50f};
constexpr float kGroutRoughness = 0.85f;

struct MarbleSample {
  Rgb color;
  float roughness;
};

// Marble at tile-local (x, y) in [0, 1): sine bands warped by turbulence give
// the veins; every tile gets its own seed, angle and offset, as if cut from
// a different part of the block.
MarbleSample marble(const Stone& stone, float x, float y, std::uint32_t tile_seed) {
  const float angle = kPi * hash_to_unit(tile_seed, 1, 7);
  const float offset_x = 17.0f * hash_to_unit(tile_seed, 2, 7);
  const float offset_y = 17.0f * hash_to_unit(tile_seed, 3, 7);
  const float along = x * std::cos(angle) + y * std::sin(angle);
  const float turbulence = fbm(4.0f * x + offset_x, 4.0f * y + offset_y, tile_seed, 5);
  const float main_band = std::sin((2.2f * along + 2.8f * turbulence) * kPi);
  const float fine_band = std::sin((5.0f * along + 4.5f * turbulence + 0.37f) * kPi);
  const float vein = std::max(std::pow(1.0f - std::abs(main_band), 14.0f),
                              0.55f * std::pow(1.0f - std::abs(fine_band), 40.0f));
  const float cloud = fbm(2.0f * x + offset_y, 2.0f * y + offset_x, tile_seed + 101u, 3);
  const Rgb clouded = scale(stone.base, 0.9f + 0.2f * cloud);
  return {mix(clouded, stone.vein, 0.85f * vein),
          stone.roughness + 0.08f * (cloud - 0.5f) + 0.12f * vein};
}

// Where a pixel lies in the tile grid.
struct TileCoordinates {
  int tile_x, tile_y;
  float local_x, local_y;  // [0, 1) within the tile
  float edge_distance_px;  // to the nearest tile edge
};

TileCoordinates locate(int px, int py, int size, int tiles_per_side) {
  const float tile_px = float(size) / float(tiles_per_side);
  const float u = (float(px) + 0.5f) / tile_px, v = (float(py) + 0.5f) / tile_px;
  TileCoordinates at{};
  at.tile_x = int(std::floor(u));
  at.tile_y = int(std::floor(v));
  at.local_x = u - float(at.tile_x);
  at.local_y = v - float(at.tile_y);
  at.edge_distance_px =
      tile_px * std::min(std::min(at.local_x, 1.0f - at.local_x), std::min(at.local_y, 1.0f - at.local_y));
  return at;
}

// Grout occupies this many pixels on each side of every tile edge, so the
// joints at the texture's borders match those inside it when it repeats.
constexpr float kGroutHalfWidthPx = 2.5f;
constexpr float kBevelWidthPx = 4.0f;
constexpr float kGrooveDepthMetres = 0.003f;

// Relief for the normal map: 0 in the grout, 1 on the tile face, with a
// rounded bevel between.
float tile_relief(float edge_distance_px) {
  const float t = std::clamp((edge_distance_px - kGroutHalfWidthPx) / kBevelWidthPx, 0.0f, 1.0f);
  return smooth(t);
}

RgbImage blank_image(int size) {
  RgbImage image;
  image.width = image.height = size;
  image.pixels.assign(std::size_t(size) * std::size_t(size) * 3, 0);
  return image;
}

void put(RgbImage& image, int px, int py, float r, float g, float b) {
  const std::size_t at = (std::size_t(py) * std::size_t(image.width) + std::size_t(px)) * 3;
  image.pixels[at] = to_byte(r);
  image.pixels[at + 1] = to_byte(g);
  image.pixels[at + 2] = to_byte(b);
}

}  // namespace

FloorTextures make_floor_textures(int size, int tiles_per_side) {
  FloorTextures textures{blank_image(size), blank_image(size), blank_image(size)};
  std::vector<float> relief(std::size_t(size) * std::size_t(size));
  for (int py = 0; py < size; ++py) {
    for (int px = 0; px < size; ++px) {
      const TileCoordinates at = locate(px, py, size, tiles_per_side);
      const bool dark = (at.tile_x + at.tile_y) % 2 == 1;
      const auto tile_seed = std::uint32_t(at.tile_y * tiles_per_side + at.tile_x + 1) * 7919u;
      MarbleSample sample = marble(dark ? kVerde : kCarrara, at.local_x, at.local_y, tile_seed);
      if (at.edge_distance_px < kGroutHalfWidthPx) sample = {kGrout, kGroutRoughness};
      put(textures.base_color, px, py, sample.color.r, sample.color.g, sample.color.b);
      put(textures.metallic_roughness, px, py, 1.0f, sample.roughness, 0.0f);
      relief[std::size_t(py) * std::size_t(size) + std::size_t(px)] = tile_relief(at.edge_distance_px);
    }
  }

  // Normals from the relief's slope. The image wraps, as the texture does.
  const float metres_per_px = 1.0f / (float(size) / float(tiles_per_side));  // tiles are 1 m
  const float slope_scale = kGrooveDepthMetres / metres_per_px / 2.0f;       // central differences
  const auto relief_at = [&](int px, int py) {
    px = (px + size) % size;
    py = (py + size) % size;
    return relief[std::size_t(py) * std::size_t(size) + std::size_t(px)];
  };
  for (int py = 0; py < size; ++py) {
    for (int px = 0; px < size; ++px) {
      const float dh_dx = slope_scale * (relief_at(px + 1, py) - relief_at(px - 1, py));
      const float dh_down = slope_scale * (relief_at(px, py + 1) - relief_at(px, py - 1));
      // Tangent-space normal: +X along the image's rows, +Y toward its top
      // (so the slope "up" is -dh_down), +Z out of the floor.
      const float nx = -dh_dx, ny = dh_down, nz = 1.0f;
      const float length = std::sqrt(nx * nx + ny * ny + nz * nz);
      put(textures.normal, px, py, 0.5f + 0.5f * nx / length, 0.5f + 0.5f * ny / length,
          0.5f + 0.5f * nz / length);
    }
  }
  return textures;
}

std::vector<unsigned char> encode_png(const RgbImage& image) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto output = OIIO::ImageOutput::create("png", &memory);
  if (!output) throw std::runtime_error("OpenImageIO has no PNG writer: " + OIIO::geterror());
  if (!output->set_ioproxy(&memory)) {
    throw std::runtime_error("OpenImageIO's PNG writer cannot write to memory");
  }
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("png:compressionLevel", 9);
  // The proxy makes the writer fill `bytes` instead of a file; the name only
  // selects the format. No metadata is added, so the bytes are reproducible.
  if (!output->open("texture.png", spec) || !output->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) ||
      !output->close()) {
    throw std::runtime_error("PNG encoding failed: " + output->geterror());
  }
  return bytes;
}

}  // namespace scenegen
