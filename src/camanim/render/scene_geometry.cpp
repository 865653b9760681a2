#include "camanim/render/scene_geometry.hpp"

namespace camanim::render {

SceneGeometry::SceneGeometry(const Scene& scene)
    : scene_(&scene), instanced_(scene.meshes.size(), false), textures_(scene) {
  std::vector<int> instance_count(scene.meshes.size(), 0);
  for (const MeshInstance& instance : scene.instances) ++instance_count[static_cast<std::size_t>(instance.mesh)];
  // Meshes an animation moves get their own BVH, so that a frame only moves instances.
  const std::vector<bool> movable = movable_instances(scene);
  std::vector<bool> moved_mesh(scene.meshes.size(), false);
  for (std::size_t i = 0; i < scene.instances.size(); ++i)
    if (movable[i]) moved_mesh[static_cast<std::size_t>(scene.instances[i].mesh)] = true;
  const bool copies_affordable = scene.instanced_triangle_count() <= kFlattenBudget;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    std::size_t triangles = 0;
    for (const MeshPrimitive& primitive : scene.meshes[m].primitives) triangles += primitive.triangle_count();
    const bool small = triangles < kSmallMesh && copies_affordable;
    instanced_[m] = (instance_count[m] > 1 && !small) || moved_mesh[m];
  }
  instances_.reserve(scene.instances.size());
  motion_.resize(scene.instances.size());
  held_.resize(scene.instances.size());
  for (const MeshInstance& instance : scene.instances) {
    InstanceShading shading;
    shading.mesh = instance.mesh;
    shading.world_from_object = glm::mat4(instance.world_from_object);
    shading.normal_from_object = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(instance.world_from_object))));
    shading.flattened = !is_instanced(instance.mesh);
    shading.movable = movable[instances_.size()];
    if (shading.movable) {
      motion_[instances_.size()] = {decompose_transform(instance.world_from_object)};
      ++movable_count_;
    }
    instances_.push_back(shading);
  }
  default_material_.metallic_factor = 1.0f;  // glTF's default material: metallic 1, roughness 1
  default_material_.roughness_factor = 1.0f;
}

void SceneGeometry::set_motion(int instance, std::vector<TransformStep> steps) {
  const auto i = static_cast<std::size_t>(instance);
  motion_[i] = std::move(steps);
  held_[i].reset();
  if (motion_[i].size() == 1) held_[i] = moving_transform(instance, 0.0f);
}

InstanceTransform SceneGeometry::moving_transform(int instance, float time) const {
  const glm::mat4 world_from_object = compose_transform(interpolate_steps(motion_[static_cast<std::size_t>(instance)], time));
  return {world_from_object, glm::transpose(glm::inverse(glm::mat3(world_from_object)))};
}

const MeshPrimitive& SceneGeometry::primitive(const HitTarget& target) const {
  const InstanceShading& instance = instances_[static_cast<std::size_t>(target.instance)];
  return scene_->meshes[static_cast<std::size_t>(instance.mesh)].primitives[static_cast<std::size_t>(target.primitive)];
}

const Material& SceneGeometry::material_of(const MeshPrimitive& primitive) const {
  if (primitive.material < 0) return default_material_;
  return scene_->materials[static_cast<std::size_t>(primitive.material)];
}

const Material& SceneGeometry::material(const HitTarget& target) const { return material_of(primitive(target)); }

}  // namespace camanim::render
