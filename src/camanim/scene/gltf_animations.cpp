#include "camanim/scene/gltf_animations.hpp"

#include <array>
#include <cmath>
#include <string>

#include "camanim/base/text.hpp"

namespace camanim::gltf {

namespace {

// A node's rest transform, as the loader placed it (values already checked for
// the drawn scene's nodes; others are checked here so that evaluation stays finite).
SceneNode rest_node(LoadContext& context, std::size_t index) {
  const tinygltf::Node& node = context.model.nodes[index];
  SceneNode rest;
  rest.name = node.name;
  const auto finite = [](const std::vector<double>& values) {
    for (double v : values)
      if (!std::isfinite(v)) return false;
    return true;
  };
  if (node.matrix.size() == 16 && finite(node.matrix)) {
    glm::dmat4 matrix;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) matrix[c][r] = node.matrix[static_cast<std::size_t>(c * 4 + r)];
    rest.matrix = matrix;
    return rest;
  }
  if (node.translation.size() == 3 && finite(node.translation))
    rest.translation = {node.translation[0], node.translation[1], node.translation[2]};
  if (node.rotation.size() == 4 && finite(node.rotation)) {
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (glm::length(q) > 1e-12) rest.rotation = q / glm::length(q);
  }
  if (node.scale.size() == 3 && finite(node.scale)) rest.scale = {node.scale[0], node.scale[1], node.scale[2]};
  return rest;
}

// The sampler of a TRS channel, or an empty optional with `problem` set.
std::optional<GltfSampler> read_sampler(AccessorReader& accessors, const tinygltf::Animation& animation,
                                        int sampler_index, NodeProperty property, const std::string& item,
                                        std::string& problem) {
  if (!in_range(sampler_index, animation.samplers.size())) {
    problem = "sampler " + std::to_string(sampler_index) + " does not exist";
    return std::nullopt;
  }
  const tinygltf::AnimationSampler& source = animation.samplers[static_cast<std::size_t>(sampler_index)];
  const std::string sampler_item = item + ".samplers[" + std::to_string(sampler_index) + "]";
  GltfSampler sampler;
  const std::optional<GltfInterpolation> interpolation = interpolation_from_name(source.interpolation);
  if (!interpolation) {
    problem = "unknown interpolation '" + source.interpolation + "'";
    return std::nullopt;
  }
  sampler.interpolation = *interpolation;
  sampler.components = property == NodeProperty::rotation ? 4 : 3;
  static constexpr std::array<int, 1> kScalar{1};
  const std::array<int, 1> element{sampler.components};
  int components = 0;
  const std::vector<float> times = accessors.read_floats(source.input, sampler_item + ".input", kScalar, components);
  const std::vector<float> values = accessors.read_floats(source.output, sampler_item + ".output", element, components);
  sampler.times.assign(times.begin(), times.end());
  sampler.values.assign(values.begin(), values.end());
  if (const std::optional<SamplerProblem> wrong = sampler_problem(sampler)) {
    problem = "samplers[" + std::to_string(sampler_index) + "]." + wrong->field + " " + wrong->text;
    return std::nullopt;
  }
  return sampler;
}

}  // namespace

void convert_animations(LoadContext& context, AccessorReader& accessors) {
  const tinygltf::Model& model = context.model;
  SceneAnimation& animation = context.scene.animation;
  for (std::size_t s = 0; s < model.skins.size(); ++s) {
    const std::string name = model.skins[s].name.empty() ? indexed("skins", s) : "skin '" + model.skins[s].name + "'";
    animation.unsupported.push_back(name + " (" + count_of(model.skins[s].joints.size(), "joint") +
                                    "): skinning is not supported; its meshes render in their bind pose");
  }
  for (std::size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& source = model.animations[a];
    const std::string item = indexed("animations", a);
    AnimationClip clip;
    clip.name = source.name;
    bool first = true;
    for (std::size_t c = 0; c < source.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = source.channels[c];
      const std::string channel_item = item + ".channels[" + std::to_string(c) + "]";
      const std::string& path = channel.target_path;
      if (path == "weights") {
        ++clip.weight_channels;
        continue;
      }
      if (path != "translation" && path != "rotation" && path != "scale") continue;  // e.g. KHR_animation_pointer
      if (!in_range(channel.target_node, model.nodes.size())) {
        context.warn(channel_item, "targets node " + std::to_string(channel.target_node) + ", which does not exist; channel ignored");
        continue;
      }
      if (model.nodes[static_cast<std::size_t>(channel.target_node)].matrix.size() == 16) {
        context.warn(channel_item, "animates a node that has a matrix (glTF does not allow it); channel ignored");
        continue;
      }
      NodeChannel out;
      out.node = channel.target_node;
      out.property = path == "translation" ? NodeProperty::translation
                     : path == "rotation"  ? NodeProperty::rotation
                                           : NodeProperty::scale;
      std::string problem;
      std::optional<GltfSampler> sampler =
          read_sampler(accessors, source, channel.sampler, out.property, item, problem);
      if (!sampler) {
        context.warn(channel_item, problem + "; channel ignored");
        continue;
      }
      out.sampler = std::move(*sampler);
      clip.start = first ? out.sampler.times.front() : std::min(clip.start, out.sampler.times.front());
      clip.end = first ? out.sampler.times.back() : std::max(clip.end, out.sampler.times.back());
      first = false;
      clip.channels.push_back(std::move(out));
    }
    if (clip.weight_channels > 0) {
      const std::string name = clip.name.empty() ? item : "animation '" + clip.name + "'";
      animation.unsupported.push_back(name + ": " + count_of(clip.weight_channels, "morph-target weight channel") +
                                      " not played (morph targets are not supported; meshes keep their base shape)");
    }
    animation.clips.push_back(std::move(clip));
  }
  if (!animation.moves_nodes()) return;
  animation.nodes.reserve(model.nodes.size());
  for (std::size_t n = 0; n < model.nodes.size(); ++n) animation.nodes.push_back(rest_node(context, n));
  for (std::size_t n = 0; n < model.nodes.size(); ++n)
    for (int child : model.nodes[n].children)
      if (in_range(child, model.nodes.size()) && animation.nodes[static_cast<std::size_t>(child)].parent < 0 &&
          child != static_cast<int>(n))
        animation.nodes[static_cast<std::size_t>(child)].parent = static_cast<int>(n);
  // walk_nodes refused cycles in the drawn scene; a cycle among nodes outside it is cut
  // here, so that walking up from any node ends.
  for (SceneNode& node : animation.nodes) {
    std::size_t steps = 0;
    for (int up = node.parent; up >= 0 && node.parent >= 0; up = animation.nodes[static_cast<std::size_t>(up)].parent)
      if (++steps > animation.nodes.size()) node.parent = -1;
  }
}

}  // namespace camanim::gltf
