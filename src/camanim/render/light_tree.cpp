#include "camanim/render/light_tree.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "camanim/render/sampling.hpp"

namespace camanim::render {

namespace {

constexpr float kSnorm = 32767.0f;
constexpr float kInvSnorm = 1.0f / 32767.0f;
constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;
constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kNoNode = std::numeric_limits<std::uint32_t>::max();
// Descent records one bit per level; past this depth splits are by count, halving each time.
constexpr int kBalancedFromDepth = 32;
// A cluster at most this fraction of the whole tree's diagonal across may be a leaf of several lights.
constexpr float kLeafExtent = 1.0f / 64.0f;

// Emission directions: within theta_o of axis, spreading theta_e further.
struct Cone {
  glm::vec3 axis{0.0f, 0.0f, 1.0f};
  float theta_o = 0.0f;
  float theta_e = 0.0f;
  bool empty = true;
};

float angle_between(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The smallest cone holding both (pbrt-v4's DirectionCone union, by angles).
Cone merge(Cone a, Cone b) {
  if (a.empty) return b;
  if (b.empty) return a;
  if (b.theta_o > a.theta_o) std::swap(a, b);
  const float theta_e = std::max(a.theta_e, b.theta_e);
  const float theta_d = angle_between(a.axis, b.axis);
  if (std::min(theta_d + b.theta_o, kPi) <= a.theta_o) return {a.axis, a.theta_o, theta_e, false};
  const float theta_o = 0.5f * (a.theta_o + theta_d + b.theta_o);
  const glm::vec3 pivot = glm::cross(a.axis, b.axis);
  if (theta_o >= kPi || glm::dot(pivot, pivot) < 1e-12f) return {a.axis, kPi, theta_e, false};
  // Rotate a's axis towards b's by the growth of a's half-angle (Rodrigues' formula).
  const float turn = theta_o - a.theta_o;
  const glm::vec3 k = glm::normalize(pivot);
  const glm::vec3 axis = a.axis * std::cos(turn) + glm::cross(k, a.axis) * std::sin(turn) +
                         k * glm::dot(k, a.axis) * (1.0f - std::cos(turn));
  return {glm::normalize(axis), theta_o, theta_e, false};
}

// Conty and Kulla's orientation measure: the solid angle a cone emits into, cosine-weighted past theta_o.
float orientation_measure(const Cone& cone) {
  const float theta_w = std::min(cone.theta_o + cone.theta_e, kPi);
  const float sin_o = std::sin(cone.theta_o), cos_o = std::cos(cone.theta_o);
  return 2.0f * kPi * (1.0f - cos_o) +
         0.5f * kPi * (2.0f * theta_w * sin_o - std::cos(cone.theta_o - 2.0f * theta_w) - 2.0f * cone.theta_o * sin_o + cos_o);
}

// A cluster of lights while building: box, cone, intensity.
struct Cluster {
  glm::vec3 lower{std::numeric_limits<float>::max()};
  glm::vec3 upper{std::numeric_limits<float>::lowest()};
  Cone cone;
  float intensity = 0.0f;
  bool two_sided = false;

  void add(const Cluster& other) {
    lower = glm::min(lower, other.lower);
    upper = glm::max(upper, other.upper);
    cone = merge(cone, other.cone);
    intensity += other.intensity;
    two_sided = two_sided || other.two_sided;
  }
  float surface_area() const {
    const glm::vec3 d = glm::max(upper - lower, glm::vec3(0.0f));
    return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
};

Cluster cluster_of(const LightBounds& light) {
  Cluster cluster;
  cluster.lower = light.lower;
  cluster.upper = light.upper;
  cluster.cone = {light.axis, std::acos(std::clamp(light.cos_theta_o, -1.0f, 1.0f)),
                  std::acos(std::clamp(light.cos_theta_e, -1.0f, 1.0f)), false};
  cluster.intensity = light.intensity;
  cluster.two_sided = light.two_sided;
  return cluster;
}

std::int16_t snorm(float value) { return static_cast<std::int16_t>(std::lround(std::clamp(value, -1.0f, 1.0f) * kSnorm)); }
// Rounds down, so a quantised cosine never narrows a cone.
std::int16_t snorm_floor(float value) {
  return static_cast<std::int16_t>(std::floor(std::clamp(value, -1.0f, 1.0f) * kSnorm));
}

}  // namespace

struct LightTree::Build {
  LightTree& tree;
  std::span<const LightBounds> lights;
  std::vector<Cluster> clusters;  // per light
  std::vector<std::uint32_t> order;
  float root_diagonal = 0.0f;

  void node(std::uint32_t index, std::uint32_t begin, std::uint32_t end, int depth, std::uint64_t trail) {
    Cluster total;
    for (std::uint32_t i = begin; i < end; ++i) total.add(clusters[order[i]]);
    store(index, total);
    // Descent stops at clusters of a few lights that are small against all the
    // lights' extent (a lamp's triangles); scattered lights are resolved one by one.
    const bool small = glm::length(total.upper - total.lower) <= kLeafExtent * root_diagonal;
    if (end - begin == 1 || (end - begin <= kLeafSize && small)) {
      Node& leaf = tree.nodes_[index];
      leaf.leaf = static_cast<std::uint16_t>((end - begin) | (total.two_sided ? kTwoSided : 0));
      leaf.index = static_cast<std::uint32_t>(tree.slot_light_.size());
      for (std::uint32_t i = begin; i < end; ++i) {
        const std::uint32_t light = order[i];
        tree.light_slot_[light] = static_cast<std::uint32_t>(tree.slot_light_.size());
        tree.light_trail_[light] = trail;
        tree.slot_light_.push_back(light);
        tree.slot_pmf_.push_back(clusters[light].intensity / total.intensity);
      }
      return;
    }
    const std::uint32_t middle = split(begin, end, total, depth);
    const auto first_child = static_cast<std::uint32_t>(tree.nodes_.size());
    tree.nodes_.resize(tree.nodes_.size() + 2);
    tree.nodes_[index].index = first_child;  // leaf keeps only the two-sided bit: interior
    node(first_child, begin, middle, depth + 1, trail);
    node(first_child + 1, middle, end, depth + 1, trail | (std::uint64_t{1} << depth));
  }

  glm::vec3 centroid(std::uint32_t light) const { return 0.5f * (clusters[light].lower + clusters[light].upper); }

  // Where to cut [begin, end): the lowest binned surface-area-orientation cost,
  // or the middle by count when all centroids coincide or the tree grows deep.
  std::uint32_t split(std::uint32_t begin, std::uint32_t end, const Cluster& total, int depth) {
    glm::vec3 lower(std::numeric_limits<float>::max()), upper(std::numeric_limits<float>::lowest());
    for (std::uint32_t i = begin; i < end; ++i) {
      lower = glm::min(lower, centroid(order[i]));
      upper = glm::max(upper, centroid(order[i]));
    }
    const glm::vec3 extent = upper - lower;
    const int widest = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    const auto by_count = [&] {
      const std::uint32_t middle = begin + (end - begin) / 2;
      std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end, [&](std::uint32_t a, std::uint32_t b) {
        const float ca = centroid(a)[widest], cb = centroid(b)[widest];
        return ca < cb || (ca == cb && a < b);
      });
      return middle;
    };
    if (!(extent[widest] > 0.0f) || depth >= kBalancedFromDepth) return by_count();

    constexpr int kBins = 12;
    const glm::vec3 box = total.upper - total.lower;
    const float box_widest = std::max({box.x, box.y, box.z});
    float best_cost = std::numeric_limits<float>::max();
    int best_axis = -1, best_plane = 0;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0f)) continue;
      std::array<Cluster, kBins> bins{};
      std::array<std::uint32_t, kBins> counts{};
      const auto bin_of = [&](std::uint32_t light) {
        const float t = (centroid(light)[axis] - lower[axis]) / extent[axis];
        return std::min(kBins - 1, static_cast<int>(t * kBins));
      };
      for (std::uint32_t i = begin; i < end; ++i) {
        const auto bin = static_cast<std::size_t>(bin_of(order[i]));
        bins[bin].add(clusters[order[i]]);
        ++counts[bin];
      }
      std::array<float, kBins> above_cost{};
      Cluster above;
      for (int b = kBins - 1; b > 0; --b) {
        above.add(bins[static_cast<std::size_t>(b)]);
        above_cost[static_cast<std::size_t>(b)] = cost_of(above);
      }
      // Conty and Kulla's regulariser: thin slabs across a long box are poor clusters.
      const float regulariser = box[axis] > 0.0f ? box_widest / box[axis] : 1.0f;
      Cluster below;
      std::uint32_t below_count = 0;
      for (int plane = 1; plane < kBins; ++plane) {
        below.add(bins[static_cast<std::size_t>(plane - 1)]);
        below_count += counts[static_cast<std::size_t>(plane - 1)];
        if (below_count == 0 || below_count == end - begin) continue;
        const float cost = regulariser * (cost_of(below) + above_cost[static_cast<std::size_t>(plane)]);
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_plane = plane;
        }
      }
    }
    if (best_axis < 0) return by_count();
    const auto middle_it = std::partition(order.begin() + begin, order.begin() + end, [&](std::uint32_t light) {
      const float t = (centroid(light)[best_axis] - lower[best_axis]) / extent[best_axis];
      return std::min(kBins - 1, static_cast<int>(t * kBins)) < best_plane;
    });
    const auto middle = static_cast<std::uint32_t>(middle_it - order.begin());
    if (middle == begin || middle == end) return by_count();
    return middle;
  }

  static float cost_of(const Cluster& cluster) {
    if (cluster.cone.empty) return 0.0f;
    // A small floor on the area keeps coincident point lights from all costing nothing.
    return cluster.intensity * orientation_measure(cluster.cone) * (cluster.surface_area() + 1e-6f);
  }

  // Quantises a cluster into node `index`, rounding every bound outwards.
  void store(std::uint32_t index, const Cluster& cluster) {
    Node& node = tree.nodes_[index];
    const glm::vec3 center = 0.5f * (cluster.lower + cluster.upper);
    glm::vec3 stored(0.0f);
    for (int k = 0; k < 3; ++k) {
      const float step = tree.bounds_step_[k];
      const float q = step > 0.0f ? std::round((center[k] - tree.bounds_lower_[k]) / step) : 0.0f;
      node.center[k] = static_cast<std::uint16_t>(std::clamp(q, 0.0f, 65535.0f));
    }
    stored = tree.bounds_lower_ + tree.bounds_step_ * glm::vec3(node.center[0], node.center[1], node.center[2]);
    node.radius = (0.5f * glm::length(cluster.upper - cluster.lower) + glm::length(stored - center)) * 1.0001f + 1e-7f;
    node.intensity = cluster.intensity;

    const glm::vec3 axis = cluster.cone.axis;
    for (int k = 0; k < 3; ++k) node.axis[k] = snorm(axis[k]);
    const glm::vec3 decoded = glm::vec3(node.axis[0], node.axis[1], node.axis[2]) * kInvSnorm;
    // Widen the cone by the axis' quantisation error, so it still holds every direction.
    const float slack = angle_between(decoded, axis) + 1e-4f;
    const float theta_o = std::min(kPi, cluster.cone.theta_o + slack);
    node.cos_theta_o = snorm_floor(std::cos(theta_o));
    const float stored_cos_o = static_cast<float>(node.cos_theta_o) * kInvSnorm;
    node.sin_theta_o = snorm(std::sqrt(std::max(0.0f, 1.0f - stored_cos_o * stored_cos_o)));
    node.cos_theta_e = snorm_floor(std::cos(std::min(kPi, cluster.cone.theta_e + 1e-4f)));
    node.leaf = cluster.two_sided ? kTwoSided : 0;
    node.index = 0;
  }
};

