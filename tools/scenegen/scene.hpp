// The generator's in-memory scene: exactly what goes into the glTF file
// (materials, textures, meshes, instancing nodes, punctual lights, a camera).
#pragma once

#include "mesh.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scenegen {

// An encoded image (PNG bytes) embedded in the GLB's binary chunk.
struct EncodedImage {
  std::string name;
  std::vector<unsigned char> png;
};

// glTF metallic-roughness material; colours are linear RGB.
struct Material {
  std::string name;
  glm::vec3 base_color{1.0f};
  float metallic = 0.0f;
  float roughness = 1.0f;
  glm::vec3 emissive{0.0f};
  float emissive_strength = 1.0f;  // KHR_materials_emissive_strength when != 1
  // Indices into Scene::images; each gets its own glTF texture (repeat sampler).
  std::optional<int> base_color_image;
  std::optional<int> metallic_roughness_image;
  std::optional<int> normal_image;
};

struct Primitive {
  MeshData geometry;
  int material = 0;
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::size_t triangle_count() const;
};

enum class LightType { directional, point };

// KHR_lights_punctual: directional intensity in lux, point in candela.
struct Light {
  std::string name;
  LightType type = LightType::point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
};

// A root node (the scene is flat: no hierarchy). It places at most one of
// mesh, light or camera.
struct Node {
  std::string name;
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  std::optional<int> mesh;
  std::optional<int> light;
  bool camera = false;
};

struct PerspectiveCamera {
  std::string name;
  double yfov_degrees = 50.0;  // vertical; written to glTF in radians
  float aspect_ratio = 16.0f / 9.0f;
  float znear = 0.05f;
  float zfar = 500.0f;
};

struct Scene {
  std::string name;
  std::vector<EncodedImage> images;
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<Light> lights;
  PerspectiveCamera camera;
  std::vector<Node> nodes;

  int add_material(Material material);
  int add_mesh(Mesh mesh);
  int add_light(Light light);
  void add_mesh_instance(std::string name, int mesh, glm::vec3 translation,
                         glm::quat rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f));

  std::size_t unique_triangle_count() const;
  // Triangles after instancing: sum over nodes of their mesh's triangles.
  std::size_t instanced_triangle_count() const;
};

// Rotation that turns a node's local -Z (where glTF cameras and lights point)
// toward `direction`, keeping its local +Y as close to `up` as possible.
glm::quat rotation_looking_along(glm::vec3 direction, glm::vec3 up = glm::vec3(0, 1, 0));

}  // namespace scenegen
