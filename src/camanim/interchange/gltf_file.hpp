// A glTF 2.0 file (.gltf or .glb) read as its JSON plus the buffers its
// accessors point into, for camera import and export. Read here rather than
// with tinygltf because tinygltf 2.7 rejects KHR_animation_pointer channels
// (they have no target node), and so that path import and export build
// without the rendering libraries (CAMANIM_RENDERING=OFF).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace camanim {

class GltfFile {
 public:
  // Reads and parses the file; throws InputError "file: problem" for anything
  // that is not glTF 2.0 JSON or a well-formed GLB container.
  explicit GltfFile(const std::filesystem::path& file);
  ~GltfFile();
  GltfFile(GltfFile&&) noexcept;
  GltfFile& operator=(GltfFile&&) noexcept;

  const std::filesystem::path& file() const { return file_; }
  const nlohmann::json& json() const { return *json_; }
  bool is_glb() const { return is_glb_; }
  // The GLB's BIN chunk (empty for .gltf files).
  const std::vector<std::uint8_t>& glb_binary() const { return glb_binary_; }

  // Accessor `index` as floats, `components` per element (1 SCALAR, 3 VEC3,
  // 4 VEC4): float components as stored, normalized integer components
  // (KHR_mesh_quantization) turned into [-1, 1] / [0, 1]. Throws InputError
  // naming the file and `item` ("animations[0].samplers[1].output") for a bad
  // index, type, range or buffer.
  std::vector<double> read_accessor(int index, int components, const std::string& item) const;

  // "file: item: problem" as an InputError.
  [[noreturn]] void fail(const std::string& item, const std::string& problem) const;

 private:
  const std::vector<std::uint8_t>& buffer(int index, const std::string& item) const;

  std::filesystem::path file_;
  std::unique_ptr<nlohmann::json> json_;
  bool is_glb_ = false;
  std::vector<std::uint8_t> glb_binary_;
  mutable std::vector<std::unique_ptr<std::vector<std::uint8_t>>> buffers_;  // loaded on first use
};

// Decodes a base64 data: URI's payload (RFC 4648, padding optional); nullopt-like
// empty result and `ok` false for invalid text.
std::vector<std::uint8_t> decode_base64(std::string_view text, bool& ok);
std::string encode_base64(const std::uint8_t* data, std::size_t size);

}  // namespace camanim
