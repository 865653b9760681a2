#include "camanim/render/texture_sampler.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "camanim/image/srgb.hpp"

namespace camanim::render {

namespace {

const std::array<float, 256>& srgb_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> values{};
    for (int i = 0; i < 256; ++i) values[static_cast<std::size_t>(i)] = srgb_eotf(static_cast<float>(i) / 255.0f);
    return values;
  }();
  return table;
}

float wrap(float coordinate, WrapMode mode) {
  switch (mode) {
    case WrapMode::clamp_to_edge: return std::clamp(coordinate, 0.0f, 1.0f);
    case WrapMode::mirrored_repeat: {
      const float period = coordinate - 2.0f * std::floor(coordinate * 0.5f);
      return period > 1.0f ? 2.0f - period : period;
    }
    case WrapMode::repeat: break;
  }
  return coordinate - std::floor(coordinate);
}

int wrap_texel(int index, int size, WrapMode mode) {
  if (mode == WrapMode::clamp_to_edge) return std::clamp(index, 0, size - 1);
  if (mode == WrapMode::mirrored_repeat) {
    const int period = 2 * size;
    const int m = ((index % period) + period) % period;
    return m < size ? m : period - 1 - m;
  }
  return ((index % size) + size) % size;
}

glm::vec4 fetch(const MipLevel& level, int x, int y, bool srgb) {
  const std::uint8_t* texel =
      &level.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x)) * 4];
  if (srgb) {
    const auto& table = srgb_table();
    return {table[texel[0]], table[texel[1]], table[texel[2]], static_cast<float>(texel[3]) / 255.0f};
  }
  return glm::vec4(texel[0], texel[1], texel[2], texel[3]) / 255.0f;
}

// One nearest or bilinear lookup in one level.
glm::vec4 lookup(const MipLevel& level, const TextureRef& ref, glm::vec2 uv, FilterMode filter, bool srgb) {
  const float x = wrap(uv.x, ref.wrap_s) * static_cast<float>(level.width);
  const float y = wrap(uv.y, ref.wrap_t) * static_cast<float>(level.height);
  if (filter == FilterMode::nearest) {
    return fetch(level, wrap_texel(static_cast<int>(std::floor(x)), level.width, ref.wrap_s),
                 wrap_texel(static_cast<int>(std::floor(y)), level.height, ref.wrap_t), srgb);
  }
  const float fx = x - 0.5f, fy = y - 0.5f;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  const int xa = wrap_texel(x0, level.width, ref.wrap_s), xb = wrap_texel(x0 + 1, level.width, ref.wrap_s);
  const int ya = wrap_texel(y0, level.height, ref.wrap_t), yb = wrap_texel(y0 + 1, level.height, ref.wrap_t);
  const glm::vec4 top = glm::mix(fetch(level, xa, ya, srgb), fetch(level, xb, ya, srgb), tx);
  const glm::vec4 bottom = glm::mix(fetch(level, xa, yb, srgb), fetch(level, xb, yb, srgb), tx);
  return glm::mix(top, bottom, ty);
}

// A lookup at a continuous level of detail, as the sampler's mipmap mode reads it.
glm::vec4 lookup_lod(const MipPyramid& pyramid, const TextureRef& ref, glm::vec2 uv, float lod, FilterMode filter,
                     bool srgb) {
  const int last = pyramid.level_count() - 1;
  if (lod <= 0.0f || last == 0) return lookup(pyramid.level(0), ref, uv, filter, srgb);
  if (ref.mipmap == MipmapMode::nearest)
    return lookup(pyramid.level(std::min(last, static_cast<int>(std::lround(lod)))), ref, uv, filter, srgb);
  const int fine = std::min(last, static_cast<int>(std::floor(lod)));
  const float blend = fine == last ? 0.0f : lod - static_cast<float>(fine);
  const glm::vec4 sharp = lookup(pyramid.level(fine), ref, uv, filter, srgb);
  if (blend <= 0.0f) return sharp;
  return glm::mix(sharp, lookup(pyramid.level(fine + 1), ref, uv, filter, srgb), blend);
}

}  // namespace

LodChoice choose_lod(glm::vec2 dx_texels, glm::vec2 dy_texels, int max_anisotropy) {
  LodChoice choice;
  const float length_x = glm::length(dx_texels), length_y = glm::length(dy_texels);
  const float major = std::max(length_x, length_y), minor = std::min(length_x, length_y);
  if (!(major > 1.0f) || !std::isfinite(major)) return choice;  // magnified, or no footprint
  choice.magnified = false;
  choice.major_axis = length_x >= length_y ? dx_texels : dy_texels;
  const float ratio = minor > 0.0f ? std::ceil(major / minor) : static_cast<float>(max_anisotropy);
  choice.probes = static_cast<int>(std::min({ratio, static_cast<float>(std::max(max_anisotropy, 1)), std::ceil(major)}));
  choice.lod = std::max(0.0f, std::log2(major / static_cast<float>(choice.probes)));
  return choice;
}

TextureSet::TextureSet(const Scene& scene) : srgb_(scene.images.size()), raw_(scene.images.size()) {
  for (const Material& material : scene.materials) {
    const auto build = [&](const TextureRef& ref, bool srgb) {
      if (!ref.present()) return;
      auto& pyramids = srgb ? srgb_ : raw_;
      MipPyramid& pyramid = pyramids[static_cast<std::size_t>(ref.image)];
      if (pyramid.level_count() == 0) pyramid = MipPyramid(scene.images[static_cast<std::size_t>(ref.image)], srgb);
    };
    build(material.base_color_texture, true);
    build(material.emissive_texture, true);
    build(material.metallic_roughness_texture, false);
    build(material.normal_texture, false);
    build(material.occlusion_texture, false);
  }
}

glm::vec4 TextureSet::sample(const TextureRef& ref, glm::vec2 uv, const UvFootprint& footprint, bool srgb) const {
  const auto image = static_cast<std::size_t>(ref.image);
  const MipPyramid* pyramid = &(srgb ? srgb_ : raw_)[image];
  // Level 0 is the same texels either way; only the coarser levels differ.
  if (pyramid->level_count() == 0) pyramid = &(srgb ? raw_ : srgb_)[image];
  if (pyramid->level_count() == 0) return glm::vec4(1.0f);
  const MipLevel base = pyramid->level(0);
  if (base.width <= 0 || base.height <= 0) return glm::vec4(1.0f);
  const glm::vec2 size(static_cast<float>(base.width), static_cast<float>(base.height));
  const LodChoice lod = choose_lod(footprint.d_dx * size, footprint.d_dy * size, footprint.max_anisotropy);
  if (lod.magnified) return lookup(base, ref, uv, ref.mag_filter, srgb);
  if (ref.mipmap == MipmapMode::none) return lookup(base, ref, uv, ref.min_filter, srgb);
  if (lod.probes == 1) return lookup_lod(*pyramid, ref, uv, lod.lod, ref.min_filter, srgb);
  const glm::vec2 major_uv = lod.major_axis / size;
  const float inverse = 1.0f / static_cast<float>(lod.probes);
  glm::vec4 sum(0.0f);
  for (int i = 0; i < lod.probes; ++i) {
    const glm::vec2 at = uv + major_uv * ((static_cast<float>(i) + 0.5f) * inverse - 0.5f);
    sum += lookup_lod(*pyramid, ref, at, lod.lod, ref.min_filter, srgb);
  }
  return sum * inverse;
}

}  // namespace camanim::render
