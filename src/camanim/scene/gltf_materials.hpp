// Internal to the scene module: glTF materials to camanim Materials, with their
// textures, samplers, KHR_texture_transform and KHR_materials_emissive_strength.
#pragma once

#include "camanim/scene/gltf_context.hpp"

namespace camanim::gltf {

// Fills context.scene.materials (one per glTF material, same order) and
// context.scene.images (each image decoded once, in the order materials first
// use it). Fails on non-finite factors and out-of-range texture, image or
// sampler indices; an image that is missing or cannot be decoded fails too,
// unless options.lenient, which warns and drops the texture slot.
void convert_materials(LoadContext& context);

}  // namespace camanim::gltf
