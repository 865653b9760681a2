// Small scenes built in code for render tests, with answers known in advance.
#pragma once

#include <cmath>

#include "camanim/scene/scene.hpp"

namespace camanim::testing {

// A UV sphere of `radius` at `centre`, outward normals, counter-clockwise from outside.
inline MeshPrimitive make_sphere(float radius, int rings = 48, int segments = 96, bool inward = false) {
  MeshPrimitive sphere;
  const float pi = 3.14159265358979f;
  for (int r = 0; r <= rings; ++r) {
    const float theta = pi * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * pi * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      sphere.positions.push_back(radius * n);
      sphere.normals.push_back(inward ? -n : n);
    }
  }
  const auto index = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = index(r, s), b = index(r + 1, s), c = index(r + 1, s + 1), d = index(r, s + 1);
      if (inward) {
        sphere.indices.insert(sphere.indices.end(), {a, c, b, a, d, c});
      } else {
        sphere.indices.insert(sphere.indices.end(), {a, b, c, a, c, d});
      }
    }
  }
  return sphere;
}

// One mesh drawn once with one material.
inline Scene single_mesh_scene(MeshPrimitive primitive, const Material& material) {
  Scene scene;
  scene.source = "test";
  scene.materials.push_back(material);
  primitive.material = 0;
  for (const glm::vec3& p : primitive.positions) scene.world_bounds.extend(glm::dvec3(p));
  Mesh mesh;
  mesh.primitives.push_back(std::move(primitive));
  scene.meshes.push_back(std::move(mesh));
  MeshInstance instance;
  instance.mesh = 0;
  scene.instances.push_back(instance);
  return scene;
}

}  // namespace camanim::testing
