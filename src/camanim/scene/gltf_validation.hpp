// Internal to the scene module: the glTF loader's file-level checks (asset
// version, required extensions, which scene) and the tidying of tinygltf's messages.
#pragma once

#include <string>
#include <vector>

#include "camanim/scene/gltf_context.hpp"

namespace camanim::gltf {

// Fails on a glTF version other than 2.x or an unsupported required extension;
// warns once per used extension that is ignored.
void check_asset(LoadContext& context);

// The scene to load: options.scene_index when given, else the file's default
// scene, else scene 0. Fails when that scene does not exist.
int choose_scene(const LoadContext& context);

// tinygltf passes nlohmann-json's exception text on: drops its "[json.exception...] " tag.
std::string tidy_parser_message(std::string line);

// Appends each line of tinygltf's warning text to `out` as "file: tinygltf: line",
// except the missing-image lines the loader reports itself.
void append_parser_warnings(const std::string& text, const std::string& file, std::vector<std::string>& out);

}  // namespace camanim::gltf
