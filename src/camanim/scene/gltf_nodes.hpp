// Internal to the scene module: the glTF node hierarchy flattened into world
// space, mesh instances, cameras and lights placed by their nodes, world bounds.
#pragma once

#include "camanim/scene/gltf_context.hpp"
#include "camanim/scene/gltf_meshes.hpp"

namespace camanim::gltf {

// Visits scene `scene_index` (in range) depth first, in file order, and adds
// one MeshInstance per node with a mesh (converting the mesh on first use),
// its cameras and its lights to context.scene. Fails on a node cycle, a node
// with two parents, an out-of-range index or a non-finite transform.
void walk_nodes(LoadContext& context, MeshConverter& meshes, int scene_index);

// Scene::world_bounds over the vertices of all instances.
void compute_bounds(Scene& scene);

}  // namespace camanim::gltf
