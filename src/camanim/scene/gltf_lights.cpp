#include "camanim/scene/gltf_lights.hpp"

namespace camanim::gltf {

void add_light(LoadContext& context, int node_index, const glm::dmat4& world_from_node) {
  const tinygltf::Node& node = context.model.nodes[std::size_t(node_index)];
  const tinygltf::Value* ext = extension(node.extensions, "KHR_lights_punctual");
  if (ext == nullptr) return;
  const std::string item = indexed("nodes", std::size_t(node_index)) + ".extensions.KHR_lights_punctual";
  std::optional<int> light_index = integer(member(*ext, "light"));
  if (!light_index || !in_range(*light_index, context.model.lights.size())) {
    context.fail(item, "light index is missing or out of range (the file has " +
                           std::to_string(context.model.lights.size()) + " lights)");
  }
  const tinygltf::Light& light = context.model.lights[std::size_t(*light_index)];
  const std::string light_item = "extensions.KHR_lights_punctual.lights[" + std::to_string(*light_index) + "]";
  PunctualLight out;
  out.node = node_index;
  out.name = light.name;
  if (light.type == "directional") {
    out.type = LightType::directional;
  } else if (light.type == "point") {
    out.type = LightType::point;
  } else if (light.type == "spot") {
    out.type = LightType::spot;
  } else {
    context.warn(light_item, "unknown light type \"" + light.type + "\"; light ignored");
    return;
  }
  if (light.color.size() == 3) {
    out.color = glm::vec3(float(light.color[0]), float(light.color[1]), float(light.color[2]));
  } else if (!light.color.empty()) {
    context.warn(light_item + ".color", "expected 3 numbers; using white");
  }
  out.intensity = float(light.intensity);
  out.range = float(light.range);
  out.inner_cone_angle = float(light.spot.innerConeAngle);
  out.outer_cone_angle = float(light.spot.outerConeAngle);
  const bool finite = std::isfinite(out.intensity) && std::isfinite(out.range) &&
                      all_finite(out.color) && std::isfinite(out.inner_cone_angle) &&
                      std::isfinite(out.outer_cone_angle);
  if (!finite || out.intensity < 0.0f || out.range < 0.0f ||
      (out.type == LightType::spot &&
       !(out.inner_cone_angle >= 0.0f && out.inner_cone_angle < out.outer_cone_angle &&
         out.outer_cone_angle <= 1.5707964f))) {
    context.warn(light_item, "invalid light parameters; light ignored");
    return;
  }
  out.position = glm::dvec3(world_from_node[3]);
  const glm::dvec3 direction = glm::dmat3(world_from_node) * glm::dvec3(0.0, 0.0, -1.0);
  if (!(glm::length(direction) > 1e-12)) {
    context.warn(item, "light node has a degenerate transform; light ignored");
    return;
  }
  out.direction = glm::normalize(direction);
  context.scene.lights.push_back(out);
}

}  // namespace camanim::gltf
