#include "camanim/overlay/label_layout.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace camanim {

bool overlaps(const TextBox& a, const TextBox& b) {
  return a.corner0.x < b.corner1.x && b.corner0.x < a.corner1.x && a.corner0.y < b.corner1.y && b.corner0.y < a.corner1.y;
}

bool inside(const TextBox& box, int width, int height) {
  return box.corner0.x >= 0.0 && box.corner0.y >= 0.0 && box.corner1.x <= width && box.corner1.y <= height;
}

void LabelLayout::add_soft_points(std::span<const glm::dvec2> points) { soft_.insert(soft_.end(), points.begin(), points.end()); }

bool LabelLayout::free(const TextBox& box) const {
  if (!inside(box, width_, height_)) return false;
  for (const TextBox& other : obstacles_)
    if (overlaps(box, other)) return false;
  for (const TextBox& other : placed_)
    if (overlaps(box, other)) return false;
  return true;
}

int LabelLayout::soft_points_in(const TextBox& box) const {
  int count = 0;
  for (const glm::dvec2& p : soft_)
    count += p.x >= box.corner0.x && p.x <= box.corner1.x && p.y >= box.corner0.y && p.y <= box.corner1.y ? 1 : 0;
  return count;
}

std::optional<TextBox> LabelLayout::place(glm::dvec2 point, glm::dvec2 size, double offset) {
  // Directions in order of preference (up-right first, as cartographers do);
  // the box touches the point + r * direction with its nearest corner or edge.
  static const std::array<glm::dvec2, 8> kDirections{{
      {1, -1}, {1, 1}, {-1, -1}, {-1, 1}, {1, 0}, {-1, 0}, {0, -1}, {0, 1},
  }};
  static constexpr std::array<double, 4> kRings{1.0, 2.2, 3.6, 5.5};
  std::optional<TextBox> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t ring = 0; ring < kRings.size(); ++ring) {
    for (std::size_t d = 0; d < kDirections.size(); ++d) {
      const glm::dvec2 direction = kDirections[d];
      const glm::dvec2 touch = point + kRings[ring] * offset * (direction.x != 0.0 && direction.y != 0.0 ? direction * 0.7071 : direction);
      // direction -1/0/1 per axis: the box lies to that side of the touch point (0 = centred on it).
      const glm::dvec2 corner0 = glm::round(touch + 0.5 * size * (direction - glm::dvec2(1.0)));
      const TextBox box{corner0, corner0 + size};
      if (!free(box)) continue;
      // Rings cost more than anything on a nearer ring; within a ring, the path covered, then preference.
      const double cost = 1e6 * static_cast<double>(ring) + 10.0 * soft_points_in(box) + static_cast<double>(d);
      if (cost < best_cost) {
        best_cost = cost;
        best = box;
      }
    }
    if (best) break;  // a nearer ring always wins
  }
  if (best) placed_.push_back(*best);
  return best;
}

}  // namespace camanim
