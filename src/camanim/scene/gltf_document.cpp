#include "camanim/scene/gltf_document.hpp"

#include <cstring>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/json_fields.hpp"
#include "camanim/image/image_decode.hpp"

namespace camanim::gltf {
namespace {

// --- GLB container ------------------------------------------------------------

constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON", little-endian
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

std::uint32_t read_u32(std::span<const unsigned char> bytes, std::size_t at) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);  // glTF is little-endian, as is every supported host
  return value;
}

[[noreturn]] void glb_failed(const std::string& file, const std::string& problem) {
  throw InputError(located_message(file, "", "invalid GLB: " + problem));
}

// --- JSON structure -----------------------------------------------------------

using Json = nlohmann::json;

// Where a property points: the top-level array its index refers into.
struct IndexRule {
  const char* property;
  const char* target;
};

class StructureCheck {
 public:
  StructureCheck(const Json& root, const std::string& file) : root_(root), file_(file) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw InputError(located_message(file_, pointer, problem));
  }

  std::size_t count_of(const char* array) const {
    const auto it = root_.find(array);
    return it != root_.end() && it->is_array() ? it->size() : 0;
  }

  // The top-level array `name` (absent is fine), each element an object.
  const Json* top_array(const char* name) const {
    const auto it = root_.find(name);
    if (it == root_.end()) return nullptr;
    const std::string pointer = std::string("/") + name;
    if (!it->is_array()) fail(pointer, std::string("expected an array, got ") + json_type_name(*it));
    for (std::size_t i = 0; i < it->size(); ++i)
      if (!(*it)[i].is_object())
        fail(pointer + "/" + std::to_string(i), std::string("expected an object, got ") + json_type_name((*it)[i]));
    return &*it;
  }

  // A non-negative integer of the JSON integer type, at most `high`.
  std::uint64_t unsigned_value(const Json& value, const std::string& pointer, std::uint64_t low = 0,
                               std::uint64_t high = std::uint64_t{1} << 53) const {
    if (!value.is_number_integer() || (value.is_number_integer() && !value.is_number_unsigned() &&
                                       value.get<std::int64_t>() < 0)) {
      fail(pointer, "expected a non-negative integer, got " +
                        (value.is_number() ? value.dump() : std::string(json_type_name(value))));
    }
    const std::uint64_t number = value.get<std::uint64_t>();
    if (number < low || number > high)
      fail(pointer, "must be in " + std::to_string(low) + ".." + std::to_string(high) + ", got " + value.dump());
    return number;
  }

  void index_value(const Json& value, const std::string& pointer, const char* target) const {
    const std::size_t count = count_of(target);
    const std::uint64_t index = unsigned_value(value, pointer);
    if (index >= count)
      fail(pointer, "index " + std::to_string(index) + " does not exist in /" + target + " (" +
                        std::to_string(count) + " elements)");
  }

  // Optional properties of `object`: integers, index into their target.
  void indices(const Json& object, const std::string& pointer, std::initializer_list<IndexRule> rules) const {
    for (const IndexRule& rule : rules) {
      const auto it = object.find(rule.property);
      if (it != object.end()) index_value(*it, pointer + "/" + rule.property, rule.target);
    }
  }

  void index_array(const Json& object, const std::string& pointer, const char* property, const char* target) const {
    const auto it = object.find(property);
    if (it == object.end()) return;
    const std::string where = pointer + "/" + property;
    if (!it->is_array()) fail(where, std::string("expected an array of indices, got ") + json_type_name(*it));
    for (std::size_t i = 0; i < it->size(); ++i) index_value((*it)[i], where + "/" + std::to_string(i), target);
  }

  void index_map(const Json& object, const std::string& pointer, const char* target) const {
    if (!object.is_object()) fail(pointer, std::string("expected an object, got ") + json_type_name(object));
    for (const auto& [key, value] : object.items()) index_value(value, pointer + "/" + key, target);
  }

  void optional_unsigned(const Json& object, const std::string& pointer, const char* property, std::uint64_t low = 0,
                         std::uint64_t high = std::uint64_t{1} << 53) const {
    const auto it = object.find(property);
    if (it != object.end()) unsigned_value(*it, pointer + "/" + property, low, high);
  }

  void required_unsigned(const Json& object, const std::string& pointer, const char* property, std::uint64_t low = 0,
                         std::uint64_t high = std::uint64_t{1} << 53) const {
    if (!object.contains(property)) fail(pointer + "/" + property, "missing");
    optional_unsigned(object, pointer, property, low, high);
  }

  const Json* child_object(const Json& object, const std::string& pointer, const char* property) const {
    const auto it = object.find(property);
    if (it == object.end()) return nullptr;
    if (!it->is_object()) fail(pointer + "/" + property, std::string("expected an object, got ") + json_type_name(*it));
    return &*it;
  }

  // Calls visit(element, "/name/i") for each element of the top-level array `name`.
  template <class Visit>
  void each(const char* name, Visit visit) const {
    if (const Json* array = top_array(name))
      for (std::size_t i = 0; i < array->size(); ++i) visit((*array)[i], std::string("/") + name + "/" + std::to_string(i));
  }

  void run() const {
    if (const auto it = root_.find("scene"); it != root_.end()) index_value(*it, "/scene", "scenes");
    each("scenes", [&](const Json& scene, const std::string& at) { index_array(scene, at, "nodes", "nodes"); });
    each("nodes", [&](const Json& node, const std::string& at) {
      index_array(node, at, "children", "nodes");
      indices(node, at, {{"mesh", "meshes"}, {"camera", "cameras"}, {"skin", "skins"}});
    });
    each("meshes", [&](const Json& mesh, const std::string& at) { check_mesh(mesh, at); });
    each("accessors", [&](const Json& accessor, const std::string& at) { check_accessor(accessor, at); });
    each("bufferViews", [&](const Json& view, const std::string& at) {
      if (!view.contains("buffer")) fail(at + "/buffer", "missing");
      indices(view, at, {{"buffer", "buffers"}});
      optional_unsigned(view, at, "byteOffset");
      required_unsigned(view, at, "byteLength", 1);
      optional_unsigned(view, at, "byteStride", 4, 252);
    });
    each("buffers", [&](const Json& buffer, const std::string& at) { required_unsigned(buffer, at, "byteLength", 1); });
    each("images", [&](const Json& image, const std::string& at) { indices(image, at, {{"bufferView", "bufferViews"}}); });
    each("textures", [&](const Json& texture, const std::string& at) {
      indices(texture, at, {{"sampler", "samplers"}, {"source", "images"}});
    });
    each("materials", [&](const Json& material, const std::string& at) { check_material(material, at); });
    each("skins", [&](const Json& skin, const std::string& at) {
      indices(skin, at, {{"inverseBindMatrices", "accessors"}, {"skeleton", "nodes"}});
      index_array(skin, at, "joints", "nodes");
    });
  }

 private:
  void check_mesh(const Json& mesh, const std::string& at) const {
    const auto primitives = mesh.find("primitives");
    if (primitives == mesh.end() || !primitives->is_array())
      fail(at + "/primitives", primitives == mesh.end() ? "missing" : "expected an array");
    for (std::size_t p = 0; p < primitives->size(); ++p) {
      const Json& primitive = (*primitives)[p];
      const std::string where = at + "/primitives/" + std::to_string(p);
      if (!primitive.is_object()) fail(where, std::string("expected an object, got ") + json_type_name(primitive));
      if (const Json* attributes = child_object(primitive, where, "attributes"))
        index_map(*attributes, where + "/attributes", "accessors");
      indices(primitive, where, {{"indices", "accessors"}, {"material", "materials"}});
      optional_unsigned(primitive, where, "mode", 0, 6);
      if (const auto targets = primitive.find("targets"); targets != primitive.end()) {
        if (!targets->is_array()) fail(where + "/targets", "expected an array");
        for (std::size_t t = 0; t < targets->size(); ++t)
          index_map((*targets)[t], where + "/targets/" + std::to_string(t), "accessors");
      }
    }
  }

  void check_accessor(const Json& accessor, const std::string& at) const {
    indices(accessor, at, {{"bufferView", "bufferViews"}});
    optional_unsigned(accessor, at, "byteOffset");
    required_unsigned(accessor, at, "count", 1);
    required_unsigned(accessor, at, "componentType", 5120, 5126);
    if (const Json* sparse = child_object(accessor, at, "sparse")) {
      const std::string where = at + "/sparse";
      required_unsigned(*sparse, where, "count", 1);
      for (const char* part : {"indices", "values"}) {
        const Json* object = child_object(*sparse, where, part);
        if (object == nullptr) fail(where + "/" + part, "missing");
        if (!object->contains("bufferView")) fail(where + "/" + part + "/bufferView", "missing");
        indices(*object, where + "/" + part, {{"bufferView", "bufferViews"}});
        optional_unsigned(*object, where + "/" + part, "byteOffset");
      }
    }
  }

  void check_texture_info(const Json& holder, const std::string& at, const char* property) const {
    const Json* info = child_object(holder, at, property);
    if (info == nullptr) return;
    const std::string where = at + "/" + property;
    if (!info->contains("index")) fail(where + "/index", "missing");
    indices(*info, where, {{"index", "textures"}});
    optional_unsigned(*info, where, "texCoord");
  }

  void check_material(const Json& material, const std::string& at) const {
    if (const Json* pbr = child_object(material, at, "pbrMetallicRoughness")) {
      check_texture_info(*pbr, at + "/pbrMetallicRoughness", "baseColorTexture");
      check_texture_info(*pbr, at + "/pbrMetallicRoughness", "metallicRoughnessTexture");
    }
    for (const char* texture : {"normalTexture", "occlusionTexture", "emissiveTexture"})
      check_texture_info(material, at, texture);
  }

  const Json& root_;
  const std::string& file_;
};

