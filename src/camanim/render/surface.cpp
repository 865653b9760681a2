#include "camanim/render/surface.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "camanim/image/srgb.hpp"
#include "camanim/render/sampling.hpp"

namespace camanim::render {

namespace {

// KHR_texture_transform's linear part (scale, then rotation), for coordinates and their derivatives.
glm::vec2 scale_rotate(const UvTransform& t, glm::vec2 uv) {
  const float c = std::cos(t.rotation), s = std::sin(t.rotation);
  uv *= t.scale;
  return {c * uv.x + s * uv.y, -s * uv.x + c * uv.y};  // glTF's rotation matrix
}

template <class T>
T interpolate(const std::vector<T>& values, const MeshPrimitive& primitive, std::uint32_t triangle, glm::vec2 b) {
  const std::size_t base = static_cast<std::size_t>(triangle) * 3;
  const T& v0 = values[primitive.indices[base]];
  const T& v1 = values[primitive.indices[base + 1]];
  const T& v2 = values[primitive.indices[base + 2]];
  return (1.0f - b.x - b.y) * v0 + b.x * v1 + b.y * v2;
}

// Where `ref` looks up at `coords`: its TEXCOORD set through its KHR_texture_transform.
TexelPlan plan_lookup(const TextureSet& textures, const TextureRef& ref, const TexCoords& coords) {
  glm::vec2 uv = ref.texcoord == 1 ? coords.uv1 : coords.uv0;
  UvFootprint footprint = ref.texcoord == 1 ? coords.footprint1 : coords.footprint0;
  if (ref.transform) {
    uv = scale_rotate(*ref.transform, uv) + ref.transform->offset;
    footprint.d_dx = scale_rotate(*ref.transform, footprint.d_dx);
    footprint.d_dy = scale_rotate(*ref.transform, footprint.d_dy);
  }
  return textures.plan(ref, uv, footprint);
}

// The texture lookups of one surface point: a texture that reads the same
// texels as the one before it (same size, sampler and coordinates) reuses its plan.
class PointLookups {
 public:
  PointLookups(const TextureSet& textures, const TexCoords& coords) : textures_(textures), coords_(coords) {}
  glm::vec4 sample(const TextureRef& ref, bool srgb) {
    if (planned_ == nullptr || !textures_.shares_plan(*planned_, ref)) {
      plan_ = plan_lookup(textures_, ref, coords_);
      planned_ = &ref;
    }
    return textures_.read(ref, plan_, srgb);
  }

