// A large scene generated in memory for the memory benchmark: a grid of distinct
// tessellated spheres, each its own mesh drawn once, so every triangle is unique.
#pragma once

#include <cstddef>

#include "camanim/scene/scene.hpp"

namespace camanim::bench {

struct GeneratedSceneInfo {
  std::size_t spheres = 0;
  std::size_t triangles_per_sphere = 0;
  double grid_spacing = 0.0;  // world units between sphere centres
  double extent = 0.0;        // the grid spans [0, extent] in x and z
};

// About `target_triangles` triangles (never fewer) in spheres on an x/z grid at
// y = 0, radii varied so no two meshes are equal. Normals are filled; materials
// are left to the glTF default. Deterministic (fixed seed).
Scene make_sphere_grid(std::size_t target_triangles, GeneratedSceneInfo* info = nullptr);

}  // namespace camanim::bench
