// Node animation of a glTF scene: the node hierarchy with its rest transforms,
// the file's animations (clips) with their node TRS channels, which clips play
// (--animation), and the world transform of each drawn instance at a scene time.
// Skins and morph-target weights are not played; Scene::animation lists them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "camanim/anim/key_sampler.hpp"

namespace camanim {

struct Scene;

enum class NodeProperty : std::uint8_t { translation, rotation, scale };

struct SceneNode {
  std::string name;
  int parent = -1;
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};  // unit
  glm::dvec3 scale{1.0};
  std::optional<glm::dmat4> matrix;  // glTF forbids animating a node that has one
};

struct NodeChannel {
  int node = -1;
  NodeProperty property = NodeProperty::translation;
  GltfSampler sampler;  // validated: times strictly increasing and finite, values finite
};

struct AnimationClip {
  std::string name;                   // as in the file; may be empty
  std::vector<NodeChannel> channels;  // TRS channels on nodes
  std::size_t weight_channels = 0;    // morph-target weight channels: not played
  double start = 0.0, end = 0.0;      // key times covered by its channels, seconds
};

struct SceneAnimation {
  std::vector<SceneNode> nodes;      // every node of the file (empty when no clip has a TRS channel)
  std::vector<AnimationClip> clips;  // every glTF animation, in file order
  // What is not played, one line each for `camanim info` (skins, morph-target
  // weight animation); the loader also warns about each once.
  std::vector<std::string> unsupported;

  bool moves_nodes() const;  // some clip has a TRS channel
};

// --animation: "all" (every clip at once, the default), "none" (the rest pose),
// a clip's name or its index. Returns the clips that play; throws InputError
// naming `source` (e.g. "--animation") and the scene file for an unknown clip.
inline constexpr const char* kDefaultAnimationChoice = "all";
std::vector<int> choose_clips(const Scene& scene, const std::string& choice, const std::string& source);

// The chosen clips evaluated on the scene's nodes: which instances they move
// and where those are at a scene time (seconds on the clips' own clock).
class SceneAnimator {
 public:
  SceneAnimator(const Scene& scene, std::vector<int> clips);

  const std::vector<int>& clips() const { return clips_; }
  // Instances whose node or an ancestor some chosen clip moves.
  const std::vector<int>& animated_instances() const { return animated_instances_; }
  bool animates(int instance) const { return instance_chain_[static_cast<std::size_t>(instance)]; }
  // Lights (indices into Scene::lights) on nodes the chosen clips move: they stay at rest.
  const std::vector<int>& animated_lights() const { return animated_lights_; }
  // World from object of instance `instance` at scene time t; the loader's
  // transform (bit for bit) for instances no chosen clip moves.
  glm::dmat4 world_from_object(int instance, double t) const;
  // A node's world transform at scene time t (rest transforms of its ancestors
  // where no chosen clip moves them).
  glm::dmat4 world_from_node(int node, double t) const;
  // A node's local transform at t: T * R * S with the chosen clips' channels
  // (a later clip wins on the same property), or its matrix.
  glm::dmat4 local_from_node(int node, double t) const;

 private:
  const Scene* scene_;
  std::vector<int> clips_;
  std::vector<std::vector<const NodeChannel*>> channels_of_node_;
  std::vector<bool> instance_chain_;
  std::vector<int> animated_instances_;
  std::vector<int> animated_lights_;
};

// Instances whose node or an ancestor any clip of the file moves (whatever is
// chosen): the renderer draws these through transformable Embree instances.
std::vector<bool> movable_instances(const Scene& scene);

}  // namespace camanim