 private:
  const TextureSet& textures_;
  const TexCoords& coords_;
  const TextureRef* planned_ = nullptr;
  TexelPlan plan_;
};

bool has_texture(const Material& material) {
  return material.base_color_texture.present() || material.metallic_roughness_texture.present() ||
         material.normal_texture.present() || material.emissive_texture.present() || material.occlusion_texture.present() ||
         material.clearcoat_texture.present() || material.clearcoat_roughness_texture.present() ||
         material.clearcoat_normal_texture.present();
}

}  // namespace

glm::vec4 sample_texture(const TextureSet& textures, const TextureRef& ref, const TexCoords& coords, bool srgb) {
  return textures.read(ref, plan_lookup(textures, ref, coords), srgb);
}

UvFootprint uv_footprint(const SurfaceFootprint& footprint, const glm::vec3& edge1, const glm::vec3& edge2,
                         glm::vec2 uv_p0, glm::vec2 uv_p1, glm::vec2 uv_p2) {
  const float a = glm::dot(edge1, edge1), b = glm::dot(edge1, edge2), c = glm::dot(edge2, edge2);
  const float determinant = a * c - b * b;
  if (!(std::abs(determinant) > 1e-30f)) return {};
  const glm::vec2 du1 = uv_p1 - uv_p0, du2 = uv_p2 - uv_p0;
  const auto map = [&](const glm::vec3& dp) {
    const float r1 = glm::dot(edge1, dp), r2 = glm::dot(edge2, dp);
    const float db1 = (c * r1 - b * r2) / determinant, db2 = (a * r2 - b * r1) / determinant;
    return du1 * db1 + du2 * db2;
  };
  return {map(footprint.dp_dx), map(footprint.dp_dy), kMaxAnisotropy};
}

float surface_alpha(const SceneGeometry& geometry, const Material& material, const MeshPrimitive& primitive,
                    std::uint32_t triangle, glm::vec2 barycentric) {
  float alpha = material.base_color_factor.a;
  if (!primitive.colors.empty()) alpha *= interpolate(primitive.colors, primitive, triangle, barycentric).a;
  if (material.base_color_texture.present()) {
    TexCoords coords;
    if (!primitive.texcoords0.empty()) coords.uv0 = interpolate(primitive.texcoords0, primitive, triangle, barycentric);
    if (!primitive.texcoords1.empty()) coords.uv1 = interpolate(primitive.texcoords1, primitive, triangle, barycentric);
    alpha *= sample_texture(geometry.textures(), material.base_color_texture, coords, true).a;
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

SurfacePoint resolve_surface(const SceneGeometry& geometry, const TraceHit& hit, const glm::vec3& direction,
                             const RayFootprint& footprint) {
  const TextureSet& textures = geometry.textures();
  // At the hit's time: an animated instance shades where the ray found it.
  const InstanceTransform instance = geometry.transform_at(hit.target.instance, hit.time);
  const MeshPrimitive& primitive = geometry.primitive(hit.target);
  const Material& material = geometry.material_of(primitive);
  const glm::vec2 b = hit.barycentric;
  const std::size_t base = static_cast<std::size_t>(hit.triangle) * 3;
  const glm::vec3& p0 = primitive.positions[primitive.indices[base]];
  const glm::vec3& p1 = primitive.positions[primitive.indices[base + 1]];
  const glm::vec3& p2 = primitive.positions[primitive.indices[base + 2]];

  SurfacePoint surface;
  surface.material = &material;
  surface.time = hit.time;
  const glm::vec3 object_position = (1.0f - b.x - b.y) * p0 + b.x * p1 + b.y * p2;
  surface.position = glm::vec3(instance.world_from_object * glm::vec4(object_position, 1.0f));
  glm::vec3 ng = instance.normal_from_object * glm::cross(p1 - p0, p2 - p0);
  const float ng_length = glm::length(ng);
  ng = ng_length > 0.0f ? ng / ng_length : -direction;
  glm::vec3 ns = primitive.normals.empty() ? ng
                                           : instance.normal_from_object * interpolate(primitive.normals, primitive, hit.triangle, b);
  const float ns_length = glm::length(ns);
  ns = ns_length > 0.0f && std::isfinite(ns_length) ? ns / ns_length : ng;

  TexCoords& coords = surface.texcoords;
  if (!primitive.texcoords0.empty()) coords.uv0 = interpolate(primitive.texcoords0, primitive, hit.triangle, b);
  if (!primitive.texcoords1.empty()) coords.uv1 = interpolate(primitive.texcoords1, primitive, hit.triangle, b);
  if (!footprint.empty() && has_texture(material)) {
    const glm::mat3 world_from_object3(instance.world_from_object);
    const glm::vec3 edge1 = world_from_object3 * (p1 - p0), edge2 = world_from_object3 * (p2 - p0);
    const SurfaceFootprint on_surface = transfer_footprint(footprint, hit.t, direction, ng);
    const auto footprint_of = [&](const std::vector<glm::vec2>& uvs) {
      if (uvs.empty()) return UvFootprint{};
      return uv_footprint(on_surface, edge1, edge2, uvs[primitive.indices[base]], uvs[primitive.indices[base + 1]],
                          uvs[primitive.indices[base + 2]]);
    };
    coords.footprint0 = footprint_of(primitive.texcoords0);
    coords.footprint1 = footprint_of(primitive.texcoords1);
    if (!footprint.anisotropic) coords.footprint0.max_anisotropy = coords.footprint1.max_anisotropy = 1;
  }

  PointLookups lookups(textures, coords);
  const glm::vec3 unmapped = ns;
  // A tangent-space normal map applied to the interpolated normal (the base's, or the clear coat's).
  const auto map_normal = [&](const TextureRef& map) {
    const glm::mat3 world_from_object3(instance.world_from_object);
    glm::vec3 tangent;
    float handedness = 1.0f;
    if (!primitive.tangents.empty()) {
      const glm::vec4 t = interpolate(primitive.tangents, primitive, hit.triangle, b);
      tangent = world_from_object3 * glm::vec3(t);
      handedness = t.w < 0.0f ? -1.0f : 1.0f;
    } else {
      // Per-triangle tangent from the UV layout (dP/du) when the file gives none.
      const auto& uvs = map.texcoord == 1 ? primitive.texcoords1 : primitive.texcoords0;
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
    tangent -= unmapped * glm::dot(unmapped, tangent);
    if (glm::dot(tangent, tangent) > 1e-20f) {
      tangent = glm::normalize(tangent);
      const glm::vec3 bitangent = glm::cross(unmapped, tangent) * handedness;
      const glm::vec4 texel = lookups.sample(map, false);
      const float scale = map.scale;
      const glm::vec3 local(scale * (2.0f * texel.x - 1.0f), scale * (2.0f * texel.y - 1.0f), 2.0f * texel.z - 1.0f);
      const glm::vec3 mapped = local.x * tangent + local.y * bitangent + local.z * unmapped;
      if (glm::dot(mapped, mapped) > 1e-20f) return glm::normalize(mapped);
    }
    return unmapped;
  };
  if (material.normal_texture.present()) ns = map_normal(material.normal_texture);
  glm::vec3 coat_normal = material.clearcoat_factor > 0.0f && material.clearcoat_normal_texture.present()
                              ? map_normal(material.clearcoat_normal_texture)
                              : unmapped;

  surface.front_face = glm::dot(ng, direction) < 0.0f;
  if (!surface.front_face) {
    ng = -ng;
    ns = -ns;
    coat_normal = -coat_normal;
  }
  surface.geometric_normal = ng;
  surface.shading_normal = ns;
  surface.coat_normal = coat_normal;

  glm::vec4 base_color = material.base_color_factor;
  if (material.base_color_texture.present())
    base_color *= lookups.sample(material.base_color_texture, true);
  if (!primitive.colors.empty()) base_color *= interpolate(primitive.colors, primitive, hit.triangle, b);
  surface.base_color = glm::vec3(base_color);
  surface.alpha = base_color.a;
  surface.metallic = material.metallic_factor;
  surface.roughness = material.roughness_factor;
  if (material.metallic_roughness_texture.present()) {
    const glm::vec4 texel = lookups.sample(material.metallic_roughness_texture, false);
    surface.roughness *= texel.y;
    surface.metallic *= texel.z;
  }
  surface.metallic = std::clamp(surface.metallic, 0.0f, 1.0f);
  surface.roughness = std::clamp(surface.roughness, 0.0f, 1.0f);
  if (material.clearcoat_factor > 0.0f) {
    surface.clearcoat = material.clearcoat_factor;
    if (material.clearcoat_texture.present()) surface.clearcoat *= lookups.sample(material.clearcoat_texture, false).x;
    surface.clearcoat_roughness = material.clearcoat_roughness_factor;
    if (material.clearcoat_roughness_texture.present())
      surface.clearcoat_roughness *= lookups.sample(material.clearcoat_roughness_texture, false).y;
    surface.clearcoat = std::clamp(surface.clearcoat, 0.0f, 1.0f);
    surface.clearcoat_roughness = std::clamp(surface.clearcoat_roughness, 0.0f, 1.0f);
  }
  if (surface.front_face || material.double_sided) {
    glm::vec3 emission = material.emissive_factor * material.emissive_strength;
    if (material.emissive_texture.present() && emission != glm::vec3(0.0f))
      emission *= glm::vec3(lookups.sample(material.emissive_texture, true));
    surface.emission = emission;
  }
  if (material.occlusion_texture.present()) {
    const float occluded = lookups.sample(material.occlusion_texture, false).x;
    surface.occlusion = 1.0f + material.occlusion_texture.scale * (occluded - 1.0f);
  }
  return surface;
}

}  // namespace camanim::render
