#include "camanim/render/texture_sampler.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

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
  // Lookups step at most one texel past an edge: inside, no division is needed.
  if (static_cast<unsigned>(index) < static_cast<unsigned>(size)) return index;
  if (mode == WrapMode::clamp_to_edge) return std::clamp(index, 0, size - 1);
  if (mode == WrapMode::mirrored_repeat) {
    const int period = 2 * size;
    const int m = ((index % period) + period) % period;
    return m < size ? m : period - 1 - m;
  }
  return ((index % size) + size) % size;
}

// Texel reads four channels at once in GCC/Clang vector types (SSE2 on x86-64,
// NEON elsewhere): the same IEEE operations as glm's scalar vec4 code (the build
// turns FMA contraction off), so lookups are bit-identical to it, without the
// call per texel.
using Lanes4 = float __attribute__((vector_size(16)));

const std::array<float, 256>& unorm_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> values{};
    for (int i = 0; i < 256; ++i) values[static_cast<std::size_t>(i)] = static_cast<float>(i) / 255.0f;
    return values;
  }();
  return table;
}

inline Lanes4 fetch(const MipLevel& level, std::uint32_t texel, bool srgb) {
  const std::uint8_t* rgba = &level.rgba[static_cast<std::size_t>(texel) * 4];
  const auto& unorm = unorm_table();
  if (srgb) {
    const auto& table = srgb_table();
    return Lanes4{table[rgba[0]], table[rgba[1]], table[rgba[2]], unorm[rgba[3]]};
  }
  return Lanes4{unorm[rgba[0]], unorm[rgba[1]], unorm[rgba[2]], unorm[rgba[3]]};
}

// glm::mix(a, b, t): a * (1 - t) + b * t.
inline Lanes4 mix(Lanes4 a, Lanes4 b, float t) {
  return a * (1.0f - t) + b * t;
}

// One nearest or bilinear read of one level.
TexelPlan::Read plan_read(const MipLevel& level, int level_index, const TextureRef& ref, glm::vec2 uv, FilterMode filter) {
  TexelPlan::Read read;
  read.level = level_index;
  // Fits in 32 bits: textures hold at most kMaxTextureTexels (2^28) texels.
  const auto texel = [&](int x, int y) {
    return static_cast<std::uint32_t>(static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width) +
                                      static_cast<std::size_t>(x));
  };
  const float x = wrap(uv.x, ref.wrap_s) * static_cast<float>(level.width);
  const float y = wrap(uv.y, ref.wrap_t) * static_cast<float>(level.height);
  if (filter == FilterMode::nearest) {
    read.nearest = true;
    read.texels[0] = texel(wrap_texel(static_cast<int>(std::floor(x)), level.width, ref.wrap_s),
                           wrap_texel(static_cast<int>(std::floor(y)), level.height, ref.wrap_t));
    return read;
  }
  const float fx = x - 0.5f, fy = y - 0.5f;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  read.tx = fx - static_cast<float>(x0);
  read.ty = fy - static_cast<float>(y0);
  const int xa = wrap_texel(x0, level.width, ref.wrap_s), xb = wrap_texel(x0 + 1, level.width, ref.wrap_s);
  const int ya = wrap_texel(y0, level.height, ref.wrap_t), yb = wrap_texel(y0 + 1, level.height, ref.wrap_t);
  read.texels = {texel(xa, ya), texel(xb, ya), texel(xa, yb), texel(xb, yb)};
  return read;
}

inline Lanes4 read_level(const MipLevel& level, const TexelPlan::Read& read, bool srgb) {
  if (read.nearest) return fetch(level, read.texels[0], srgb);
  const Lanes4 top = mix(fetch(level, read.texels[0], srgb), fetch(level, read.texels[1], srgb), read.tx);
  const Lanes4 bottom = mix(fetch(level, read.texels[2], srgb), fetch(level, read.texels[3], srgb), read.tx);
  return mix(top, bottom, read.ty);
}

// A lookup at a continuous level of detail, as the sampler's mipmap mode reads it.
TexelPlan::Probe plan_probe(const MipPyramid& pyramid, const TextureRef& ref, glm::vec2 uv, float lod, FilterMode filter) {
  TexelPlan::Probe probe;
  const int last = pyramid.level_count() - 1;
  if (lod <= 0.0f || last == 0) {
    probe.sharp = plan_read(pyramid.level(0), 0, ref, uv, filter);
    return probe;
  }
  if (ref.mipmap == MipmapMode::nearest) {
    const int level = std::min(last, static_cast<int>(std::lround(lod)));
    probe.sharp = plan_read(pyramid.level(level), level, ref, uv, filter);
    return probe;
  }
  const int fine = std::min(last, static_cast<int>(std::floor(lod)));
  probe.blend = fine == last ? 0.0f : lod - static_cast<float>(fine);
  probe.sharp = plan_read(pyramid.level(fine), fine, ref, uv, filter);
  if (probe.blend > 0.0f) probe.coarse = plan_read(pyramid.level(fine + 1), fine + 1, ref, uv, filter);
  return probe;
}

