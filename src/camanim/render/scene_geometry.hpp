// How the renderer lays out a Scene for ray tracing: a mesh drawn by several
// nodes is built once and drawn through Embree instances, except small meshes
// (under kSmallMesh triangles) in scenes that stay within kFlattenBudget, which
// are copied into world space: for them two-level traversal costs more than copies.
// Shading looks hits up here; no Embree types appear.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/render/texture_sampler.hpp"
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
  const TextureSet& textures() const { return textures_; }  // mip pyramids, built with the geometry
  const std::vector<InstanceShading>& instances() const { return instances_; }
  // Meshes that get their own BVH and are drawn as instances.
  bool is_instanced(int mesh) const { return instanced_[static_cast<std::size_t>(mesh)]; }

  static constexpr std::size_t kSmallMesh = 4096;
  static constexpr std::size_t kFlattenBudget = 4'000'000;

  const MeshPrimitive& primitive(const HitTarget& target) const;
  const Material& material(const HitTarget& target) const;  // the glTF default material when none
  const Material& material_of(const MeshPrimitive& primitive) const;

 private:
  const Scene* scene_;
  std::vector<InstanceShading> instances_;
  std::vector<bool> instanced_;
  Material default_material_;
  TextureSet textures_;
};

}  // namespace camanim::render
