#include "camanim/scene/gltf_resources.hpp"

#include <array>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/json_fields.hpp"
#include "camanim/scene/gltf_document.hpp"

namespace camanim {
namespace {

constexpr std::uint64_t kMaxJsonBytes = std::uint64_t{256} << 20;

std::uint32_t little_endian_u32(const std::array<char, 4>& bytes) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) value = (value << 8) | static_cast<unsigned char>(bytes[static_cast<std::size_t>(i)]);
  return value;
}

// The JSON of a GLB (its first chunk, read alone: the BIN chunk may be large)
// or of a .gltf; nullopt when the container is not what it claims.
std::optional<std::string> json_of(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  std::array<char, 4> magic{}, word{};
  if (!stream.read(magic.data(), 4)) return std::nullopt;
  if (std::string_view(magic.data(), 4) != "glTF") {
    stream.close();
    return read_input_file(file, "scene", kMaxJsonBytes);
  }
  std::array<char, 4> version{}, length{}, chunk_type{};
  if (!stream.read(version.data(), 4) || !stream.read(length.data(), 4) || !stream.read(word.data(), 4) ||
      !stream.read(chunk_type.data(), 4) || std::string_view(chunk_type.data(), 4) != "JSON")
    return std::nullopt;
  const std::uint32_t json_length = little_endian_u32(word);
  std::error_code error;
  const std::uintmax_t file_size = std::filesystem::file_size(file, error);
  // Lengths are the file's word, not its size: check before allocating.
  if (error || json_length > kMaxJsonBytes || json_length > little_endian_u32(length) || json_length > file_size)
    return std::nullopt;
  std::string json(json_length, '\0');
  if (!stream.read(json.data(), static_cast<std::streamsize>(json_length))) return std::nullopt;
  return json;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// URIs in glTF are RFC 3986 references: "%20" is a space.
std::string percent_decoded(const std::string& uri) {
  std::string decoded;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex_digit(uri[i + 1]) >= 0 && hex_digit(uri[i + 2]) >= 0) {
      decoded += static_cast<char>(hex_digit(uri[i + 1]) * 16 + hex_digit(uri[i + 2]));
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  return decoded;
}

}  // namespace

std::vector<std::filesystem::path> gltf_external_resources(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> resources;
  try {
    require_regular_file(file, "scene");
    const std::optional<std::string> text = json_of(file);
    if (!text) return resources;
    const Json document = parse_json_text(*text, file.string(), gltf::kMaxGltfJsonDepth);
    if (!document.is_object()) return resources;
    for (const char* kind : {"buffers", "images"}) {
      const auto list = document.find(kind);
      if (list == document.end() || !list->is_array()) continue;
      for (const Json& item : *list) {
        if (!item.is_object()) continue;
        const auto uri = item.find("uri");
        if (uri == item.end() || !uri->is_string()) continue;
        const std::string& text_uri = uri->get_ref<const std::string&>();
        if (text_uri.rfind("data:", 0) == 0) continue;
        resources.push_back(file.parent_path() / percent_decoded(text_uri));
      }
    }
  } catch (const InputError&) {
    resources.clear();  // unreadable or malformed: the loader names the problem
  }
  return resources;
}

}  // namespace camanim
