#include "camanim/scene/scene.hpp"

namespace camanim {
namespace {

std::size_t mesh_triangle_count(const Mesh& mesh) {
  std::size_t count = 0;
  for (const MeshPrimitive& primitive : mesh.primitives) count += primitive.triangle_count();
  return count;
}

}  // namespace

std::size_t Scene::instanced_triangle_count() const {
  std::size_t count = 0;
  for (const MeshInstance& instance : instances) {
    if (instance.mesh >= 0 && std::size_t(instance.mesh) < meshes.size()) {
      count += mesh_triangle_count(meshes[std::size_t(instance.mesh)]);
    }
  }
  return count;
}

std::size_t Scene::unique_triangle_count() const {
  std::size_t count = 0;
  for (const Mesh& mesh : meshes) count += mesh_triangle_count(mesh);
  return count;
}

std::size_t Scene::primitive_count() const {
  std::size_t count = 0;
  for (const Mesh& mesh : meshes) count += mesh.primitives.size();
  return count;
}

}  // namespace camanim
