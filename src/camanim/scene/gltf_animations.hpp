// Internal to the scene module: glTF animations to Scene::animation (the node
// hierarchy at rest and each animation's node TRS channels), and the list of
// what is not played: skins and morph-target weights.
#pragma once

#include "camanim/scene/gltf_accessors.hpp"
#include "camanim/scene/gltf_context.hpp"

namespace camanim::gltf {

// Fills context.scene.animation after walk_nodes() (which validated the nodes
// of the drawn scene). A channel that cannot be played (a bad sampler, key
// times that do not increase, a node with a matrix) is dropped with a warning;
// accessors that are out of range or run past their buffers fail the load.
void convert_animations(LoadContext& context, AccessorReader& accessors);

}  // namespace camanim::gltf
