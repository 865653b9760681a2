// Internal to the scene module: what the glTF loader's steps share, the parsed
// tinygltf model, the Scene being filled and "file: item: problem" messages.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

#include <glm/glm.hpp>

// Images are decoded with OpenImageIO (camanim/image), never with stb. Defined
// here only, so every file of the loader sees the same tinygltf declarations.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include "camanim/scene/gltf_loader.hpp"

namespace camanim::gltf {

struct LoadContext {
  const tinygltf::Model& model;
  std::string file;  // as given, for messages
  GltfLoadOptions options;
  Scene scene;

  // Throws InputError "file: item: problem".
  [[noreturn]] void fail(const std::string& item, const std::string& problem) const;
  // Adds "file: item: problem" to scene.warnings.
  void warn(const std::string& item, const std::string& problem);
};

// "array[index]", the way messages name an item.
std::string indexed(const char* array, std::size_t index);

inline bool in_range(int index, std::size_t size) { return index >= 0 && std::size_t(index) < size; }

template <glm::length_t N>
bool all_finite(const glm::vec<N, float, glm::defaultp>& v) {
  for (glm::length_t i = 0; i < N; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// JSON values of extensions tinygltf does not parse. Each returns null or
// nullopt when the value is missing or of the wrong kind (number: non-finite too).
const tinygltf::Value* member(const tinygltf::Value& object, const std::string& key);
const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const std::string& name);
std::optional<double> number(const tinygltf::Value* value);
std::optional<int> integer(const tinygltf::Value* value);  // also a whole double within int range
std::optional<glm::vec2> vec2(const tinygltf::Value* value);

}  // namespace camanim::gltf