// Bytes of one element: matrix columns of 1- and 2-byte components are padded to 4 bytes.
std::uint64_t element_bytes(int type, int component_type) {
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(component_type));
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type));
  if (size <= 0 || components <= 0) return 0;
  const int rows = type == TINYGLTF_TYPE_MAT2 ? 2 : type == TINYGLTF_TYPE_MAT3 ? 3 : type == TINYGLTF_TYPE_MAT4 ? 4 : 0;
  if (rows == 0) return std::uint64_t(size) * std::uint64_t(components);
  const std::uint64_t column = (std::uint64_t(rows) * std::uint64_t(size) + 3) / 4 * 4;
  return column * std::uint64_t(rows);
}

}  // namespace

std::string_view gltf_json_text(std::span<const unsigned char> bytes, const std::string& file,
                                std::vector<std::string>& warnings) {
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (!binary) return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
  if (bytes.size() < 20) glb_failed(file, "the file is truncated (" + std::to_string(bytes.size()) + " bytes, no header)");
  const std::uint32_t version = read_u32(bytes, 4);
  if (version != 2) glb_failed(file, "container version " + std::to_string(version) + " is not supported (only 2)");
  const std::uint64_t length = read_u32(bytes, 8);
  if (length != bytes.size())
    glb_failed(file, "the header declares " + std::to_string(length) + " bytes but the file has " +
                         std::to_string(bytes.size()));
  std::size_t at = 12;
  std::string_view json;
  int bin_chunks = 0;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    const std::string name = "chunk " + std::to_string(chunk);
    if (bytes.size() - at < 8) glb_failed(file, name + " has a truncated header");
    const std::uint64_t chunk_length = read_u32(bytes, at);
    const std::uint32_t type = read_u32(bytes, at + 4);
    if (chunk_length > bytes.size() - at - 8)
      glb_failed(file, name + " declares " + std::to_string(chunk_length) + " bytes, past the end of the file");
    if (chunk_length % 4 != 0)
      warnings.push_back(located_message(file, "", "GLB " + name + " length " + std::to_string(chunk_length) +
                                                       " is not a multiple of 4"));
    if (chunk == 0) {
      if (type != kChunkJson) glb_failed(file, "the first chunk must be the JSON chunk");
      json = {reinterpret_cast<const char*>(bytes.data() + at + 8), static_cast<std::size_t>(chunk_length)};
    } else if (type == kChunkJson) {
      glb_failed(file, name + " is a second JSON chunk");
    } else if (type == kChunkBin) {
      if (chunk != 1 || ++bin_chunks > 1) glb_failed(file, name + ": the BIN chunk must be the second chunk, and only one");
    }  // chunks of other types are ignored, as the specification requires
    at += 8 + static_cast<std::size_t>(chunk_length);
  }
  return json;
}

