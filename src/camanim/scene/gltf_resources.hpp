// The files a glTF scene draws on besides itself: external buffers and images,
// found from its JSON without loading anything, so that a fingerprint covers a
// .gltf's .bin and textures (a changed texture must re-render the frames).
#pragma once

#include <filesystem>
#include <vector>

namespace camanim {

// The external resources of `file` (.gltf or .glb): each buffers[i].uri and
// images[i].uri that is not a data URI, percent-decoded and resolved against
// the file's folder, in the file's order. Existence is not checked. A file
// whose JSON cannot be read gives an empty list: the loader reports why.
std::vector<std::filesystem::path> gltf_external_resources(const std::filesystem::path& file);

}  // namespace camanim