LightTree::LightTree(std::span<const LightBounds> lights) {
  light_trail_.assign(lights.size(), 0);
  light_slot_.assign(lights.size(), kNoSlot);
  Build build{*this, lights, {}, {}};
  build.clusters.reserve(lights.size());
  glm::vec3 lower(std::numeric_limits<float>::max()), upper(std::numeric_limits<float>::lowest());
  for (std::uint32_t i = 0; i < lights.size(); ++i) {
    build.clusters.push_back(cluster_of(lights[i]));
    if (!(lights[i].intensity > 0.0f) || !std::isfinite(lights[i].intensity)) continue;
    build.order.push_back(i);
    lower = glm::min(lower, lights[i].lower);
    upper = glm::max(upper, lights[i].upper);
  }
  if (build.order.empty()) return;
  bounds_lower_ = lower;
  bounds_step_ = (upper - lower) / 65535.0f;
  build.root_diagonal = glm::length(upper - lower);
  nodes_.resize(2);  // the root and an unused neighbour, so that child pairs start at even indices
  build.node(0, 0, static_cast<std::uint32_t>(build.order.size()), 0, 0);
}

float LightTree::importance(std::uint32_t node, const glm::vec3& point, const glm::vec3& normal) const {
  return importance(nodes_[node], point, normal);
}

