// Serialises a generator Scene to a binary glTF 2.0 container (GLB): one JSON
// chunk and one BIN chunk holding every vertex buffer, index buffer and PNG.
#pragma once

#include "scene.hpp"

#include <string>
#include <vector>

namespace scenegen {

// The complete .glb file. Deterministic: the same Scene gives the same bytes
// (ordered JSON keys, no timestamps).
std::vector<unsigned char> encode_glb(const Scene& scene);

// Writes `bytes` to `path`; throws std::runtime_error on any I/O failure.
void write_file(const std::string& path, const std::vector<unsigned char>& bytes);

}  // namespace scenegen
