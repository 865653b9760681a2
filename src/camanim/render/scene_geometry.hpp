// How the renderer lays out a Scene for ray tracing: meshes drawn once are
// flattened into world space, meshes drawn by several nodes become instances.
// Shading looks hits up here; no Embree types appear.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/scene/scene.hpp"

namespace camanim::render {

// One drawn copy of a mesh.
struct InstanceShading {
  int mesh = -1;
  glm::mat4 world_from_object{1.0f};
  glm::mat3 normal_from_object{1.0f};  // inverse transpose: keeps normals outward even when mirrored
  bool flattened = false;              // its triangles are stored in world space in the top-level BVH
};

// A hit resolved to scene data.
struct HitTarget {
  int instance = -1;
  int primitive = -1;  // index into the mesh's primitives
};

class SceneGeometry {
 public:
  explicit SceneGeometry(const Scene& scene);

  const Scene& scene() const { return *scene_; }
  const std::vector<InstanceShading>& instances() const { return instances_; }
  // Meshes that need their own BVH (drawn by two or more instances).
  bool is_shared(int mesh) const { return instance_count_[static_cast<std::size_t>(mesh)] > 1; }

  const MeshPrimitive& primitive(const HitTarget& target) const;
  const Material& material(const HitTarget& target) const;  // the glTF default material when none
  const Material& material_of(const MeshPrimitive& primitive) const;

 private:
  const Scene* scene_;
  std::vector<InstanceShading> instances_;
  std::vector<int> instance_count_;
  Material default_material_;
};

}  // namespace camanim::render
