// Internal to the scene module: glTF meshes to camanim Meshes, each primitive an
// indexed triangle list with validated attributes; each mesh converted once.
#pragma once

#include <cstddef>
#include <map>
#include <set>

#include "camanim/scene/gltf_accessors.hpp"
#include "camanim/scene/gltf_context.hpp"

namespace camanim::gltf {

// Converts meshes on first use, into context.scene.meshes. Primitives that are
// not triangles, or have no POSITION, are left out and counted or warned about.
class MeshConverter {
 public:
  explicit MeshConverter(LoadContext& context);

  // Index into Scene::meshes of glTF mesh `mesh_index` (which must be in range);
  // the Mesh may have no primitives when none converted.
  int convert_mesh(int mesh_index);
  // The one summary warning for the primitives skipped as not triangles, if any.
  void warn_skipped_primitives();
  // The load's accessor reader (one decoded-bytes budget per load).
  AccessorReader& accessors() { return accessors_; }

 private:
  bool convert_primitive(int mesh_index, int primitive_index, MeshPrimitive& out);

  LoadContext& context_;
  const tinygltf::Model& model_;
  AccessorReader accessors_;
  std::map<int, int> mesh_slots_;  // glTF mesh -> Scene::meshes index
  std::size_t skipped_primitives_ = 0;
  std::set<int> skipped_modes_;
  bool warned_morph_targets_ = false;
  bool warned_invalid_normals_ = false;
};

}  // namespace camanim::gltf