float LightTree::importance(const Node& node, const glm::vec3& point, const glm::vec3& normal) const {
  const glm::vec3 center = bounds_lower_ + bounds_step_ * glm::vec3(node.center[0], node.center[1], node.center[2]);
  const glm::vec3 to_point = point - center;
  const float distance2 = glm::dot(to_point, to_point);
  const float radius2 = node.radius * node.radius;
  // Inside the bounding sphere every direction is possible: only the distance clamp is left.
  if (distance2 <= radius2) return node.intensity / std::max(radius2, 1e-12f);
  const float inv_distance = 1.0f / std::sqrt(distance2);
  const glm::vec3 w = to_point * inv_distance;  // from the cluster to the point
  // Half-angle theta_b of the cone of directions the bounding sphere subtends.
  const float sin_b = node.radius * inv_distance;
  const float cos_b = std::sqrt(std::max(0.0f, 1.0f - sin_b * sin_b));

  // Emission: cos(max(0, theta_w - theta_o - theta_b)), zero past theta_e.
  const glm::vec3 axis = glm::vec3(node.axis[0], node.axis[1], node.axis[2]) * kInvSnorm;
  float cos_w = std::min(1.0f, glm::dot(axis, w));
  if (node.leaf & kTwoSided) cos_w = std::abs(cos_w);
  const float sin_w = std::sqrt(std::max(0.0f, 1.0f - cos_w * cos_w));
  const float cos_o = static_cast<float>(node.cos_theta_o) * kInvSnorm;
  const float sin_o = static_cast<float>(node.sin_theta_o) * kInvSnorm;
  float cos_x = 1.0f, sin_x = 0.0f;  // theta_x = max(0, theta_w - theta_o)
  if (cos_w < cos_o) {
    cos_x = cos_w * cos_o + sin_w * sin_o;
    sin_x = std::max(0.0f, sin_w * cos_o - cos_w * sin_o);
  }
  const float cos_emit = cos_x >= cos_b ? 1.0f : cos_x * cos_b + sin_x * sin_b;
  if (cos_emit <= static_cast<float>(node.cos_theta_e) * kInvSnorm) return 0.0f;

  // Reception: cos(max(0, theta_i - theta_b)) for the receiver's normal.
  const float cos_i = -glm::dot(normal, w);
  const float sin_i = std::sqrt(std::max(0.0f, 1.0f - cos_i * cos_i));
  const float cos_receive = cos_i >= cos_b ? 1.0f : cos_i * cos_b + sin_i * sin_b;
  if (cos_receive <= 0.0f) return 0.0f;
  return node.intensity * cos_emit * cos_receive / distance2;
}

