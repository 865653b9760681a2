#include "camanim/render/surface.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "camanim/image/srgb.hpp"
#include "camanim/render/sampling.hpp"

namespace camanim::render {

namespace {

const std::array<float, 256>& srgb_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> values{};
    for (int i = 0; i < 256; ++i) {
      values[static_cast<std::size_t>(i)] = srgb_eotf(static_cast<float>(i) / 255.0f);
    }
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
    int m = ((index % period) + period) % period;
    return m < size ? m : period - 1 - m;
  }
  return ((index % size) + size) % size;
}

glm::vec4 fetch(const TextureImage& image, int x, int y, bool srgb) {
  const std::uint8_t* texel = &image.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                                           static_cast<std::size_t>(x)) * 4];
  if (srgb) {
    const auto& table = srgb_table();
    return {table[texel[0]], table[texel[1]], table[texel[2]], static_cast<float>(texel[3]) / 255.0f};
  }
  return glm::vec4(texel[0], texel[1], texel[2], texel[3]) / 255.0f;
}

glm::vec2 transformed_uv(const TextureRef& ref, glm::vec2 uv0, glm::vec2 uv1) {
  glm::vec2 uv = ref.texcoord == 1 ? uv1 : uv0;
  if (ref.transform) {
    const UvTransform& t = *ref.transform;
    const float c = std::cos(t.rotation), s = std::sin(t.rotation);
    uv *= t.scale;
    uv = {c * uv.x + s * uv.y, -s * uv.x + c * uv.y};  // glTF's rotation matrix
    uv += t.offset;
  }
  return uv;
}

template <class T>
T interpolate(const std::vector<T>& values, const MeshPrimitive& primitive, std::uint32_t triangle, glm::vec2 b) {
  const std::size_t base = static_cast<std::size_t>(triangle) * 3;
  const T& v0 = values[primitive.indices[base]];
  const T& v1 = values[primitive.indices[base + 1]];
  const T& v2 = values[primitive.indices[base + 2]];
  return (1.0f - b.x - b.y) * v0 + b.x * v1 + b.y * v2;
}

}  // namespace

glm::vec4 sample_texture(const Scene& scene, const TextureRef& ref, glm::vec2 uv0, glm::vec2 uv1, bool srgb) {
  const TextureImage& image = scene.images[static_cast<std::size_t>(ref.image)];
  if (image.width <= 0 || image.height <= 0) return glm::vec4(1.0f);
  const glm::vec2 uv = transformed_uv(ref, uv0, uv1);
  const float x = wrap(uv.x, ref.wrap_s) * static_cast<float>(image.width);
  const float y = wrap(uv.y, ref.wrap_t) * static_cast<float>(image.height);
  if (ref.mag_filter == FilterMode::nearest) {
    return fetch(image, wrap_texel(static_cast<int>(std::floor(x)), image.width, ref.wrap_s),
                 wrap_texel(static_cast<int>(std::floor(y)), image.height, ref.wrap_t), srgb);
  }
  const float fx = x - 0.5f, fy = y - 0.5f;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  const int xa = wrap_texel(x0, image.width, ref.wrap_s), xb = wrap_texel(x0 + 1, image.width, ref.wrap_s);
  const int ya = wrap_texel(y0, image.height, ref.wrap_t), yb = wrap_texel(y0 + 1, image.height, ref.wrap_t);
  const glm::vec4 top = glm::mix(fetch(image, xa, ya, srgb), fetch(image, xb, ya, srgb), tx);
  const glm::vec4 bottom = glm::mix(fetch(image, xa, yb, srgb), fetch(image, xb, yb, srgb), tx);
  return glm::mix(top, bottom, ty);
}

float surface_alpha(const Scene& scene, const Material& material, const MeshPrimitive& primitive,
                    std::uint32_t triangle, glm::vec2 barycentric) {
  float alpha = material.base_color_factor.a;
  if (!primitive.colors.empty()) alpha *= interpolate(primitive.colors, primitive, triangle, barycentric).a;
  if (material.base_color_texture.present()) {
    const glm::vec2 uv0 = primitive.texcoords0.empty() ? glm::vec2(0.0f)
                                                       : interpolate(primitive.texcoords0, primitive, triangle, barycentric);
    const glm::vec2 uv1 = primitive.texcoords1.empty() ? glm::vec2(0.0f)
                                                       : interpolate(primitive.texcoords1, primitive, triangle, barycentric);
    alpha *= sample_texture(scene, material.base_color_texture, uv0, uv1, false).a;
  }
  return alpha;
}

float hash_to_unit(float a, float b, float c, std::uint32_t d) {
  std::uint64_t h = mix64(std::bit_cast<std::uint32_t>(a));
  h = mix64(h ^ std::bit_cast<std::uint32_t>(b));
  h = mix64(h ^ std::bit_cast<std::uint32_t>(c));
  h = mix64(h ^ d);
  return static_cast<float>(h >> 40) * 0x1p-24f;
}

