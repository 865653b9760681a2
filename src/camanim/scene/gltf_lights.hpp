// Internal to the scene module: KHR_lights_punctual, the lights a glTF node
// carries, placed in world space by the node's transform.
#pragma once

#include <glm/glm.hpp>

#include "camanim/scene/gltf_context.hpp"

namespace camanim::gltf {

// Adds the light node `node_index` refers to (if any) to context.scene.lights.
// Fails on a missing or out-of-range light index; warns and skips a light of
// unknown type, with invalid parameters or under a degenerate transform.
void add_light(LoadContext& context, int node_index, const glm::dmat4& world_from_node);

}  // namespace camanim::gltf
