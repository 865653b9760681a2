#include "camanim/overlay/path_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "camanim/camera/look_at.hpp"
#include "camanim/overlay/overview_annotations.hpp"
#include "camanim/overlay/projection.hpp"
#include "camanim/render/ray_tracer.hpp"

namespace camanim {

namespace {

const Colour kOutline(0.0f, 0.0f, 0.0f, 0.6f);
const Colour kKeyColour(1.0f, 1.0f, 1.0f, 1.0f);
const Colour kFrustumColour(0.92f, 0.92f, 0.92f, 0.75f);
const Colour kLookAtColour(1.0f, 0.35f, 0.85f, 1.0f);
const Colour kUpcomingColour(1.0f, 0.85f, 0.1f, 1.0f);
const Colour kFlaggedColour(1.0f, 0.1f, 0.1f, 0.9f);

Colour with_alpha(Colour colour, float alpha) {
  colour.a *= alpha;
  return colour;
}

// A run of world points drawn as one stroke, with one colour per segment.
struct WorldRun {
  std::vector<glm::dvec3> points;
  std::vector<Colour> colours;
  bool hidden = false;
};

struct ScreenRun {
  std::vector<glm::dvec2> points;
  std::vector<Colour> colours;
};

// Projects a run, cutting it where the near plane clips a segment.
std::vector<ScreenRun> project_run(const FrameCamera& view, const WorldRun& run, double near) {
  std::vector<ScreenRun> out;
  for (std::size_t i = 0; i + 1 < run.points.size(); ++i) {
    const auto clipped = clip_to_near(view, run.points[i], run.points[i + 1], near);
    if (!clipped) continue;
    const auto pa = project_point(view, clipped->first, near * 0.5);
    const auto pb = project_point(view, clipped->second, near * 0.5);
    if (!pa || !pb) continue;
    const bool continues = !out.empty() && clipped->first == run.points[i] && i > 0 && !out.back().points.empty() &&
                           glm::length(out.back().points.back() - pa->pixel) < 1e-6;
    if (!continues) out.push_back({{pa->pixel}, {}});
    out.back().points.push_back(pb->pixel);
    out.back().colours.push_back(run.colours[i]);
  }
  if (out.empty() && run.points.size() == 1) {
    if (const auto p = project_point(view, run.points.front(), near)) out.push_back({{p->pixel}, {run.colours.front()}});
  }
  return out;
}

// Splits the plot at sample visibility changes (each segment split at its
// middle: the first half takes its start sample's state, the second its end's).
std::vector<WorldRun> path_runs(const PathPlot& plot, const std::vector<bool>& hidden, const std::vector<Colour>& colours) {
  std::vector<WorldRun> runs;
  auto state = [&](std::size_t i) { return i < hidden.size() && hidden[i]; };
  auto append = [&](const glm::dvec3& a, const glm::dvec3& b, const Colour& colour, bool is_hidden) {
    if (runs.empty() || runs.back().hidden != is_hidden) runs.push_back({{a}, {}, is_hidden});
    runs.back().points.push_back(b);
    runs.back().colours.push_back(colour);
  };
  if (plot.samples.size() == 1 || plot.degenerate) {
    runs.push_back({{plot.samples.front().position}, {colours.front()}, state(0)});
    return runs;
  }
  for (std::size_t i = 0; i + 1 < plot.samples.size(); ++i) {
    const glm::dvec3 a = plot.samples[i].position, b = plot.samples[i + 1].position;
    const glm::dvec3 middle = 0.5 * (a + b);
    append(a, middle, colours[i], state(i));
    append(middle, b, colours[i + 1], state(i + 1));
  }
  return runs;
}

// Draws path runs: hidden ones dashed and faded under the visible ones, all with a dark outline.
void draw_runs(Canvas& canvas, const FrameCamera& view, const std::vector<WorldRun>& runs, double width, double near) {
  std::vector<std::pair<ScreenRun, bool>> screen;
  for (const WorldRun& run : runs)
    for (ScreenRun& projected : project_run(view, run, near)) screen.emplace_back(std::move(projected), run.hidden);
  const StrokeStyle dashed{width * 0.8, width * 2.5, width * 2.0};
  const StrokeStyle dashed_outline{width * 0.8 + 2.5, width * 2.5, width * 2.0};
  const StrokeStyle solid{width};
  const StrokeStyle solid_outline{width + 3.0};
  for (const bool hidden_pass : {true, false}) {
    for (const auto& [run, hidden] : screen)
      if (hidden == hidden_pass)
        draw_polyline(canvas, run.points, std::span<const Colour>(&kOutline, 1), hidden ? dashed_outline : solid_outline);
    for (const auto& [run, hidden] : screen) {
      if (hidden != hidden_pass) continue;
      if (!hidden) {
        draw_polyline(canvas, run.points, run.colours, solid);
        continue;
      }
      std::vector<Colour> faded = run.colours;
      for (Colour& colour : faded) colour = with_alpha(colour, 0.6f);
      draw_polyline(canvas, run.points, faded, dashed);
    }
  }
}

void draw_world_line(Canvas& canvas, const FrameCamera& view, const glm::dvec3& a, const glm::dvec3& b,
                     const Colour& colour, const StrokeStyle& style, double near) {
  if (const auto segment = project_segment(view, a, b, near)) draw_line(canvas, segment->first, segment->second, colour, style);
}

// A camera frustum: apex at the pose, far rectangle at `depth`, with a tick on the top edge for "up".
void draw_frustum(Canvas& canvas, const FrameCamera& view, const CameraPose& pose, double aspect, double depth,
                  const Colour& colour, double width, double near) {
  const glm::dvec3 forward = camera_forward(pose.rotation), right = camera_right(pose.rotation), up = camera_up(pose.rotation);
  const double half_y = depth * std::tan(glm::radians(pose.vfov_degrees) * 0.5), half_x = half_y * aspect;
  const glm::dvec3 centre = pose.position + depth * forward;
  const glm::dvec3 corners[4] = {centre - half_x * right + half_y * up, centre + half_x * right + half_y * up,
                                 centre + half_x * right - half_y * up, centre - half_x * right - half_y * up};
  const StrokeStyle style{width};
  const StrokeStyle outline{width + 2.0};
  for (const bool is_outline : {true, false}) {
    const Colour& c = is_outline ? kOutline : colour;
    const StrokeStyle& s = is_outline ? outline : style;
    for (int i = 0; i < 4; ++i) {
      draw_world_line(canvas, view, pose.position, corners[i], c, s, near);
      draw_world_line(canvas, view, corners[i], corners[(i + 1) % 4], c, s, near);
    }
    // The "up" tick: a small triangle on the top edge.
    const glm::dvec3 top_middle = centre + half_y * up;
    const glm::dvec3 tip = top_middle + 0.35 * half_y * up;
    draw_world_line(canvas, view, corners[0] + 0.6 * (top_middle - corners[0]), tip, c, s, near);
    draw_world_line(canvas, view, corners[1] + 0.6 * (top_middle - corners[1]), tip, c, s, near);
  }
}

// Key labels: laid out one by one, then drawn (leader lines first, so none crosses a label drawn earlier).
class KeyLabels {
 public:
  KeyLabels(LabelLayout& labels, OverlayLayout& layout, int font_size) : labels_(labels), layout_(layout), font_size_(font_size) {}

