// The camanim default scene: a 40 m x 16 m colonnaded courtyard with a
// gateway arch, a stair to a dais, metal ornaments, lanterns and braziers.
#pragma once

#include "scene.hpp"

namespace scenegen {

// Builds the whole scene, textures included (encoded as PNG). Deterministic.
// Throws std::runtime_error if a texture cannot be encoded and
// std::logic_error if a builder produced inconsistent geometry.
Scene build_colonnade_scene();

}  // namespace scenegen