void check_gltf_json(std::string_view json_text, const std::string& file) {
  const Json root = parse_json_text(json_text, file, kMaxGltfJsonDepth);
  if (!root.is_object()) throw InputError(located_message(file, "", "invalid glTF: the top level is not an object"));
  // Plain answers for the two mistakes that otherwise surface as a missing part.
  if (root.contains("keyframes") && !root.contains("asset"))
    throw InputError(located_message(file, "", "is a camanim path file, not a glTF scene (the scene comes first: SCENE PATH)"));
  if (const auto required = root.find("extensionsRequired"); required != root.end() && required->is_array())
    for (std::size_t i = 0; i < required->size(); ++i)
      if ((*required)[i] == "KHR_draco_mesh_compression")
        throw InputError(located_message(file, "/extensionsRequired/" + std::to_string(i),
                                         "Draco mesh compression (KHR_draco_mesh_compression) is not supported; "
                                         "re-export the scene without Draco compression"));
  StructureCheck(root, file).run();
}

void check_buffer_ranges(LoadContext& context) {
  const tinygltf::Model& model = context.model;
  const auto fail = [&](const std::string& pointer, const std::string& problem) { context.fail(pointer, problem); };
  for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
    const tinygltf::BufferView& view = model.bufferViews[v];
    const std::string at = "/bufferViews/" + std::to_string(v);
    if (!in_range(view.buffer, model.buffers.size())) fail(at + "/buffer", "buffer does not exist");
    const std::uint64_t buffer_size = model.buffers[std::size_t(view.buffer)].data.size();
    if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset)
      fail(at, "byteOffset " + std::to_string(view.byteOffset) + " + byteLength " + std::to_string(view.byteLength) +
                   " runs past the end of /buffers/" + std::to_string(view.buffer) + " (" +
                   std::to_string(buffer_size) + " bytes)");
  }
  for (std::size_t a = 0; a < model.accessors.size(); ++a) {
    const tinygltf::Accessor& accessor = model.accessors[a];
    const std::string at = "/accessors/" + std::to_string(a);
    const std::uint64_t element = element_bytes(accessor.type, accessor.componentType);
    if (element == 0) fail(at, "type and componentType do not describe an element");
    if (accessor.count > (std::uint64_t{1} << 32)) fail(at + "/count", "is implausibly large");
    if (accessor.bufferView < 0) continue;  // all zeros, or sparse only
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(accessor.bufferView)];
    const std::uint64_t stride = view.byteStride != 0 ? view.byteStride : element;
    if (stride < element)
      fail(at, "byteStride " + std::to_string(stride) + " of /bufferViews/" + std::to_string(accessor.bufferView) +
                   " is smaller than one element (" + std::to_string(element) + " bytes)");
    const std::uint64_t end = std::uint64_t(accessor.byteOffset) + stride * (accessor.count - 1) + element;
    if (end > view.byteLength)
      fail(at, "byteOffset " + std::to_string(accessor.byteOffset) + " + " + std::to_string(accessor.count) +
                   " elements need " + std::to_string(end) + " bytes of /bufferViews/" +
                   std::to_string(accessor.bufferView) + ", which has " + std::to_string(view.byteLength));
  }
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& image = model.images[i];
    if (image.mimeType.empty() || image.image.empty()) continue;
    const std::string_view actual = image_mime_type_of(image.image);
    if (!actual.empty() && actual != image.mimeType)
      context.warn("/images/" + std::to_string(i) + "/mimeType",
                   image.mimeType + " declared, but the data is " + std::string(actual) + "; decoded as " +
                       std::string(actual));
  }
}

}  // namespace camanim::gltf