  // Places `text`, or `short_text` when it finds no room, joined to `point` by a leader line when moved far.
  void add(const std::string& text, const std::string& short_text, glm::dvec2 point, double offset) {
    for (const std::string* candidate : {&text, &short_text}) {
      const TextBox size = measure_label(*candidate, font_size_, {0.0, 0.0}, TextAnchor::top_left);
      const auto box = labels_.place(point, size.corner1 - size.corner0, offset);
      if (!box) continue;
      const glm::dvec2 nearest = glm::clamp(point, box->corner0, box->corner1);
      layout_.labels.push_back({*candidate, *box, point, glm::length(nearest - point) > 1.6 * offset});
      return;
    }
    layout_.dropped.push_back(text);
  }

  void draw(Canvas& canvas) const {
    for (std::size_t i = 0; i < layout_.labels.size(); ++i) {
      const PlacedLabel& label = layout_.labels[i];
      if (!label.leader) continue;
      const glm::dvec2 nearest = glm::clamp(label.point, label.box.corner0, label.box.corner1);
      draw_line(canvas, label.point, nearest, kOutline, StrokeStyle{2.5});
      draw_line(canvas, label.point, nearest, Colour(1.0f, 1.0f, 1.0f, 0.85f), StrokeStyle{1.0});
    }
    for (std::size_t i = 0; i < layout_.labels.size(); ++i)
      draw_label(canvas, layout_.labels[i].text, font_size_, layout_.labels[i].box.corner0, TextAnchor::top_left);
  }