SurfacePoint resolve_surface(const SceneGeometry& geometry, const TraceHit& hit, const glm::vec3& direction) {
  const Scene& scene = geometry.scene();
  const InstanceShading& instance = geometry.instances()[static_cast<std::size_t>(hit.target.instance)];
  const MeshPrimitive& primitive = geometry.primitive(hit.target);
  const Material& material = geometry.material_of(primitive);
  const glm::vec2 b = hit.barycentric;
  const std::size_t base = static_cast<std::size_t>(hit.triangle) * 3;
  const glm::vec3& p0 = primitive.positions[primitive.indices[base]];
  const glm::vec3& p1 = primitive.positions[primitive.indices[base + 1]];
  const glm::vec3& p2 = primitive.positions[primitive.indices[base + 2]];

  SurfacePoint surface;
  surface.material = &material;
  const glm::vec3 object_position = (1.0f - b.x - b.y) * p0 + b.x * p1 + b.y * p2;
  surface.position = glm::vec3(instance.world_from_object * glm::vec4(object_position, 1.0f));
  glm::vec3 ng = instance.normal_from_object * glm::cross(p1 - p0, p2 - p0);
  const float ng_length = glm::length(ng);
  ng = ng_length > 0.0f ? ng / ng_length : -direction;
  glm::vec3 ns = primitive.normals.empty() ? ng
                                           : instance.normal_from_object * interpolate(primitive.normals, primitive, hit.triangle, b);
  const float ns_length = glm::length(ns);
  ns = ns_length > 0.0f && std::isfinite(ns_length) ? ns / ns_length : ng;

  if (!primitive.texcoords0.empty()) surface.uv0 = interpolate(primitive.texcoords0, primitive, hit.triangle, b);
  if (!primitive.texcoords1.empty()) surface.uv1 = interpolate(primitive.texcoords1, primitive, hit.triangle, b);

  if (material.normal_texture.present()) {
    const glm::mat3 world_from_object3(instance.world_from_object);
    glm::vec3 tangent;
    float handedness = 1.0f;
    if (!primitive.tangents.empty()) {
      const glm::vec4 t = interpolate(primitive.tangents, primitive, hit.triangle, b);
      tangent = world_from_object3 * glm::vec3(t);
      handedness = t.w < 0.0f ? -1.0f : 1.0f;
    } else {
      // Per-triangle tangent from the UV layout (dP/du) when the file gives none.
      const auto& uvs = material.normal_texture.texcoord == 1 ? primitive.texcoords1 : primitive.texcoords0;
      glm::vec3 dp_du(0.0f);
      if (!uvs.empty()) {
        const glm::vec2 d1 = uvs[primitive.indices[base + 1]] - uvs[primitive.indices[base]];
        const glm::vec2 d2 = uvs[primitive.indices[base + 2]] - uvs[primitive.indices[base]];
        const float det = d1.x * d2.y - d1.y * d2.x;
        if (std::abs(det) > 1e-12f) {
          dp_du = ((p1 - p0) * d2.y - (p2 - p0) * d1.y) / det;
          handedness = det < 0.0f ? -1.0f : 1.0f;
        }
      }
      tangent = world_from_object3 * dp_du;
    }
    tangent -= ns * glm::dot(ns, tangent);
    if (glm::dot(tangent, tangent) > 1e-20f) {
      tangent = glm::normalize(tangent);
      const glm::vec3 bitangent = glm::cross(ns, tangent) * handedness;
      const glm::vec4 texel = sample_texture(scene, material.normal_texture, surface.uv0, surface.uv1, false);
      const float scale = material.normal_texture.scale;
      const glm::vec3 local(scale * (2.0f * texel.x - 1.0f), scale * (2.0f * texel.y - 1.0f), 2.0f * texel.z - 1.0f);
      const glm::vec3 mapped = local.x * tangent + local.y * bitangent + local.z * ns;
      if (glm::dot(mapped, mapped) > 1e-20f) ns = glm::normalize(mapped);
    }
  }

  surface.front_face = glm::dot(ng, direction) < 0.0f;
  if (!surface.front_face) {
    ng = -ng;
    ns = -ns;
  }
  surface.geometric_normal = ng;
  surface.shading_normal = ns;

  glm::vec4 base_color = material.base_color_factor;
  if (material.base_color_texture.present())
    base_color *= sample_texture(scene, material.base_color_texture, surface.uv0, surface.uv1, true);
  if (!primitive.colors.empty()) base_color *= interpolate(primitive.colors, primitive, hit.triangle, b);
  surface.base_color = glm::vec3(base_color);
  surface.alpha = base_color.a;
  surface.metallic = material.metallic_factor;
  surface.roughness = material.roughness_factor;
  if (material.metallic_roughness_texture.present()) {
    const glm::vec4 texel = sample_texture(scene, material.metallic_roughness_texture, surface.uv0, surface.uv1, false);
    surface.roughness *= texel.y;
    surface.metallic *= texel.z;
  }
  surface.metallic = std::clamp(surface.metallic, 0.0f, 1.0f);
  surface.roughness = std::clamp(surface.roughness, 0.0f, 1.0f);
  if (surface.front_face || material.double_sided) {
    glm::vec3 emission = material.emissive_factor * material.emissive_strength;
    if (material.emissive_texture.present() && emission != glm::vec3(0.0f))
      emission *= glm::vec3(sample_texture(scene, material.emissive_texture, surface.uv0, surface.uv1, true));
    surface.emission = emission;
  }
  if (material.occlusion_texture.present()) {
    const float occluded = sample_texture(scene, material.occlusion_texture, surface.uv0, surface.uv1, false).x;
    surface.occlusion = 1.0f + material.occlusion_texture.scale * (occluded - 1.0f);
  }
  return surface;
}

}  // namespace camanim::render
