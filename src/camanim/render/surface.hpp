// What a ray hit: world position, normals and the glTF material evaluated
// there (textures, vertex colours, normal map), ready for shading.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "camanim/render/ray_tracer.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim::render {

struct SurfacePoint {
  glm::vec3 position{0.0f};
  glm::vec3 geometric_normal{0.0f, 0.0f, 1.0f};  // unit, on the side the ray came from
  glm::vec3 shading_normal{0.0f, 0.0f, 1.0f};    // unit, interpolated and normal-mapped, same side
  bool front_face = true;  // the ray hit the side the glTF winding calls front
  glm::vec2 uv0{0.0f}, uv1{0.0f};
  const Material* material = nullptr;
  // The material at this point (linear values).
  glm::vec3 base_color{1.0f};
  float alpha = 1.0f;
  float metallic = 1.0f;
  float roughness = 1.0f;
  glm::vec3 emission{0.0f};  // radiance leaving the surface towards the ray
  float occlusion = 1.0f;    // baked ambient occlusion (occlusionTexture)
};

// Resolves a hit of the ray (origin, direction).
SurfacePoint resolve_surface(const SceneGeometry& geometry, const TraceHit& hit, const glm::vec3& direction);

// Texture lookup with the sampler's wrap and filter modes and KHR_texture_transform;
// `srgb` decodes colour textures to linear. Returns raw RGBA in [0, 1].
glm::vec4 sample_texture(const Scene& scene, const TextureRef& ref, glm::vec2 uv0, glm::vec2 uv1, bool srgb);

// Base-colour alpha (factor, texture and COLOR_0) at a point of a triangle; for alpha filters.
float surface_alpha(const Scene& scene, const Material& material, const MeshPrimitive& primitive,
                    std::uint32_t triangle, glm::vec2 barycentric);

// A reproducible uniform number in [0, 1) from a ray and a triangle (stochastic transparency).
float hash_to_unit(float a, float b, float c, std::uint32_t d);

}  // namespace camanim::render
