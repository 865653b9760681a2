// The renderer's view of a glTF scene: flattened, validated and in world units.
// Built by load_gltf(); the render module builds its Embree scene from this.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/image/texture_image.hpp"
#include "camanim/scene/scene_animation.hpp"

namespace camanim {

enum class WrapMode : std::uint8_t { repeat, clamp_to_edge, mirrored_repeat };
enum class FilterMode : std::uint8_t { nearest, linear };
// How a minified lookup uses mip levels (glTF minFilter): none (NEAREST, LINEAR),
// the nearest level (*_MIPMAP_NEAREST) or a blend of the two nearest (*_MIPMAP_LINEAR).
enum class MipmapMode : std::uint8_t { none, nearest, linear };

// KHR_texture_transform, applied as uv' = T * R * S * uv (glTF order).
struct UvTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  // radians
  glm::vec2 scale{1.0f};
};

struct TextureRef {
  int image = -1;  // index into Scene::images; -1 = no texture
  int texcoord = 0;  // TEXCOORD_n set (0 or 1)
  WrapMode wrap_s = WrapMode::repeat;
  WrapMode wrap_t = WrapMode::repeat;
  FilterMode mag_filter = FilterMode::linear;
  FilterMode min_filter = FilterMode::linear;   // within a mip level
  MipmapMode mipmap = MipmapMode::linear;       // undefined minFilter: trilinear
  std::optional<UvTransform> transform;
  float scale = 1.0f;  // normalTexture.scale or occlusionTexture.strength
  bool present() const { return image >= 0; }
};

enum class AlphaMode : std::uint8_t { opaque, mask, blend };

// glTF 2.0 metallic-roughness material; factors are linear.
struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};
  float metallic_factor = 1.0f;
  float roughness_factor = 1.0f;
  glm::vec3 emissive_factor{0.0f};
  float emissive_strength = 1.0f;  // KHR_materials_emissive_strength
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  TextureRef base_color_texture;          // sRGB
  TextureRef metallic_roughness_texture;  // linear, B = metallic, G = roughness
  TextureRef normal_texture;              // linear, tangent space
  TextureRef emissive_texture;            // sRGB
  TextureRef occlusion_texture;           // linear, R channel
  // KHR_materials_clearcoat (0 = no coat).
  float clearcoat_factor = 0.0f;
  float clearcoat_roughness_factor = 0.0f;
  TextureRef clearcoat_texture;            // linear, R channel
  TextureRef clearcoat_roughness_texture;  // linear, G channel
  TextureRef clearcoat_normal_texture;     // linear, tangent space; none = the unmapped normal
};

// One glTF primitive as an indexed triangle list in object space.
// Optional attributes are either empty or have one entry per vertex.
struct MeshPrimitive {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // always filled: computed when the file has none
  std::vector<glm::vec4> tangents;  // xyz + handedness w; empty when absent
  std::vector<glm::vec2> texcoords0;
  std::vector<glm::vec2> texcoords1;
  std::vector<glm::vec4> colors;    // COLOR_0 as linear RGBA
  std::vector<std::uint32_t> indices;  // 3 per triangle; degenerate triangles kept
  int material = -1;  // index into Scene::materials; -1 = glTF default material
  std::size_t triangle_count() const { return indices.size() / 3; }
};

struct Mesh {
  std::string name;
  std::vector<MeshPrimitive> primitives;
};

// A node that draws a mesh; several instances may share one mesh.
struct MeshInstance {
  int mesh = -1;
  glm::dmat4 world_from_object{1.0};
  int node = -1;  // glTF node index, for messages
  // det(world_from_object) < 0 (glTF: the front face winds clockwise). The mesh is
  // stored as in the file, so normals transformed by the inverse transpose (the
  // stored normals, or an object-space geometric normal) already face correctly;
  // a geometric normal computed from world-space vertices (cross of transformed
  // edges) points to the back and must be negated for a mirrored instance.
  bool mirrored = false;
};

enum class LightType : std::uint8_t { directional, point, spot };

// KHR_lights_punctual in world space. Intensity in the glTF units:
// lux for directional, candela for point and spot.
struct PunctualLight {
  std::string name;
  LightType type = LightType::point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float range = 0.0f;  // 0 = infinite
  float inner_cone_angle = 0.0f;
  float outer_cone_angle = 0.7853981633974483f;
  glm::dvec3 position{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit, the way the light shines
  int node = -1;  // glTF node index
};

// A glTF camera placed by its node; usable as a preview viewpoint or keyframe.
struct SceneCamera {
  std::string name;
  bool perspective = true;
  double yfov = 0.8;           // radians (perspective)
  double aspect_ratio = 0.0;   // 0 = not given
  double xmag = 1.0, ymag = 1.0;  // orthographic half extents
  double znear = 0.01;
  double zfar = 0.0;  // 0 = infinite
  glm::dmat4 world_from_camera{1.0};
  int node = -1;
};

struct Bounds {
  glm::dvec3 lower{std::numeric_limits<double>::infinity()};
  glm::dvec3 upper{-std::numeric_limits<double>::infinity()};
  bool empty() const { return lower.x > upper.x; }
  void extend(const glm::dvec3& p) {
    lower = glm::min(lower, p);
    upper = glm::max(upper, p);
  }
};

struct Scene {
  std::string source;  // file path, for messages
  std::vector<TextureImage> images;
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<MeshInstance> instances;
  std::vector<PunctualLight> lights;
  std::vector<SceneCamera> cameras;
  SceneAnimation animation;  // node animation; instances are placed at rest
  Bounds world_bounds;  // over all instanced geometry, at rest
  std::vector<std::string> warnings;

  std::size_t instanced_triangle_count() const;  // sum over instances
  std::size_t unique_triangle_count() const;     // sum over meshes, each counted once
  std::size_t primitive_count() const;           // over meshes, each counted once
};

}  // namespace camanim
