#include "camanim/overlay/path_plot.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/base/name_table.hpp"

namespace camanim {

std::optional<ColourBy> parse_colour_by(std::string_view name) { return value_in(kColourBy, name); }

double shot_time_of(const Shot& shot, double track_time) {
  const double duration = shot.clock().duration();
  double lower = 0.0, upper = duration;
  if (shot.clock().track_time(lower) >= track_time) return lower;
  if (shot.clock().track_time(upper) <= track_time) return upper;
  for (int iteration = 0; iteration < 64 && upper - lower > 1e-12; ++iteration) {
    const double middle = 0.5 * (lower + upper);
    (shot.clock().track_time(middle) < track_time ? lower : upper) = middle;
  }
  return 0.5 * (lower + upper);
}

PathPlot plot_path(const CameraPath& path, const Shot& shot, double samples_per_second, double begin, double end) {
  PathPlot plot;
  plot.duration = shot.clock().duration();
  begin = std::clamp(begin, 0.0, plot.duration);
  end = end < 0.0 ? plot.duration : std::clamp(end, begin, plot.duration);
  const int count = std::max(2, static_cast<int>(std::ceil((end - begin) * samples_per_second)) + 1);
  const double begin_time = shot.track().begin_time();
  plot.samples.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const double shot_time = begin + (end - begin) * i / (count - 1);
    const PathSample sample = shot.sample_at_time(begin_time + shot_time);
    plot.samples.push_back({shot_time, sample.pose.position, sample.speed});
    plot.max_speed = std::max(plot.max_speed, sample.speed);
  }
  for (std::size_t i = 1; i < plot.samples.size(); ++i)
    plot.length += glm::length(plot.samples[i].position - plot.samples[i - 1].position);
  plot.degenerate = plot.length <= 1e-9 * std::max(1.0, glm::length(plot.samples.front().position));

  const double track_begin = shot.track().begin_time(), track_end = shot.track().end_time();
  for (std::size_t k = 0; k < path.keyframes.size(); ++k) {
    const double key_time = path.keyframes[k].key.time;
    if (key_time < track_begin - 1e-9 || key_time > track_end + 1e-9) continue;
    const double shot_time = shot_time_of(shot, key_time);
    if (shot_time < begin - 1e-9 || shot_time > end + 1e-9) continue;
    plot.keys.push_back({static_cast<int>(k), shot_time, path.keyframes[k].key.position});
  }
  return plot;
}

Colour scale_colour(double value) {
  struct Stop {
    double at;
    glm::vec3 colour;
  };
  static constexpr Stop kStops[] = {
      {0.00, {0.15f, 0.35f, 1.00f}}, {0.25, {0.00f, 0.85f, 1.00f}}, {0.50, {0.20f, 0.95f, 0.25f}},
      {0.75, {1.00f, 0.90f, 0.10f}}, {1.00, {1.00f, 0.20f, 0.10f}},
  };
  const double v = std::isfinite(value) ? std::clamp(value, 0.0, 1.0) : 0.0;
  for (std::size_t i = 1; i < std::size(kStops); ++i) {
    if (v > kStops[i].at && i + 1 < std::size(kStops)) continue;
    const double u = (v - kStops[i - 1].at) / (kStops[i].at - kStops[i - 1].at);
    return Colour(glm::mix(kStops[i - 1].colour, kStops[i].colour, static_cast<float>(u)), 1.0f);
  }
  return Colour(kStops[std::size(kStops) - 1].colour, 1.0f);
}

double colour_value(const PathPlot& plot, std::size_t i, ColourBy by) {
  const PlotSample& sample = plot.samples[i];
  if (by == ColourBy::time) return plot.duration > 0.0 ? sample.shot_time / plot.duration : 0.0;
  return plot.max_speed > 0.0 ? sample.speed / plot.max_speed : 0.0;
}

}  // namespace camanim