 private:
  LabelLayout& labels_;
  OverlayLayout& layout_;
  int font_size_;
};

// Marker boxes: a label covers no marker, its own included.
TextBox marker_box(glm::dvec2 centre, double radius) {
  const double r = radius + 1.5;
  return {centre - glm::dvec2(r), centre + glm::dvec2(r)};
}

void draw_key_marker(Canvas& canvas, glm::dvec2 centre, double radius, bool hidden) {
  fill_circle(canvas, centre, radius + 1.5, kOutline);
  if (hidden) {
    stroke_circle(canvas, centre, radius - 1.0, with_alpha(kKeyColour, 0.8f), 2.0);
  } else {
    fill_circle(canvas, centre, radius, kKeyColour);
    fill_circle(canvas, centre, radius * 0.45, Colour(0.1f, 0.1f, 0.1f, 1.0f));
  }
}

void draw_cross(Canvas& canvas, glm::dvec2 centre, double size, const Colour& colour) {
  for (const double width : {4.5, 2.0}) {
    const Colour& c = width > 3.0 ? kOutline : colour;
    draw_line(canvas, centre - glm::dvec2(size, size), centre + glm::dvec2(size, size), c, StrokeStyle{width});
    draw_line(canvas, centre - glm::dvec2(size, -size), centre + glm::dvec2(size, -size), c, StrokeStyle{width});
  }
}

std::vector<Colour> sample_colours(const PathPlot& plot, ColourBy by) {
  std::vector<Colour> colours;
  colours.reserve(plot.samples.size());
  for (std::size_t i = 0; i < plot.samples.size(); ++i) colours.push_back(scale_colour(colour_value(plot, i, by)));
  return colours;
}

}  // namespace

std::string format_fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

PathVisibility path_visibility(const render::RayTracer& tracer, const FrameCamera& view, const PathPlot& plot) {
  std::vector<glm::dvec3> points;
  for (const PlotSample& sample : plot.samples) points.push_back(sample.position);
  PathVisibility visibility;
  visibility.samples_hidden = classify_hidden(tracer, view, points);
  points.clear();
  for (const KeyPass& key : plot.keys) points.push_back(key.position);
  visibility.keys_hidden = classify_hidden(tracer, view, points);
  return visibility;
}

std::vector<std::string> describe_shot(const std::string& scene_name, const std::string& path_name, const Shot& shot,
                                       const PathPlot& plot, const LengthUnit& unit) {
  const int length_decimals = plot.length >= 100.0 ? 0 : 1;
  return {scene_name,
          path_name,
          std::to_string(shot.frame_count()) + " frames at " + format_fixed(shot.fps(), shot.fps() == std::floor(shot.fps()) ? 0 : 2) + " fps",
          format_fixed(plot.duration, 2) + " s",
          "path " + format_length(plot.length, length_decimals, unit),
          "max speed " + format_fixed(plot.max_speed, plot.max_speed >= 100.0 ? 0 : 2) + " " + speed_unit(unit)};
}

namespace {

int caption_lines(int height) { return height >= 400 ? 3 : 2; }

std::vector<std::string> caption_text(int width, int height, const OverviewOverlayOptions& options, const OverlayMetrics& metrics) {
  return pack_caption(options.caption, metrics.font_size, width - 2.0 * metrics.gap - 8.0, caption_lines(height));
}

bool in_flagged(const std::vector<FrameRange>& flagged, double frame) {
  for (const FrameRange& range : flagged)
    if (frame >= range.first - 0.5 && frame <= range.last + 0.5) return true;
  return false;
}

// Flagged stretches: a wide red casing under the path, so its speed colours still show.
void draw_flagged(Canvas& canvas, const FrameCamera& view, const PathPlot& plot, const Shot& shot,
                  const std::vector<FrameRange>& flagged, double width, double near) {
  if (flagged.empty()) return;
  std::vector<glm::dvec2> run;
  const auto flush = [&] {
    if (!run.empty()) draw_polyline(canvas, run, std::span<const Colour>(&kFlaggedColour, 1), StrokeStyle{width * 2.4});
    run.clear();
  };
  for (const PlotSample& sample : plot.samples) {
    const auto p = project_point(view, sample.position, near);
    if (!p || !in_flagged(flagged, sample.shot_time * shot.fps())) {
      flush();
      continue;
    }
    run.push_back(p->pixel);
  }
  flush();
}

// The key's label and its fallback when room is short: "K3 gate  4.60 s", "K3".
std::pair<std::string, std::string> key_texts(const CameraPath& path, const KeyPass& key, const std::string& suffix) {
  const std::string& name = path.keyframes[static_cast<std::size_t>(key.key)].name;
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "K" + string.
  std::string short_text = "K";
  short_text += std::to_string(key.key);
  std::string text = short_text;
  if (!name.empty()) text += " " + name;
  text += suffix;
  return {text, short_text};
}

}  // namespace

FrameMargins overview_margins(int width, int height, Projection projection, const PathPlot& plot,
                              const OverviewOverlayOptions& options) {
  const OverlayMetrics metrics = overlay_metrics(height, options.font_size, options.path_width);
  const TextBox caption = draw_caption(nullptr, caption_text(width, height, options, metrics), metrics);
  const TextBox legend = draw_legend(nullptr, width, height, plot, options.colour_by, options.unit, !options.flagged.empty(), metrics);
  FrameCamera probe;
  probe.projection = projection;
  probe.width = width;
  probe.height = height;
  const TextBox scale = draw_scale_and_axes(nullptr, probe, options.unit, metrics);
  const double bottom = std::max(legend.corner1.y - legend.corner0.y, scale.corner1.y - scale.corner0.y);
  FrameMargins margins;
  margins.left = margins.right = 0.03;
  margins.top = (caption.corner1.y + metrics.gap) / height;
  margins.bottom = (bottom + 2.0 * metrics.gap) / height;
  return margins;
}

Canvas draw_overview_overlay(const FrameCamera& view, const CameraPath& path, const Shot& shot, const PathPlot& plot,
                             const PathVisibility& visibility, const OverviewOverlayOptions& options, OverlayLayout* layout_out) {
  Canvas canvas(view.width, view.height);
  const OverlayMetrics metrics = overlay_metrics(view.height, options.font_size, options.path_width);
  const int font_size = metrics.font_size;
  const double path_width = metrics.path_width;
  const double near = kOverlayNear;
  const double aspect = static_cast<double>(path.width) / path.height;
  auto key_hidden = [&](std::size_t k) { return k < visibility.keys_hidden.size() && visibility.keys_hidden[k]; };
  const double begin_time = shot.track().begin_time();

  // Frusta under everything else: the keys' (white), then every N frames (faint)
  // where no frustum is drawn yet within `spacing` pixels, so they never pile up.
  const double spacing = 3.0 * font_size;
  std::vector<glm::dvec2> apexes;
  std::vector<CameraPose> key_poses;
  for (const KeyPass& key : plot.keys) {
    key_poses.push_back(shot.sample_at_time(begin_time + key.shot_time).pose);
    if (const auto p = project_point(view, key.position, near)) apexes.push_back(p->pixel);
  }
  if (options.frustum_every > 0) {
    for (int frame = 0; frame < shot.frame_count(); frame += options.frustum_every) {
      const CameraPose pose = shot.sample(frame).pose;
      const auto p = project_point(view, pose.position, near);
      if (!p) continue;
      const bool crowded = std::any_of(apexes.begin(), apexes.end(), [&](glm::dvec2 other) { return glm::length(other - p->pixel) < spacing; });
      if (crowded) continue;
      apexes.push_back(p->pixel);
      draw_frustum(canvas, view, pose, aspect, options.frustum_depth * 0.8, with_alpha(kFrustumColour, 0.45f), 1.0, near);
    }
  }
  for (std::size_t k = 0; k < plot.keys.size(); ++k)
    draw_frustum(canvas, view, key_poses[k], aspect, options.frustum_depth, with_alpha(kKeyColour, key_hidden(k) ? 0.45f : 0.95f),
                 std::max(1.0, path_width * 0.6), near);

  // Look-at targets: a dotted line from the key to its target, and a cross.
  std::vector<glm::dvec2> crosses;
  for (const KeyPass& key : plot.keys) {
    const auto& target = path.keyframes[static_cast<std::size_t>(key.key)].look_at;
    if (!target) continue;
    draw_world_line(canvas, view, key.position, *target, with_alpha(kLookAtColour, 0.85f),
                    StrokeStyle{std::max(1.0, path_width * 0.5), 1.2 * path_width, 1.6 * path_width}, near);
    if (const auto p = project_point(view, *target, near)) {
      draw_cross(canvas, p->pixel, 0.33 * font_size, kLookAtColour);
      crosses.push_back(p->pixel);
    }
  }

  draw_flagged(canvas, view, plot, shot, options.flagged, path_width, near);
  draw_runs(canvas, view, path_runs(plot, visibility.samples_hidden, sample_colours(plot, options.colour_by)), path_width, near);

  // What must stay readable comes first; key labels then avoid it, the markers and each other.
  OverlayLayout layout;
  layout.width = view.width;
  layout.height = view.height;
  LabelLayout labels(view.width, view.height);
  const auto reserve = [&](const TextBox& box) {
    if (box.corner1.x <= box.corner0.x) return;
    labels.add_obstacle(box);
    layout.obstacles.push_back(box);
  };
  reserve(draw_legend(&canvas, view.width, view.height, plot, options.colour_by, options.unit, !options.flagged.empty(), metrics));
  reserve(draw_scale_and_axes(&canvas, view, options.unit, metrics));
  reserve(draw_caption(&canvas, caption_text(view.width, view.height, options, metrics), metrics));
  std::vector<glm::dvec2> path_pixels;
  for (const PlotSample& sample : plot.samples)
    if (const auto p = project_point(view, sample.position, near)) path_pixels.push_back(p->pixel);
  labels.add_soft_points(path_pixels);
  for (const glm::dvec2& cross : crosses) reserve(marker_box(cross, 0.33 * font_size + 1.0));

  const double radius = metrics.marker_radius;
  std::vector<std::optional<glm::dvec2>> markers;
  for (std::size_t k = 0; k < plot.keys.size(); ++k) {
    const auto p = project_point(view, plot.keys[k].position, near);
    markers.push_back(p ? std::optional(p->pixel) : std::nullopt);
    if (!p) continue;
    draw_key_marker(canvas, p->pixel, radius, key_hidden(k));
    reserve(marker_box(p->pixel, radius));
    layout.markers.push_back({p->pixel, radius, view.projection == Projection::perspective ? p->depth : 0.0});
  }
  KeyLabels key_labels(labels, layout, font_size);
  for (std::size_t k = 0; k < plot.keys.size(); ++k) {
    if (!markers[k]) continue;
    const auto [text, short_text] = key_texts(path, plot.keys[k], "  " + format_fixed(plot.keys[k].shot_time, 2) + " s");
    key_labels.add(text, short_text, *markers[k], radius + 0.3 * font_size);
  }
  key_labels.draw(canvas);
  if (layout_out) *layout_out = std::move(layout);
  return canvas;
}

Canvas draw_frame_overlay(const FrameCamera& camera, const CameraPath& path, const Shot& shot, int frame,
                          const render::RayTracer* tracer, const FrameOverlayOptions& options, OverlayLayout* layout_out) {
  Canvas canvas(camera.width, camera.height);
  const OverlayMetrics metrics = overlay_metrics(camera.height, options.font_size);
  const int font_size = metrics.font_size;
  const double now = frame / shot.fps();
  // Closer than this the path is under the lens: the near plane for frame overlays.
  const double near = 0.05;
  const PathPlot plot = plot_path(path, shot, 60.0, now, now + options.lookahead);
  PathVisibility visibility;
  if (tracer) visibility = path_visibility(*tracer, camera, plot);
  std::vector<Colour> colours;
  for (const PlotSample& sample : plot.samples) {
    const double ahead = options.lookahead > 0.0 ? (sample.shot_time - now) / options.lookahead : 0.0;
    colours.push_back(with_alpha(kUpcomingColour, static_cast<float>(1.0 - 0.6 * ahead)));
  }
  if (!plot.degenerate) draw_runs(canvas, camera, path_runs(plot, visibility.samples_hidden, colours), metrics.path_width, near);

  OverlayLayout layout;
  layout.width = camera.width;
  layout.height = camera.height;
  LabelLayout labels(camera.width, camera.height);
  const std::string stamp = "frame " + std::to_string(frame) + " / " + std::to_string(shot.frame_count() - 1) + "   t " +
                            format_fixed(now, 3) + " s / " + format_fixed(shot.clock().duration(), 2) + " s";
  const TextBox stamp_box = draw_label(canvas, stamp, font_size, {metrics.gap, camera.height - metrics.gap}, TextAnchor::bottom_left);
  labels.add_obstacle(stamp_box);
  layout.obstacles.push_back(stamp_box);

  // Upcoming keys in view, beyond the current moment, in order; sized by distance.
  const PathPlot keys = plot_path(path, shot, 1.0, now + 1e-6, -1.0);
  struct Marked {
    const KeyPass* key;
    Projected projected;
  };
  std::vector<Marked> marked;
  for (const KeyPass& key : keys.keys) {
    if (static_cast<int>(marked.size()) >= options.next_keys) break;
    const auto p = project_point(camera, key.position, near);
    if (!p || !in_view(camera, key.position, near)) {
      marked.push_back({&key, Projected{glm::dvec2(-1.0), -1.0}});  // counts towards next_keys, not drawn
      continue;
    }
    marked.push_back({&key, *p});
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (const Marked& m : marked)
    if (m.projected.depth > 0.0) nearest = std::min(nearest, m.projected.depth);
  std::vector<double> radii;
  for (const Marked& m : marked) {
    const double shrink = m.projected.depth > 0.0 ? std::clamp(nearest / m.projected.depth, 0.4, 1.0) : 0.0;
    radii.push_back(metrics.marker_radius * shrink);
    if (m.projected.depth <= 0.0) continue;
    draw_key_marker(canvas, m.projected.pixel, radii.back(), false);
    layout.markers.push_back({m.projected.pixel, radii.back(), m.projected.depth});
    const TextBox box = marker_box(m.projected.pixel, radii.back());
    labels.add_obstacle(box);
    layout.obstacles.push_back(box);
  }
  KeyLabels key_labels(labels, layout, font_size);
  for (std::size_t i = 0; i < marked.size(); ++i) {
    if (marked[i].projected.depth <= 0.0) continue;
    const auto [text, short_text] = key_texts(path, *marked[i].key, " in " + format_fixed(marked[i].key->shot_time - now, 1) + " s");
    key_labels.add(text, short_text, marked[i].projected.pixel, radii[i] + 0.3 * font_size);
  }
  key_labels.draw(canvas);
  if (layout_out) *layout_out = std::move(layout);
  return canvas;
}

}  // namespace camanim
