// glTF 2.0 (.gltf with external or data-URI resources, and .glb) to camanim::Scene:
// validates the file once, flattens the node hierarchy and converts to triangle lists.
#pragma once

#include <filesystem>

#include "camanim/scene/scene.hpp"

namespace camanim {

struct GltfLoadOptions {
  int scene_index = -1;  // -1 = the file's default scene (or scene 0); else `--scene N`
  bool lenient = false;  // missing or undecodable textures: warn and drop the slot
};

// Loads `file` (.gltf or .glb, told apart by the GLB magic, not the extension).
//
// Geometry: every primitive of mode TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN
// becomes an indexed triangle list (strip and fan winding as the glTF spec
// defines it); POINTS/LINES primitives are skipped with one summary warning.
// Normals missing from the file are computed per vertex, area-weighted.
// A mesh drawn by several nodes is stored once with one MeshInstance per node;
// geometry is never flipped: instances whose transform has det < 0 are marked
// MeshInstance::mirrored (see there). Skins and morph targets are ignored (bind pose).
//
// Throws InputError, with one line "file: item: problem", for an unreadable
// file, malformed JSON or GLB, missing buffers, missing images (unless
// options.lenient), out-of-range indices of any kind, accessors that run past
// their bufferView or buffer, non-finite positions or transforms, node cycles
// or nodes with two parents, unsupported required extensions, a bad
// options.scene_index, and a scene from which no triangle is reachable.
// Non-fatal problems (tinygltf warnings, skipped primitives, bad cameras or
// lights, dropped textures) go to Scene::warnings.
Scene load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options = {});

}  // namespace camanim
