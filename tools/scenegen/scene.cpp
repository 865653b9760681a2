#include "scene.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <cassert>
#include <utility>

namespace scenegen {

std::size_t Mesh::triangle_count() const {
  std::size_t count = 0;
  for (const Primitive& primitive : primitives) count += primitive.geometry.triangle_count();
  return count;
}

int Scene::add_material(Material material) {
  materials.push_back(std::move(material));
  return static_cast<int>(materials.size() - 1);
}

int Scene::add_mesh(Mesh mesh) {
  for (const Primitive& primitive : mesh.primitives) {
    check_winding(primitive.geometry, mesh.name.c_str());
    assert(primitive.material >= 0 && primitive.material < int(materials.size()));
  }
  meshes.push_back(std::move(mesh));
  return static_cast<int>(meshes.size() - 1);
}

int Scene::add_light(Light light) {
  lights.push_back(std::move(light));
  return static_cast<int>(lights.size() - 1);
}

void Scene::add_mesh_instance(std::string node_name, int mesh, glm::vec3 translation,
                              glm::quat rotation) {
  Node node;
  node.name = std::move(node_name);
  node.translation = translation;
  node.rotation = rotation;
  node.mesh = mesh;
  nodes.push_back(std::move(node));
}

std::size_t Scene::unique_triangle_count() const {
  std::size_t count = 0;
  for (const Mesh& mesh : meshes) count += mesh.triangle_count();
  return count;
}

std::size_t Scene::instanced_triangle_count() const {
  std::size_t count = 0;
  for (const Node& node : nodes) {
    if (node.mesh) count += meshes[std::size_t(*node.mesh)].triangle_count();
  }
  return count;
}

glm::quat rotation_looking_along(glm::vec3 direction, glm::vec3 up) {
  const glm::vec3 backward = -glm::normalize(direction);  // local +Z
  const glm::vec3 right = glm::normalize(glm::cross(up, backward));
  const glm::vec3 true_up = glm::cross(backward, right);
  // Columns are the world-space images of local X, Y, Z.
  const glm::mat3 world_from_local(right, true_up, backward);
  return glm::normalize(glm::quat_cast(world_from_local));
}

}  // namespace scenegen
