#include "generated_scene.hpp"

#include <cmath>
#include <cstdint>

namespace camanim::bench {

namespace {

constexpr int kRings = 40;     // latitude bands
constexpr int kSegments = 64;  // longitude segments
constexpr double kPi = 3.14159265358979323846;

// Triangles of one UV sphere: the two polar bands are fans, the others quads.
constexpr std::size_t kTrianglesPerSphere = static_cast<std::size_t>(2 * kSegments * (kRings - 1));

// A UV sphere of `radius` around the origin whose vertices are pushed in and
// out by a small per-sphere bump, so each sphere's triangles differ.
MeshPrimitive make_sphere(float radius, float bump, float phase) {
  MeshPrimitive primitive;
  const int columns = kSegments + 1;  // the seam is duplicated
  primitive.positions.reserve(static_cast<std::size_t>((kRings + 1) * columns));
  primitive.normals.reserve(primitive.positions.capacity());
  for (int ring = 0; ring <= kRings; ++ring) {
    const double theta = kPi * ring / kRings;
    for (int segment = 0; segment < columns; ++segment) {
      const double phi = 2.0 * kPi * segment / kSegments;
      const glm::vec3 normal(static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::cos(theta)),
                             static_cast<float>(std::sin(theta) * std::sin(phi)));
      const float r = radius * (1.0f + bump * std::sin(static_cast<float>(5.0 * phi + 3.0 * theta) + phase));
      primitive.positions.push_back(normal * r);
      primitive.normals.push_back(normal);
    }
  }
  primitive.indices.reserve(kTrianglesPerSphere * 3);
  const auto vertex = [&](int ring, int segment) { return static_cast<std::uint32_t>(ring * columns + segment); };
  for (int ring = 0; ring < kRings; ++ring)
    for (int segment = 0; segment < kSegments; ++segment) {
      const std::uint32_t a = vertex(ring, segment), b = vertex(ring, segment + 1);
      const std::uint32_t c = vertex(ring + 1, segment), d = vertex(ring + 1, segment + 1);
      // Counter-clockwise seen from outside.
      if (ring != 0) primitive.indices.insert(primitive.indices.end(), {a, b, c});
      if (ring != kRings - 1) primitive.indices.insert(primitive.indices.end(), {b, d, c});
    }
  return primitive;
}

}  // namespace

Scene make_sphere_grid(std::size_t target_triangles, GeneratedSceneInfo* info) {
  const std::size_t count = (target_triangles + kTrianglesPerSphere - 1) / kTrianglesPerSphere;
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
  constexpr double kSpacing = 2.5;
  Scene scene;
  scene.source = "generated sphere grid";
  scene.meshes.reserve(count);
  scene.instances.reserve(count);
  std::uint32_t state = 12345u;  // xorshift32: fixed seed, reproducible
  const auto next_unit = [&state] {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
  };
  for (std::size_t i = 0; i < count; ++i) {
    const float radius = 0.6f + 0.5f * next_unit();
    Mesh mesh;
    mesh.name = "sphere " + std::to_string(i);
    mesh.primitives.push_back(make_sphere(radius, 0.05f * next_unit(), 6.2831853f * next_unit()));
    scene.meshes.push_back(std::move(mesh));

    MeshInstance instance;
    instance.mesh = static_cast<int>(i);
    instance.node = static_cast<int>(i);
    const glm::dvec3 centre(kSpacing * static_cast<double>(i % side), 0.0, kSpacing * static_cast<double>(i / side));
    instance.world_from_object[3] = glm::dvec4(centre, 1.0);
    scene.instances.push_back(instance);
    const double reach = radius * 1.05;
    scene.world_bounds.extend(centre - glm::dvec3(reach));
    scene.world_bounds.extend(centre + glm::dvec3(reach));
  }
  if (info) {
    info->spheres = count;
    info->triangles_per_sphere = kTrianglesPerSphere;
    info->grid_spacing = kSpacing;
    info->extent = kSpacing * static_cast<double>(side - 1);
  }
  return scene;
}

}  // namespace camanim::bench
