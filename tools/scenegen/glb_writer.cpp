#include "glb_writer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace scenegen {

namespace {

using Json = nlohmann::ordered_json;  // keeps keys in the order written: readable, stable

// glTF enums used below.
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;
constexpr int kFloat = 5126;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;
constexpr int kTriangles = 4;

// Factors and transforms are rounded to 6 decimals so that 0.8f is written
// as 0.8, not 0.800000011920929. Accessor bounds are not rounded: they must
// match the stored floats.
double tidy(float value) { return std::round(double(value) * 1e6) / 1e6; }
Json tidy(glm::vec3 v) { return Json::array({tidy(v.x), tidy(v.y), tidy(v.z)}); }

// Accumulates the BIN chunk and the bufferViews/accessors that point into it.
class BinaryBuilder {
 public:
  // Appends raw bytes as one bufferView, 4-byte aligned as accessors need.
  int add_view(const void* data, std::size_t size, int target) {
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
    Json view = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    bytes_.insert(bytes_.end(), begin, begin + size);
    views_.push_back(std::move(view));
    return int(views_.size() - 1);
  }

  template <typename Vec>
  int add_float_accessor(const std::vector<Vec>& values, const char* type, bool with_bounds) {
    constexpr int kComponents = Vec::length();
    const int view = add_view(values.data(), values.size() * sizeof(Vec), kArrayBuffer);
    Json accessor = {{"bufferView", view}, {"componentType", kFloat},
                     {"count", values.size()}, {"type", type}};
    if (with_bounds) {
      Json lo = Json::array(), hi = Json::array();
      for (int c = 0; c < kComponents; ++c) {
        float min_value = std::numeric_limits<float>::max();
        float max_value = std::numeric_limits<float>::lowest();
        for (const Vec& value : values) {
          min_value = std::min(min_value, value[c]);
          max_value = std::max(max_value, value[c]);
        }
        lo.push_back(double(min_value));
        hi.push_back(double(max_value));
      }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    accessors_.push_back(std::move(accessor));
    return int(accessors_.size() - 1);
  }

  // 16-bit indices where they fit: most meshes here are small.
  int add_index_accessor(const std::vector<std::uint32_t>& indices, std::size_t vertex_count) {
    int view = 0;
    int component_type = kUnsignedInt;
    if (vertex_count <= 65535) {
      std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
      view = add_view(narrow.data(), narrow.size() * sizeof(std::uint16_t), kElementArrayBuffer);
      component_type = kUnsignedShort;
    } else {
      view = add_view(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
    }
    accessors_.push_back({{"bufferView", view}, {"componentType", component_type},
                          {"count", indices.size()}, {"type", "SCALAR"}});
    return int(accessors_.size() - 1);
  }

  std::vector<unsigned char>& bytes() { return bytes_; }
  Json& views() { return views_; }
  Json& accessors() { return accessors_; }

 private:
  std::vector<unsigned char> bytes_;
  Json views_ = Json::array();
  Json accessors_ = Json::array();
};

Json primitive_json(const Primitive& primitive, BinaryBuilder& binary) {
  const MeshData& geometry = primitive.geometry;
  Json attributes = {
      {"POSITION", binary.add_float_accessor(geometry.positions, "VEC3", true)},
      {"NORMAL", binary.add_float_accessor(geometry.normals, "VEC3", false)},
      {"TEXCOORD_0", binary.add_float_accessor(geometry.uvs, "VEC2", false)},
  };
  if (!geometry.tangents.empty()) {
    attributes["TANGENT"] = binary.add_float_accessor(geometry.tangents, "VEC4", false);
  }
  return {{"attributes", attributes},
          {"indices", binary.add_index_accessor(geometry.indices, geometry.positions.size())},
          {"material", primitive.material},
          {"mode", kTriangles}};
}

Json material_json(const Material& material, int& texture_count, Json& textures) {
  // Each image is referenced by exactly one texture slot here, so texture i
  // simply samples image i with the shared repeat sampler.
  const auto texture_ref = [&](int image) {
    textures.push_back({{"sampler", 0}, {"source", image}});
    return Json{{"index", texture_count++}};
  };
  Json pbr = {{"baseColorFactor", {tidy(material.base_color.r), tidy(material.base_color.g),
                                   tidy(material.base_color.b), 1.0}},
              {"metallicFactor", tidy(material.metallic)},
              {"roughnessFactor", tidy(material.roughness)}};
  if (material.base_color_image) pbr["baseColorTexture"] = texture_ref(*material.base_color_image);
  if (material.metallic_roughness_image) {
    pbr["metallicRoughnessTexture"] = texture_ref(*material.metallic_roughness_image);
  }
  Json json = {{"name", material.name}, {"pbrMetallicRoughness", pbr}};
  if (material.normal_image) json["normalTexture"] = texture_ref(*material.normal_image);
  if (material.emissive != glm::vec3(0.0f)) {
    json["emissiveFactor"] = tidy(material.emissive);
    if (material.emissive_strength != 1.0f) {
      json["extensions"] = {{"KHR_materials_emissive_strength",
                             {{"emissiveStrength", tidy(material.emissive_strength)}}}};
    }
  }
  return json;
}

Json node_json(const Node& node) {
  Json json = {{"name", node.name}};
  if (node.mesh) json["mesh"] = *node.mesh;
  if (node.camera) json["camera"] = 0;
  if (node.translation != glm::vec3(0.0f)) json["translation"] = tidy(node.translation);
  if (node.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
    // glTF stores quaternions as x, y, z, w.
    json["rotation"] = {tidy(node.rotation.x), tidy(node.rotation.y), tidy(node.rotation.z),
                        tidy(node.rotation.w)};
  }
  if (node.light) json["extensions"] = {{"KHR_lights_punctual", {{"light", *node.light}}}};
  return json;
}

Json light_json(const Light& light) {
  return {{"name", light.name},
          {"type", light.type == LightType::directional ? "directional" : "point"},
          {"color", tidy(light.color)},
          {"intensity", tidy(light.intensity)}};
}

Json document_json(const Scene& scene, BinaryBuilder& binary) {
  Json document;
  document["asset"] = {{"version", "2.0"}, {"generator", "camanim_scenegen"}};
  document["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_emissive_strength"};
  document["extensions"] = {{"KHR_lights_punctual", {{"lights", Json::array()}}}};
  for (const Light& light : scene.lights) {
    document["extensions"]["KHR_lights_punctual"]["lights"].push_back(light_json(light));
  }
  document["scene"] = 0;
  Json root_nodes = Json::array();
  for (std::size_t n = 0; n < scene.nodes.size(); ++n) root_nodes.push_back(n);
  document["scenes"] = {{{"name", scene.name}, {"nodes", root_nodes}}};

  document["nodes"] = Json::array();
  for (const Node& node : scene.nodes) document["nodes"].push_back(node_json(node));

  const PerspectiveCamera& camera = scene.camera;
  document["cameras"] = {{{"name", camera.name},
                          {"type", "perspective"},
                          {"perspective",
                           {{"yfov", camera.yfov_degrees * (3.14159265358979323846 / 180.0)},
                            {"aspectRatio", tidy(camera.aspect_ratio)},
                            {"znear", tidy(camera.znear)},
                            {"zfar", tidy(camera.zfar)}}}}};

  document["meshes"] = Json::array();
  for (const Mesh& mesh : scene.meshes) {
    Json primitives = Json::array();
    for (const Primitive& primitive : mesh.primitives) {
      primitives.push_back(primitive_json(primitive, binary));
    }
    document["meshes"].push_back({{"name", mesh.name}, {"primitives", primitives}});
  }

  Json textures = Json::array();
  int texture_count = 0;
  document["materials"] = Json::array();
  for (const Material& material : scene.materials) {
    document["materials"].push_back(material_json(material, texture_count, textures));
  }
  if (!scene.images.empty()) {
    constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kRepeat = 10497;
    document["textures"] = textures;
    document["samplers"] = {{{"magFilter", kLinear},
                             {"minFilter", kLinearMipmapLinear},
                             {"wrapS", kRepeat},
                             {"wrapT", kRepeat}}};
    document["images"] = Json::array();
    for (const EncodedImage& image : scene.images) {
      const int view = binary.add_view(image.png.data(), image.png.size(), 0);
      document["images"].push_back(
          {{"name", image.name}, {"mimeType", "image/png"}, {"bufferView", view}});
    }
  }

  while (binary.bytes().size() % 4 != 0) binary.bytes().push_back(0);
  document["accessors"] = binary.accessors();
  document["bufferViews"] = binary.views();
  document["buffers"] = {{{"byteLength", binary.bytes().size()}}};
  return document;
}

void append_u32(std::vector<unsigned char>& out, std::uint32_t value) {
  for (int byte = 0; byte < 4; ++byte) out.push_back(static_cast<unsigned char>(value >> (8 * byte)));
}

}  // namespace

std::vector<unsigned char> encode_glb(const Scene& scene) {
  BinaryBuilder binary;
  std::string json_text = document_json(scene, binary).dump();
  while (json_text.size() % 4 != 0) json_text.push_back(' ');  // GLB pads JSON with spaces
  const std::vector<unsigned char>& bin = binary.bytes();

  constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
  constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
  constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
  const std::size_t total = 12 + 8 + json_text.size() + 8 + bin.size();
  if (total > std::numeric_limits<std::uint32_t>::max()) {
    throw std::runtime_error("scene too large for a GLB file");
  }
  std::vector<unsigned char> out;
  out.reserve(total);
  append_u32(out, kMagic);
  append_u32(out, 2);
  append_u32(out, std::uint32_t(total));
  append_u32(out, std::uint32_t(json_text.size()));
  append_u32(out, kJsonChunk);
  out.insert(out.end(), json_text.begin(), json_text.end());
  append_u32(out, std::uint32_t(bin.size()));
  append_u32(out, kBinChunk);
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

void write_file(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw std::runtime_error("cannot open '" + path + "' for writing");
  file.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  file.close();
  if (!file) throw std::runtime_error("failed writing '" + path + "'");
}

}  // namespace scenegen
