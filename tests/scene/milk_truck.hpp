// The milk truck with its wheel animation as glTF 2.0: Debian's assimp test
// models hold Cesium's glTF 1.0 sample only, so it is converted here (for the
// truck tests and the animation benchmark), reading the system's copy in place.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "camanim/base/files.hpp"

namespace camanim::testing {

using Json = nlohmann::json;

inline const std::filesystem::path kTruckFolder = "/usr/share/assimp/models/glTF/CesiumMilkTruck";

// glTF 1.0 -> 2.0 for what this file uses: dictionaries become arrays, each
// accessor gets its own bufferView (byteStride moved there), nodes hold one mesh,
// materials keep their diffuse colour or texture, animation parameters resolve
// to accessors. Resources stay where they are (symlinks in `folder`).
inline std::filesystem::path convert_milk_truck(const std::filesystem::path& folder) {
  std::ifstream in(kTruckFolder / "CesiumMilkTruck.gltf");
  const Json old = Json::parse(in);
  std::map<std::string, int> index;  // "kind/id" -> index
  const auto number = [&](const char* kind) {
    int n = 0;
    for (const auto& [id, value] : old[kind].items()) index[std::string(kind) + "/" + id] = n++;
  };
  for (const char* kind : {"accessors", "buffers", "meshes", "nodes", "materials", "textures", "images"}) number(kind);
  const auto at = [&](const char* kind, const Json& id) { return index.at(std::string(kind) + "/" + id.get<std::string>()); };
  Json out = {{"asset", {{"version", "2.0"}}}, {"scene", 0}};
  for (const auto& [id, buffer] : old["buffers"].items())
    out["buffers"].push_back({{"uri", buffer["uri"]}, {"byteLength", buffer["byteLength"]}});
  for (const auto& [id, accessor] : old["accessors"].items()) {
    const Json& view = old["bufferViews"][accessor["bufferView"].get<std::string>()];
    const int components = Json{{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}}[accessor["type"].get<std::string>()];
    const int size = accessor["componentType"] == 5126 ? 4 : 2;
    const int stride = accessor.value("byteStride", 0);
    const int element = components * size;
    Json new_view = {{"buffer", at("buffers", view["buffer"])},
                     {"byteOffset", view.value("byteOffset", 0) + accessor.value("byteOffset", 0)},
                     {"byteLength", (accessor["count"].get<int>() - 1) * std::max(stride, element) + element}};
    if (stride > element) new_view["byteStride"] = stride;
    out["bufferViews"].push_back(new_view);
    Json new_accessor = {{"bufferView", out["bufferViews"].size() - 1}, {"componentType", accessor["componentType"]},
                         {"count", accessor["count"]}, {"type", accessor["type"]}};
    if (accessor.contains("min")) new_accessor["min"] = accessor["min"];
    if (accessor.contains("max")) new_accessor["max"] = accessor["max"];
    out["accessors"].push_back(new_accessor);
  }
  for (const auto& [id, image] : old["images"].items()) out["images"].push_back({{"uri", image["uri"]}});
  for (const auto& [id, texture] : old["textures"].items()) out["textures"].push_back({{"source", at("images", texture["source"])}});
  for (const auto& [id, material] : old["materials"].items()) {
    const Json& diffuse = material["values"]["diffuse"];
    Json pbr = {{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}};
    if (diffuse.is_string()) pbr["baseColorTexture"] = {{"index", at("textures", diffuse)}};
    else pbr["baseColorFactor"] = diffuse;
    out["materials"].push_back({{"name", material.value("name", id)}, {"pbrMetallicRoughness", pbr}});
  }
  for (const auto& [id, mesh] : old["meshes"].items()) {
    Json primitives = Json::array();
    for (const Json& primitive : mesh["primitives"]) {
      Json attributes;
      for (const auto& [name, accessor] : primitive["attributes"].items()) attributes[name] = at("accessors", accessor);
      primitives.push_back({{"attributes", attributes}, {"indices", at("accessors", primitive["indices"])},
                            {"material", at("materials", primitive["material"])}, {"mode", primitive.value("mode", 4)}});
    }
    out["meshes"].push_back({{"name", id}, {"primitives", primitives}});
  }
  for (const auto& [id, node] : old["nodes"].items()) {
    Json converted = {{"name", node.value("name", id)}};
    for (const char* field : {"matrix", "translation", "rotation", "scale"})
      if (node.contains(field)) converted[field] = node[field];
    if (node.contains("meshes") && !node["meshes"].empty()) converted["mesh"] = at("meshes", node["meshes"][0]);
    for (const Json& child : node.value("children", Json::array())) converted["children"].push_back(at("nodes", child));
    out["nodes"].push_back(converted);
  }
  Json roots = Json::array();
  for (const Json& root : old["scenes"][old["scene"].get<std::string>()]["nodes"]) roots.push_back(at("nodes", root));
  out["scenes"] = {{{"nodes", roots}}};
  for (const auto& [id, animation] : old["animations"].items()) {
    Json samplers = Json::array(), channels = Json::array();
    std::map<std::string, int> sampler_index;
    for (const auto& [sampler_id, sampler] : animation["samplers"].items()) {
      sampler_index[sampler_id] = static_cast<int>(samplers.size());
      samplers.push_back({{"input", at("accessors", animation["parameters"][sampler["input"].get<std::string>()])},
                          {"output", at("accessors", animation["parameters"][sampler["output"].get<std::string>()])},
                          {"interpolation", sampler.value("interpolation", "LINEAR")}});
    }
    for (const Json& channel : animation["channels"])
      channels.push_back({{"sampler", sampler_index.at(channel["sampler"].get<std::string>())},
                          {"target", {{"node", at("nodes", channel["target"]["id"])}, {"path", channel["target"]["path"]}}}});
    out["animations"].push_back({{"name", id}, {"samplers", samplers}, {"channels", channels}});
  }
  for (const char* resource : {"CesiumMilkTruck.bin", "CesiumMilkTruck.png"})
    std::filesystem::create_symlink(kTruckFolder / resource, folder / resource);
  const std::filesystem::path file = folder / "truck.gltf";
  write_file_atomically(file, out.dump(1));
  return file;
}

}  // namespace camanim::testing
