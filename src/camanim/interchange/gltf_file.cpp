#include "camanim/interchange/gltf_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"

namespace camanim {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

// Scenes with their geometry can be large; this only bounds a mistaken input.
constexpr std::uint64_t kMaxGltfBytes = std::uint64_t{4} << 30;

std::uint32_t read_u32(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + offset, 4);  // GLB is little-endian, as is every target we build for
  return value;
}

constexpr std::string_view kBase64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

}  // namespace

std::vector<std::uint8_t> decode_base64(std::string_view text, bool& ok) {
  std::vector<std::uint8_t> out;
  out.reserve(text.size() * 3 / 4);
  std::uint32_t bits = 0;
  int count = 0;
  ok = true;
  for (const char c : text) {
    if (c == '=') break;
    const std::size_t value = kBase64.find(c);
    if (value == std::string_view::npos) {
      ok = false;
      return {};
    }
    bits = (bits << 6) | static_cast<std::uint32_t>(value);
    if (++count == 4) {
      out.push_back(static_cast<std::uint8_t>(bits >> 16));
      out.push_back(static_cast<std::uint8_t>(bits >> 8));
      out.push_back(static_cast<std::uint8_t>(bits));
      bits = 0;
      count = 0;
    }
  }
  if (count == 1) ok = false;
  if (count == 2) out.push_back(static_cast<std::uint8_t>(bits >> 4));
  if (count == 3) {
    out.push_back(static_cast<std::uint8_t>(bits >> 10));
    out.push_back(static_cast<std::uint8_t>(bits >> 2));
  }
  return out;
}

std::string encode_base64(const std::uint8_t* data, std::size_t size) {
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t a = data[i], b = i + 1 < size ? data[i + 1] : 0, c = i + 2 < size ? data[i + 2] : 0;
    const std::uint32_t bits = (a << 16) | (b << 8) | c;
    out += kBase64[(bits >> 18) & 63];
    out += kBase64[(bits >> 12) & 63];
    out += i + 1 < size ? kBase64[(bits >> 6) & 63] : '=';
    out += i + 2 < size ? kBase64[bits & 63] : '=';
  }
  return out;
}

GltfFile::GltfFile(const fs::path& file) : file_(file), json_(std::make_unique<Json>()) {
  const std::string bytes = read_input_file(file, "glTF file", kMaxGltfBytes);
  std::string json_text;
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) {
    // GLB: 12-byte header, a JSON chunk, optionally a BIN chunk (glTF 2.0, section 4.4).
    is_glb_ = true;
    if (bytes.size() < 20 || read_u32(bytes, 4) != 2) fail("", "not a GLB version 2 container");
    const std::uint64_t total = std::min<std::uint64_t>(read_u32(bytes, 8), bytes.size());
    std::uint64_t offset = 12;
    bool first = true;
    while (offset + 8 <= total) {
      const std::uint64_t length = read_u32(bytes, offset);
      const std::uint32_t type = read_u32(bytes, offset + 4);
      if (offset + 8 + length > total) fail("", "GLB chunk runs past the end of the file");
      const char* data = bytes.data() + offset + 8;
      if (first && type != 0x4E4F534Au) fail("", "the first GLB chunk is not JSON");
      if (type == 0x4E4F534Au) json_text.assign(data, length);
      else if (type == 0x004E4942u && glb_binary_.empty()) glb_binary_.assign(data, data + length);
      offset += 8 + ((length + 3) & ~std::uint64_t{3});
      first = false;
    }
    if (first) fail("", "GLB has no JSON chunk");
  } else {
    json_text = bytes;
  }
  try {
    *json_ = Json::parse(json_text);
  } catch (const Json::parse_error& error) {
    fail("", std::string("invalid JSON: ") + error.what());
  }
  if (!json_->is_object()) fail("", "not a glTF document (expected a JSON object)");
  const Json& asset = json_->value("asset", Json::object());
  if (!asset.is_object() || !asset.contains("version") || !asset["version"].is_string())
    fail("asset.version", "missing (not a glTF 2.0 file)");
  if (asset["version"].get<std::string>().rfind("2.", 0) != 0)
    fail("asset.version", "is '" + asset["version"].get<std::string>() + "'; only glTF 2.x is supported");
}

GltfFile::~GltfFile() = default;
GltfFile::GltfFile(GltfFile&&) noexcept = default;
GltfFile& GltfFile::operator=(GltfFile&&) noexcept = default;

void GltfFile::fail(const std::string& item, const std::string& problem) const {
  throw InputError(located_message(file_.string(), item, problem));
}

