#include "camanim/overlay/flagged_path.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "camanim/overlay/projection.hpp"

namespace camanim {

void draw_flagged_frames(Canvas& canvas, const FrameCamera& view, const Shot& shot, std::span<const FrameSpan> spans,
                         double width) {
  const double duration = shot.clock().duration();
  const double begin_time = shot.track().begin_time();
  const Colour outline(0.0f, 0.0f, 0.0f, 0.7f);
  for (const FrameSpan& span : spans) {
    const double t0 = std::clamp((span.first - 0.5) / shot.fps(), 0.0, duration);
    const double t1 = std::clamp((span.last + 0.5) / shot.fps(), t0, duration);
    const int count = std::max(2, static_cast<int>(std::ceil((t1 - t0) * 120.0)) + 1);  // 120 points a second
    std::vector<glm::dvec3> points;
    for (int i = 0; i < count; ++i)
      points.push_back(shot.sample_at_time(begin_time + t0 + (t1 - t0) * i / (count - 1)).pose.position);
    // Screen polylines, cut where the near plane clips the path.
    std::vector<std::vector<glm::dvec2>> strokes;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const auto segment = project_segment(view, points[i], points[i + 1]);
      if (!segment) continue;
      if (strokes.empty() || glm::length(strokes.back().back() - segment->first) > 1e-6) strokes.push_back({segment->first});
      strokes.back().push_back(segment->second);
    }
    for (const auto& stroke : strokes) draw_polyline(canvas, stroke, std::span<const Colour>(&outline, 1), StrokeStyle{width + 3.0});
    for (const auto& stroke : strokes) draw_polyline(canvas, stroke, std::span<const Colour>(&kFlaggedPathColour, 1), StrokeStyle{width});
  }
}

}  // namespace camanim
