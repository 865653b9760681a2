// Small glTF files with known camera animations for the interchange tests,
// built as JSON with one base64 buffer of float data.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "camanim/interchange/gltf_file.hpp"

namespace camanim::testing {

struct GltfBuilder {
  nlohmann::json root = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", nlohmann::json::array()}}}}};
  std::vector<std::uint8_t> bytes;

  int accessor(const std::vector<float>& values, const char* type, int components) {
    const std::size_t offset = bytes.size();
    bytes.resize(offset + values.size() * 4);
    std::memcpy(bytes.data() + offset, values.data(), values.size() * 4);
    root["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * 4}});
    nlohmann::json accessor = {{"bufferView", root["bufferViews"].size() - 1}, {"componentType", 5126},
                               {"count", values.size() / components}, {"type", type}};
    if (components == 1) {
      accessor["min"] = {*std::min_element(values.begin(), values.end())};
      accessor["max"] = {*std::max_element(values.begin(), values.end())};
    }
    root["accessors"].push_back(accessor);
    return static_cast<int>(root["accessors"].size()) - 1;
  }

  int node(nlohmann::json node, bool root_node) {
    root["nodes"].push_back(std::move(node));
    const int index = static_cast<int>(root["nodes"].size()) - 1;
    if (root_node) root["scenes"][0]["nodes"].push_back(index);
    return index;
  }

  // One channel in animation 0.
  void channel(nlohmann::json target, const std::vector<float>& times, const std::vector<float>& values, const char* type,
               int components, const char* interpolation) {
    if (!root.contains("animations")) root["animations"] = {{{"name", "move"}, {"samplers", nlohmann::json::array()}, {"channels", nlohmann::json::array()}}};
    nlohmann::json& animation = root["animations"][0];
    const int input = accessor(times, "SCALAR", 1);
    const int output = accessor(values, type, components);
    animation["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
    animation["channels"].push_back({{"sampler", animation["samplers"].size() - 1}, {"target", target}});
  }

  void write(const std::filesystem::path& file) {
    root["buffers"] = {{{"byteLength", bytes.size()},
                        {"uri", "data:application/octet-stream;base64," + encode_base64(bytes.data(), bytes.size())}}};
    std::ofstream(file) << root.dump(1);
  }
};

}  // namespace camanim::testing
