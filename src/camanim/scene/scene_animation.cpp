#include "camanim/scene/scene_animation.hpp"

#include <algorithm>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim {

namespace {

// Marks every node below a node some channel of `clips` moves.
std::vector<bool> moved_nodes(const Scene& scene, const std::vector<int>& clips) {
  const std::vector<SceneNode>& nodes = scene.animation.nodes;
  std::vector<bool> moved(nodes.size(), false);
  for (int c : clips)
    for (const NodeChannel& channel : scene.animation.clips[static_cast<std::size_t>(c)].channels)
      moved[static_cast<std::size_t>(channel.node)] = true;
  // Parents may come after their children in the file: follow each chain up (the loader refused cycles).
  std::vector<bool> below(nodes.size(), false);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    for (int m = static_cast<int>(n); m >= 0 && !below[n]; m = nodes[static_cast<std::size_t>(m)].parent)
      below[n] = moved[static_cast<std::size_t>(m)];
  return below;
}

std::vector<bool> instances_below(const Scene& scene, const std::vector<bool>& below) {
  std::vector<bool> result(scene.instances.size(), false);
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const int node = scene.instances[i].node;
    result[i] = node >= 0 && static_cast<std::size_t>(node) < below.size() && below[static_cast<std::size_t>(node)];
  }
  return result;
}

std::vector<int> all_clips(const Scene& scene) {
  std::vector<int> clips;
  for (std::size_t c = 0; c < scene.animation.clips.size(); ++c)
    if (!scene.animation.clips[c].channels.empty()) clips.push_back(static_cast<int>(c));
  return clips;
}

}  // namespace

bool SceneAnimation::moves_nodes() const {
  return std::any_of(clips.begin(), clips.end(), [](const AnimationClip& clip) { return !clip.channels.empty(); });
}

std::vector<int> choose_clips(const Scene& scene, const std::string& choice, const std::string& source) {
  const std::vector<AnimationClip>& clips = scene.animation.clips;
  if (choice == "none") return {};
  if (choice == "all") return all_clips(scene);
  std::string available;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    const bool chosen = is_index_text(choice) ? std::to_string(c) == choice : clips[c].name == choice;
    if (chosen) return clips[c].channels.empty() ? std::vector<int>{} : std::vector<int>{static_cast<int>(c)};
    available += (available.empty() ? "" : ", ") + (clips[c].name.empty() ? std::to_string(c) : "'" + clips[c].name + "'");
  }
  throw InputError(located_message(scene.source, source,
                                   "no animation '" + choice + "' (" +
                                       (clips.empty() ? std::string("the scene has none") : "the scene has " + available) +
                                       "; or all, none)"));
}

std::vector<bool> movable_instances(const Scene& scene) {
  return instances_below(scene, moved_nodes(scene, all_clips(scene)));
}

SceneAnimator::SceneAnimator(const Scene& scene, std::vector<int> clips) : scene_(&scene), clips_(std::move(clips)) {
  channels_of_node_.resize(scene.animation.nodes.size());
  for (int c : clips_)
    for (const NodeChannel& channel : scene.animation.clips[static_cast<std::size_t>(c)].channels)
      channels_of_node_[static_cast<std::size_t>(channel.node)].push_back(&channel);
  const std::vector<bool> below = moved_nodes(scene, clips_);
  instance_chain_ = instances_below(scene, below);
  for (std::size_t i = 0; i < instance_chain_.size(); ++i)
    if (instance_chain_[i]) animated_instances_.push_back(static_cast<int>(i));
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    const int node = scene.lights[l].node;
    if (node >= 0 && static_cast<std::size_t>(node) < below.size() && below[static_cast<std::size_t>(node)])
      animated_lights_.push_back(static_cast<int>(l));
  }
}

glm::dmat4 SceneAnimator::local_from_node(int node, double t) const {
  const SceneNode& rest = scene_->animation.nodes[static_cast<std::size_t>(node)];
  if (rest.matrix) return *rest.matrix;
  glm::dvec3 translation = rest.translation, scale = rest.scale;
  glm::dquat rotation = rest.rotation;
  for (const NodeChannel* channel : channels_of_node_[static_cast<std::size_t>(node)]) {
    const bool is_rotation = channel->property == NodeProperty::rotation;
    const std::vector<double> v = evaluate_sampler(channel->sampler, t, is_rotation);
    switch (channel->property) {
      case NodeProperty::translation: translation = {v[0], v[1], v[2]}; break;
      case NodeProperty::scale: scale = {v[0], v[1], v[2]}; break;
      case NodeProperty::rotation: {
        const glm::dquat q(v[3], v[0], v[1], v[2]);  // w, x, y, z
        const double length = glm::length(q);
        // A cubic spline may pass through zero between keys: keep the rest rotation there.
        if (length > 1e-12) rotation = q / length;
        break;
      }
    }
  }
  return trs_matrix(translation, rotation, scale);
}

glm::dmat4 SceneAnimator::world_from_node(int node, double t) const {
  // Children first on the way up, multiplied root first on the way down.
  std::vector<int> chain;
  for (int n = node; n >= 0; n = scene_->animation.nodes[static_cast<std::size_t>(n)].parent) chain.push_back(n);
  glm::dmat4 world(1.0);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) world = world * local_from_node(*it, t);
  return world;
}

glm::dmat4 SceneAnimator::world_from_object(int instance, double t) const {
  const MeshInstance& drawn = scene_->instances[static_cast<std::size_t>(instance)];
  if (!animates(instance)) return drawn.world_from_object;
  return world_from_node(drawn.node, t);
}

}  // namespace camanim