const std::vector<std::uint8_t>& GltfFile::buffer(int index, const std::string& item) const {
  const Json& buffers = json_->value("buffers", Json::array());
  if (!buffers.is_array() || index < 0 || index >= static_cast<int>(buffers.size()))
    fail(item, "buffer " + std::to_string(index) + " does not exist");
  if (buffers_.size() < buffers.size()) buffers_.resize(buffers.size());
  if (buffers_[index]) return *buffers_[index];
  const Json& buffer = buffers[index];
  const std::string where = "buffers[" + std::to_string(index) + "]";
  auto data = std::make_unique<std::vector<std::uint8_t>>();
  if (!buffer.is_object()) fail(where, "is not an object");
  if (!buffer.contains("uri")) {
    if (!is_glb_ || index != 0) fail(where, "has no uri");
    *data = glb_binary_;
  } else {
    if (!buffer["uri"].is_string()) fail(where + ".uri", "is not a string");
    const std::string uri = buffer["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) {
      const std::size_t comma = uri.find(',');
      if (comma == std::string::npos || uri.substr(0, comma).find(";base64") == std::string::npos)
        fail(where + ".uri", "data URI is not base64");
      bool ok = false;
      *data = decode_base64(std::string_view(uri).substr(comma + 1), ok);
      if (!ok) fail(where + ".uri", "invalid base64");
    } else {
      const std::string bytes = read_input_file(file_.parent_path() / uri, "glTF buffer", kMaxGltfBytes);
      data->assign(bytes.begin(), bytes.end());
    }
  }
  if (buffer.contains("byteLength") && buffer["byteLength"].is_number_unsigned() &&
      data->size() < buffer["byteLength"].get<std::uint64_t>())
    fail(where, "holds fewer bytes than its byteLength");
  buffers_[index] = std::move(data);
  return *buffers_[index];
}

std::vector<double> GltfFile::read_accessor(int index, int components, const std::string& item) const {
  const Json& accessors = json_->value("accessors", Json::array());
  if (!accessors.is_array() || index < 0 || index >= static_cast<int>(accessors.size()))
    fail(item, "accessor " + std::to_string(index) + " does not exist");
  const Json& accessor = accessors[index];
  const std::string where = "accessors[" + std::to_string(index) + "]";
  static const char* const kTypes[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
  if (!accessor.is_object() || accessor.value("type", "") != kTypes[components])
    fail(where, std::string("expected type ") + kTypes[components] + " for " + item);
  if (accessor.contains("sparse")) fail(where, "sparse accessors are not supported for animation data");
  const int component_type = accessor.value("componentType", 0);
  const bool normalized = accessor.value("normalized", false);
  int component_size = 0;
  switch (component_type) {
    case 5126: component_size = 4; break;                  // FLOAT
    case 5120: case 5121: component_size = 1; break;       // BYTE, UNSIGNED_BYTE
    case 5122: case 5123: component_size = 2; break;       // SHORT, UNSIGNED_SHORT
    default: fail(where + ".componentType", "unsupported for animation data");
  }
  if (component_type != 5126 && !normalized) fail(where, "integer animation data must be normalized");
  const std::int64_t count = accessor.value("count", std::int64_t{-1});
  if (count < 1 || count > (std::int64_t{1} << 28)) fail(where + ".count", "must be at least 1");
  std::vector<double> values(static_cast<std::size_t>(count) * components, 0.0);
  if (!accessor.contains("bufferView")) return values;  // all zeros, as the spec says

  const Json& views = json_->value("bufferViews", Json::array());
  const int view_index = accessor["bufferView"].is_number_integer() ? accessor["bufferView"].get<int>() : -1;
  if (!views.is_array() || view_index < 0 || view_index >= static_cast<int>(views.size()))
    fail(where + ".bufferView", "does not exist");
  const Json& view = views[view_index];
  const std::vector<std::uint8_t>& data = buffer(view.value("buffer", -1), "bufferViews[" + std::to_string(view_index) + "]");
  const std::uint64_t element_size = static_cast<std::uint64_t>(component_size) * components;
  const std::uint64_t stride = view.value("byteStride", std::uint64_t{0}) ? view.value("byteStride", std::uint64_t{0}) : element_size;
  const std::uint64_t start = view.value("byteOffset", std::uint64_t{0}) + accessor.value("byteOffset", std::uint64_t{0});
  const std::uint64_t view_end = view.value("byteOffset", std::uint64_t{0}) + view.value("byteLength", std::uint64_t{0});
  const std::uint64_t end = start + stride * static_cast<std::uint64_t>(count - 1) + element_size;
  if (end > view_end || view_end > data.size()) fail(where, "runs past the end of its buffer view or buffer");

  for (std::int64_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c) {
      const std::uint8_t* p = data.data() + start + stride * static_cast<std::uint64_t>(i) + static_cast<std::uint64_t>(c) * component_size;
      double value = 0.0;
      switch (component_type) {
        case 5126: { float f; std::memcpy(&f, p, 4); value = f; break; }
        case 5120: value = std::max(static_cast<std::int8_t>(*p) / 127.0, -1.0); break;
        case 5121: value = *p / 255.0; break;
        case 5122: { std::int16_t s; std::memcpy(&s, p, 2); value = std::max(s / 32767.0, -1.0); break; }
        case 5123: { std::uint16_t s; std::memcpy(&s, p, 2); value = s / 65535.0; break; }
      }
      if (!std::isfinite(value)) fail(where, "holds a non-finite value");
      values[static_cast<std::size_t>(i) * components + c] = value;
    }
  return values;
}

}  // namespace camanim
