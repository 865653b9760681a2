// What a ray hit: world position, normals and the glTF material evaluated
// there (textures, vertex colours, normal map), ready for shading.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "camanim/render/ray_footprint.hpp"
#include "camanim/render/ray_tracer.hpp"
#include "camanim/render/texture_sampler.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim::render {

// Both TEXCOORD sets at a point and how they change across the lookup's footprint.
struct TexCoords {
  glm::vec2 uv0{0.0f}, uv1{0.0f};
  UvFootprint footprint0, footprint1;
};

struct SurfacePoint {
  glm::vec3 position{0.0f};
  glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};  // unit, on the side the ray came from
  glm::vec3 shading_normal{0.0f, 0.0f, 1.0f};    // unit, interpolated and normal-mapped, same side
  bool front_face = true;  // the ray hit the side the glTF winding calls front
  float time = 0.0f;       // the ray's time over the exposure: rays leaving this point keep it
  TexCoords texcoords;
  const Material* material = nullptr;
  // The material at this point (linear values).
  glm::vec3 base_color{1.0f};
  float alpha = 1.0f;
  float metallic = 1.0f;
  float roughness = 1.0f;
  float clearcoat = 0.0f;  // KHR_materials_clearcoat
  float clearcoat_roughness = 0.0f;
  glm::vec3 coat_normal{0.0f, 0.0f, 1.0f};  // unit, same side: the coat's normal map or the unmapped normal
  glm::vec3 emission{0.0f};  // radiance leaving the surface towards the ray
  float occlusion = 1.0f;    // baked ambient occlusion (occlusionTexture)
};

// Resolves a hit of the ray (origin, direction); textures are filtered over
// `footprint` transferred to the hit (an empty footprint: point lookups).
SurfacePoint resolve_surface(const SceneGeometry& geometry, const TraceHit& hit, const glm::vec3& direction,
                             const RayFootprint& footprint);

// Texture lookup with the sampler's wrap, filter and mipmap modes and
// KHR_texture_transform (which scales the footprint too); `srgb` decodes colour
// textures to linear. Returns RGBA in [0, 1].
glm::vec4 sample_texture(const TextureSet& textures, const TextureRef& ref, const TexCoords& coords, bool srgb);

// The UV footprint of a triangle's TEXCOORD set `uvs` for a footprint on its plane:
// the barycentric derivatives of the hit point (least squares in the plane of the
// world-space edges `edge1` = p1 - p0 and `edge2` = p2 - p0) mapped through the UVs.
UvFootprint uv_footprint(const SurfaceFootprint& footprint, const glm::vec3& edge1, const glm::vec3& edge2,
                         glm::vec2 uv_p0, glm::vec2 uv_p1, glm::vec2 uv_p2);

// Base-colour alpha (factor, texture at level 0 and COLOR_0) at a point of a triangle; for alpha filters.
float surface_alpha(const SceneGeometry& geometry, const Material& material, const MeshPrimitive& primitive,
                    std::uint32_t triangle, glm::vec2 barycentric);

// A reproducible uniform number in [0, 1) from a ray and a triangle (stochastic transparency).
float hash_to_unit(float a, float b, float c, std::uint32_t d);

}  // namespace camanim::render
