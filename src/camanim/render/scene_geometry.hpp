// How the renderer lays out a Scene for ray tracing: a mesh drawn by several
// nodes is built once and drawn through Embree instances, except small meshes
// (under kSmallMesh triangles) in scenes that stay within kFlattenBudget, which
// are copied into world space: for them two-level traversal costs more than copies.
// Shading looks hits up here; no Embree types appear.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/render/instance_motion.hpp"
#include "camanim/render/texture_sampler.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim::render {

// One drawn copy of a mesh.
struct InstanceShading {
  int mesh = -1;
  glm::mat4 world_from_object{1.0f};
  glm::mat3 normal_from_object{1.0f};  // inverse transpose: keeps normals outward even when mirrored
  bool flattened = false;              // its triangles are stored in world space in the top-level BVH
  // Some animation of the file moves it: always an Embree instance, whose
  // transform the frame's motion (SceneGeometry::motion) replaces.
  bool movable = false;
};

// An instance's transforms at one ray time.
struct InstanceTransform {
  glm::mat4 world_from_object{1.0f};
  glm::mat3 normal_from_object{1.0f};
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

  // The instance's transforms at ray time `time` in [0, 1] over the frame's
  // exposure: the stored ones for instances that do not move, else the frame's motion.
  InstanceTransform transform_at(int instance, float time) const {
    const InstanceShading& shading = instances_[static_cast<std::size_t>(instance)];
    if (!shading.movable) return {shading.world_from_object, shading.normal_from_object};
    const std::optional<InstanceTransform>& held = held_[static_cast<std::size_t>(instance)];
    return held ? *held : moving_transform(instance, time);
  }
  bool has_movable_instances() const { return movable_count_ > 0; }
  // The time steps of a movable instance over the frame's exposure (set before
  // each frame renders, never while one does); its rest pose until then.
  const std::vector<TransformStep>& motion(int instance) const { return motion_[static_cast<std::size_t>(instance)]; }
  void set_motion(int instance, std::vector<TransformStep> steps);

  const MeshPrimitive& primitive(const HitTarget& target) const;
  const Material& material(const HitTarget& target) const;  // the glTF default material when none
  const Material& material_of(const MeshPrimitive& primitive) const;

 private:
  const Scene* scene_;
  std::vector<InstanceShading> instances_;
  InstanceTransform moving_transform(int instance, float time) const;

  std::vector<bool> instanced_;
  std::vector<std::vector<TransformStep>> motion_;  // per instance; empty unless movable
  // A movable instance's transforms while its motion has one step (an instant,
  // or a pose at rest): the same for every ray, so worked out once a frame.
  std::vector<std::optional<InstanceTransform>> held_;
  std::size_t movable_count_ = 0;
  Material default_material_;
  TextureSet textures_;
};

}  // namespace camanim::render
