// A bounding-volume hierarchy over lights that picks one light for a receiving
// point in proportion to a conservative bound of what each cluster can send it
// (Conty Estevez and Kulla 2018, "Importance Sampling of Many Lights with
// Adaptive Tree Splitting"; the bounds follow pbrt-v4's light BVH). Each node
// bounds its lights' positions by a sphere, their emission directions by a cone
// (axis, theta_o) plus the spread theta_e beyond it, and sums their intensity.
//
// Descent is built to be cheap: 32-byte nodes with both children side by side
// in one cache line, cone sines precomputed, small clusters (a few lights close
// together) as leaves chosen from by intensity, and one random number rescaled
// at every level. The probability of any light for any point is recomputed
// exactly by pmf() (for MIS) along the same descent, and is a pure function of
// its inputs, so sampling stays deterministic.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace camanim::render {

// What the tree needs to know of one light.
struct LightBounds {
  glm::vec3 lower{0.0f}, upper{0.0f};  // where it is (a box; equal corners for a point light)
  glm::vec3 axis{0.0f, 0.0f, 1.0f};    // unit, the centre of its emission directions
  float cos_theta_o = 1.0f;            // emission directions lie within theta_o of axis...
  float cos_theta_e = 0.0f;            // ...and reach theta_e further (pi/2 for a diffuse emitter)
  float intensity = 0.0f;              // peak radiant intensity (luminance), W/sr-like
  bool two_sided = false;              // emits along -axis as well
};

class LightTree {
 public:
  static constexpr std::uint32_t kLeafSize = 4;  // most lights of a leaf (a small cluster)

  LightTree() = default;
  // Light i of the span is light i of sample() and pmf(). Lights with zero intensity are never chosen.
  explicit LightTree(std::span<const LightBounds> lights);

  bool empty() const { return nodes_.empty(); }
  std::size_t node_count() const { return nodes_.size(); }

  struct Choice {
    std::uint32_t light = 0;
    float pmf = 0.0f;  // 0: nothing can light this point
  };
  // One light for a receiver at `point` whose surface faces `normal` (unit; lights
  // behind it have importance 0), driven by one uniform number u in [0, 1).
  Choice sample(const glm::vec3& point, const glm::vec3& normal, float u) const;
  // The probability that sample() returns `light` for this receiver.
  float pmf(const glm::vec3& point, const glm::vec3& normal, std::uint32_t light) const;

  // A cheap estimate of how much light all the lights together send this receiver
  // (intensity x orientation / distance^2, like importance()), summed over the
  // nodes a few levels below the root. Where it is 0, sample() can choose nothing.
  // Used to weigh the tree against other lights in one choice.
  float estimate(const glm::vec3& point, const glm::vec3& normal) const;

  // Bound used for a node, exposed for tests: at least what any of its lights can send.
  float importance(std::uint32_t node, const glm::vec3& point, const glm::vec3& normal) const;

 private:
  // 32 bytes; children of an interior node are adjacent, the pair 64-byte aligned.
  struct alignas(32) Node {
    std::uint16_t center[3];  // quantised within bounds_lower_ .. bounds_lower_ + bounds_extent_
    std::int16_t axis[3];     // snorm16
    float radius;             // of the bounding sphere, widened by the centre's quantisation
    float intensity;
    std::int16_t cos_theta_o, sin_theta_o, cos_theta_e;  // snorm16, rounded to wider cones
    std::uint16_t leaf;       // 0 interior; else light count, kTwoSided bit set when two-sided
    std::uint32_t index;      // interior: first child; leaf: first slot
  };
  static_assert(sizeof(Node) == 32);
  static constexpr std::uint16_t kTwoSided = 0x8000;

  static constexpr int kEstimateDepth = 3;  // estimate() sums at most 2^3 nodes

  struct Build;
  template <typename Turn>
  std::uint32_t descend(const glm::vec3& point, const glm::vec3& normal, float& pmf, Turn&& turn) const;
  float importance(const Node& node, const glm::vec3& point, const glm::vec3& normal) const;

  std::vector<Node> nodes_;                 // nodes_[0] is the root (alone in its pair)
  std::vector<std::uint32_t> slot_light_;   // leaf slot -> light
  std::vector<float> slot_pmf_;             // leaf slot -> probability within its leaf
  std::vector<std::uint64_t> light_trail_;  // light -> left(0)/right(1) turns from the root, lowest bit first
  std::vector<std::uint32_t> light_slot_;   // light -> leaf slot (UINT32_MAX: never chosen)
  glm::vec3 bounds_lower_{0.0f};
  glm::vec3 bounds_step_{0.0f};  // extent / 65535
};

}  // namespace camanim::render