// The one descent both sample() and pmf() make: at every interior node `turn`
// gets the probability of the left child and says whether to go right. Returns
// the leaf reached with the product of the chosen branches' probabilities in
// `pmf`, or kNoNode where both children of a node are bounded by zero.
template <typename Turn>
std::uint32_t LightTree::descend(const glm::vec3& point, const glm::vec3& normal, float& pmf, Turn&& turn) const {
  std::uint32_t index = 0;
  pmf = 1.0f;
  while ((nodes_[index].leaf & ~kTwoSided) == 0) {
    const std::uint32_t first = nodes_[index].index;
    const float left = importance(nodes_[first], point, normal);
    const float right = importance(nodes_[first + 1], point, normal);
    const float total = left + right;
    if (!(total > 0.0f)) return kNoNode;
    const float p_left = left / total;
    const bool go_right = turn(p_left);
    pmf *= go_right ? 1.0f - p_left : p_left;
    index = first + (go_right ? 1u : 0u);
  }
  return index;
}

LightTree::Choice LightTree::sample(const glm::vec3& point, const glm::vec3& normal, float u) const {
  if (nodes_.empty()) return {};
  float pmf = 1.0f;
  // One number for the whole descent: rescale the part of [0, 1) that was chosen.
  const std::uint32_t index = descend(point, normal, pmf, [&u](float p_left) {
    if (u < p_left) {
      u = std::min(u / p_left, kOneMinusEpsilon);
      return false;
    }
    u = std::min((u - p_left) / (1.0f - p_left), kOneMinusEpsilon);
    return true;
  });
  if (index == kNoNode) return {};
  const Node& leaf = nodes_[index];
  const std::uint32_t count = leaf.leaf & ~kTwoSided;
  for (std::uint32_t k = 0; k < count; ++k) {
    const float p = slot_pmf_[leaf.index + k];
    if (u < p || k + 1 == count) return {slot_light_[leaf.index + k], pmf * p};
    u -= p;
  }
  return {};
}