inline Lanes4 read_probe(const MipPyramid& pyramid, const TexelPlan::Probe& probe, bool srgb) {
  const Lanes4 sharp = read_level(pyramid.level(probe.sharp.level), probe.sharp, srgb);
  if (probe.blend <= 0.0f) return sharp;
  return mix(sharp, read_level(pyramid.level(probe.coarse.level), probe.coarse, srgb), probe.blend);
}

glm::vec4 to_vec4(Lanes4 v) {
  return {v[0], v[1], v[2], v[3]};
}

bool same_transform(const std::optional<UvTransform>& a, const std::optional<UvTransform>& b) {
  if (!a || !b) return !a && !b;
  return a->offset == b->offset && a->rotation == b->rotation && a->scale == b->scale;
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

const MipPyramid& TextureSet::pyramid(const TextureRef& ref, bool srgb) const {
  const auto image = static_cast<std::size_t>(ref.image);
  const MipPyramid& wanted = (srgb ? srgb_ : raw_)[image];
  // Level 0 is the same texels either way; only the coarser levels differ.
  return wanted.level_count() > 0 ? wanted : (srgb ? raw_ : srgb_)[image];
}

TexelPlan TextureSet::plan(const TextureRef& ref, glm::vec2 uv, const UvFootprint& footprint) const {
  TexelPlan plan;
  const MipPyramid& pyramid = this->pyramid(ref, false);  // the sRGB one has the same sizes
  const MipLevel base = pyramid.level_count() > 0 ? pyramid.level(0) : MipLevel{};
  if (base.width <= 0 || base.height <= 0) {
    plan.white = true;
    return plan;
  }
  const glm::vec2 size(static_cast<float>(base.width), static_cast<float>(base.height));
  const LodChoice lod = choose_lod(footprint.d_dx * size, footprint.d_dy * size, footprint.max_anisotropy);
  if (lod.magnified || ref.mipmap == MipmapMode::none) {
    plan.probe[0].sharp = plan_read(base, 0, ref, uv, lod.magnified ? ref.mag_filter : ref.min_filter);
    return plan;
  }
  if (lod.probes == 1) {
    plan.probe[0] = plan_probe(pyramid, ref, uv, lod.lod, ref.min_filter);
    return plan;
  }
  plan.probes = lod.probes;
  const glm::vec2 major_uv = lod.major_axis / size;
  const float inverse = 1.0f / static_cast<float>(lod.probes);
  for (int i = 0; i < lod.probes; ++i) {
    const glm::vec2 at = uv + major_uv * ((static_cast<float>(i) + 0.5f) * inverse - 0.5f);
    plan.probe[static_cast<std::size_t>(i)] = plan_probe(pyramid, ref, at, lod.lod, ref.min_filter);
  }
  return plan;
}

glm::vec4 TextureSet::read(const TextureRef& ref, const TexelPlan& plan, bool srgb) const {
  if (plan.white) return glm::vec4(1.0f);
  const MipPyramid& pyramid = this->pyramid(ref, srgb);
  if (plan.probes == 1) return to_vec4(read_probe(pyramid, plan.probe[0], srgb));
  const float inverse = 1.0f / static_cast<float>(plan.probes);
  Lanes4 sum{};
  for (int i = 0; i < plan.probes; ++i) sum += read_probe(pyramid, plan.probe[static_cast<std::size_t>(i)], srgb);
  return to_vec4(sum * inverse);
}

glm::vec4 TextureSet::sample(const TextureRef& ref, glm::vec2 uv, const UvFootprint& footprint, bool srgb) const {
  return read(ref, plan(ref, uv, footprint), srgb);
}

bool TextureSet::shares_plan(const TextureRef& a, const TextureRef& b) const {
  if (!a.present() || !b.present()) return false;
  const MipPyramid& pa = pyramid(a, false);
  const MipPyramid& pb = pyramid(b, false);
  if (pa.level_count() == 0 || pa.level_count() != pb.level_count()) return false;
  const MipLevel la = pa.level(0), lb = pb.level(0);
  return la.width == lb.width && la.height == lb.height && a.texcoord == b.texcoord && a.wrap_s == b.wrap_s &&
         a.wrap_t == b.wrap_t && a.mag_filter == b.mag_filter && a.min_filter == b.min_filter && a.mipmap == b.mipmap &&
         same_transform(a.transform, b.transform);
}

}  // namespace camanim::render
