// Small glTF files with known node animations for the animated-scene tests:
// one glowing box on a node, moved by channels of animation 0 ("move").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "interchange/gltf_writer.hpp"
#include "pipeline/motion_helpers.hpp"

namespace camanim::testing {

// A glowing box from `lower` to `upper` (object space) on node 0 at `translation`;
// add channels with builder.channel({{"node", 0}, {"path", ...}}, ...), then write.
inline GltfBuilder glowing_box_gltf(const glm::vec3& lower, const glm::vec3& upper, const glm::vec3& translation = glm::vec3(0.0f)) {
  GltfBuilder builder;
  const MeshPrimitive box = make_box(lower, upper);
  std::vector<float> positions, normals;
  for (const std::uint32_t index : box.indices) {
    for (int c = 0; c < 3; ++c) {
      positions.push_back(box.positions[index][c]);
      normals.push_back(box.normals[index][c]);
    }
  }
  const int position = builder.accessor(positions, "VEC3", 3);
  builder.root["accessors"][position]["min"] = {lower.x, lower.y, lower.z};
  builder.root["accessors"][position]["max"] = {upper.x, upper.y, upper.z};
  const int normal = builder.accessor(normals, "VEC3", 3);
  const nlohmann::json glowing_material = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}}},
                                           {"emissiveFactor", {1, 1, 1}}};
  builder.root["materials"] = nlohmann::json::array({glowing_material});
  nlohmann::json primitive = {{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}, {"material", 0}};
  builder.root["meshes"] = nlohmann::json::array({{{"primitives", nlohmann::json::array({primitive})}}});
  builder.node({{"mesh", 0}, {"translation", {translation.x, translation.y, translation.z}}}, true);
  return builder;
}

// Quaternion [x, y, z, w] of a turn by `degrees` about +Y.
inline std::vector<float> yaw_quaternion(double degrees) {
  const double half = glm::radians(degrees) * 0.5;
  return {0.0f, static_cast<float>(std::sin(half)), 0.0f, static_cast<float>(std::cos(half))};
}

// A still camera path: `fps`, `width` x `height`, vfov 40, at `position` with
// `rotation` [x, y, z, w], keys at 0 and `duration` seconds.
inline std::string still_path(const glm::vec3& position, const std::vector<float>& rotation, int width, int height,
                              double duration = 2.0, int fps = 24) {
  nlohmann::json key = {{"position", {position.x, position.y, position.z}}, {"rotation", rotation}};
  nlohmann::json first = key, last = key;
  first["time"] = 0.0;
  last["time"] = duration;
  return nlohmann::json{{"fps", fps}, {"resolution", {width, height}}, {"vfov", 40}, {"keyframes", {first, last}}}.dump(1);
}

}  // namespace camanim::testing