float LightTree::pmf(const glm::vec3& point, const glm::vec3& normal, std::uint32_t light) const {
  if (light >= light_slot_.size() || light_slot_[light] == kNoSlot) return 0.0f;
  std::uint64_t trail = light_trail_[light];
  float pmf = 1.0f;
  const std::uint32_t index = descend(point, normal, pmf, [&trail](float) {
    const bool go_right = (trail & 1u) != 0;
    trail >>= 1;
    return go_right;
  });
  return index == kNoNode ? 0.0f : pmf * slot_pmf_[light_slot_[light]];
}

float LightTree::estimate(const glm::vec3& point, const glm::vec3& normal) const {
  if (nodes_.empty()) return 0.0f;
  // The nodes kEstimateDepth levels down (or leaves above that) cover every
  // light once; their bounds summed are much tighter than the root's alone.
  std::array<std::uint32_t, 2 * (1u << kEstimateDepth)> stack{};
  std::array<int, stack.size()> depth{};
  std::size_t size = 1;
  float sum = 0.0f;
  while (size > 0) {
    --size;
    const std::uint32_t index = stack[size];
    const Node& node = nodes_[index];
    if ((node.leaf & ~kTwoSided) != 0 || depth[size] == kEstimateDepth) {
      sum += importance(node, point, normal);
      continue;
    }
    const int next = depth[size] + 1;
    stack[size] = node.index;
    depth[size] = next;
    stack[size + 1] = node.index + 1;
    depth[size + 1] = next;
    size += 2;
  }
  return sum;
}

}  // namespace camanim::render
