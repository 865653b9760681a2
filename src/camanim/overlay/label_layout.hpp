// Label placement for overlays: a greedy layout that puts each label at the
// best free spot among candidates round its point (nearest first, then rings
// further out with a leader line), never over another label, a marker, the
// caption or the legend, and preferring spots that leave the path visible.
// The result is kept as data, so tests check the drawing from its own layout.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/image/canvas.hpp"

namespace camanim {

struct PlacedLabel {
  std::string text;
  TextBox box;
  glm::dvec2 point{0.0};  // what the label names (a key marker's centre), pixels
  bool leader = false;    // moved far from its point: joined to it by a line
};

struct PlacedMarker {
  glm::dvec2 centre{0.0};  // pixels
  double radius = 0.0;     // pixels
  double depth = 0.0;      // from the view, world units (0 for orthographic views)
};

// What an overlay drew where: its labels and the boxes labels had to avoid.
struct OverlayLayout {
  int width = 0, height = 0;
  std::vector<PlacedLabel> labels;
  std::vector<PlacedMarker> markers;  // key markers
  std::vector<TextBox> obstacles;    // caption, legend, scale bar, axis marker, markers
  std::vector<std::string> dropped;  // labels left out because no free spot was found
};

bool overlaps(const TextBox& a, const TextBox& b);
bool inside(const TextBox& box, int width, int height);

class LabelLayout {
 public:
  LabelLayout(int width, int height) : width_(width), height_(height) {}

  // A box no label may cover.
  void add_obstacle(const TextBox& box) { obstacles_.push_back(box); }
  // Points a label should rather not cover (the drawn path), pixels.
  void add_soft_points(std::span<const glm::dvec2> points);

  // The box of size `size` for a label naming `point`: the candidate with the
  // lowest cost among those inside the image and clear of every obstacle and
  // placed label, trying 8 directions at `offset`, then at 2.2, 3.6 and 5.5
  // times it. nullopt when none is free. The box is reserved.
  std::optional<TextBox> place(glm::dvec2 point, glm::dvec2 size, double offset);

  const std::vector<TextBox>& obstacles() const { return obstacles_; }

 private:
  bool free(const TextBox& box) const;
  int soft_points_in(const TextBox& box) const;

  int width_, height_;
  std::vector<TextBox> obstacles_;
  std::vector<TextBox> placed_;
  std::vector<glm::dvec2> soft_;
};

}  // namespace camanim
