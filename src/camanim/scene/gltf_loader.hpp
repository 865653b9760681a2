// glTF 2.0 (.gltf with external or data-URI resources, and .glb) to camanim::Scene:
// validates the file once, flattens the node hierarchy and converts to triangle lists.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "camanim/scene/scene.hpp"

namespace camanim {

struct GltfLoadOptions {
  int scene_index = -1;  // -1 = the file's default scene (or scene 0); else `--scene N`
  bool lenient = false;  // missing or undecodable textures: warn and drop the slot
  // Resources (buffers, images) may resolve outside the scene file's folder,
  // through "../" or a symlink; refused unless set (--allow-outside-uris).
  bool allow_outside_uris = false;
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

// Loads a glTF or GLB held in memory, with the same checks; `name` starts every
// message. Only data URIs and the GLB's BIN chunk can be resolved: external
// files are not looked up. (For the fuzz targets and tools that embed scenes.)
Scene load_gltf_from_memory(std::span<const unsigned char> bytes, const std::string& name,
                            const GltfLoadOptions& options = {});

}  // namespace camanim
