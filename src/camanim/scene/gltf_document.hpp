// Internal to the scene module: the checks that run on a glTF file's bytes and
// JSON before (and right after) tinygltf parses it, for the specification's
// MUSTs that tinygltf does not enforce. Items are named as the Khronos
// validator names them, as JSON pointers ("/accessors/3/byteOffset").
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/scene/gltf_context.hpp"

namespace camanim::gltf {

// glTF files may carry deeper "extras" than camanim's own files, but nothing
// near what would overflow a recursive parser's stack.
inline constexpr int kMaxGltfJsonDepth = 128;

// The JSON text of a .gltf, or of a GLB's JSON chunk after checking the GLB
// header and chunk rules (magic, version 2, declared length equal to the file
// size, a JSON chunk first, chunk lengths within the file, at most one BIN
// chunk). Throws InputError "file: invalid GLB: problem".
std::string_view gltf_json_text(std::span<const unsigned char> bytes, const std::string& file,
                                std::vector<std::string>& warnings);

// Parses the JSON with the nesting limit and checks, for every object of the
// file (used or not), that index properties are non-negative integers that
// exist and that offsets, lengths, counts and strides are integers of the
// allowed range. Throws InputError "file: /pointer: problem".
void check_gltf_json(std::string_view json_text, const std::string& file);

// After tinygltf has loaded the buffers: every bufferView lies inside its
// buffer and every accessor inside its bufferView (used or not), and image
// data matches its declared mimeType (a warning: the decoder goes by content).
void check_buffer_ranges(LoadContext& context);

}  // namespace camanim::gltf
