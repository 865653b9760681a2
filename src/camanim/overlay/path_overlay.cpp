#include "camanim/overlay/path_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "camanim/camera/look_at.hpp"
#include "camanim/overlay/projection.hpp"
#include "camanim/render/ray_tracer.hpp"

namespace camanim {

namespace {

const Colour kOutline(0.0f, 0.0f, 0.0f, 0.6f);
const Colour kKeyColour(1.0f, 1.0f, 1.0f, 1.0f);
const Colour kFrustumColour(0.92f, 0.92f, 0.92f, 0.75f);
const Colour kLookAtColour(1.0f, 0.35f, 0.85f, 1.0f);
const Colour kUpcomingColour(1.0f, 0.85f, 0.1f, 1.0f);

int auto_font_size(int requested, int height) { return requested > 0 ? requested : std::max(12, height / 48); }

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

// Places a label near `point`, trying four sides, avoiding boxes already placed.
void place_label(Canvas& canvas, std::vector<TextBox>& placed, const std::string& text, int font_size, glm::dvec2 point,
                 double offset, const Colour& text_colour = Colour(1.0f)) {
  const std::pair<glm::dvec2, TextAnchor> candidates[] = {
      {point + glm::dvec2(offset, -offset), TextAnchor::bottom_left},
      {point + glm::dvec2(offset, offset), TextAnchor::top_left},
      {point + glm::dvec2(-offset, -offset), TextAnchor::bottom_right},
      {point + glm::dvec2(-offset, offset), TextAnchor::top_right},
  };
  auto overlaps = [&](const TextBox& box) {
    if (box.corner0.x < 0 || box.corner0.y < 0 || box.corner1.x > canvas.width || box.corner1.y > canvas.height) return true;
    for (const TextBox& other : placed)
      if (box.corner0.x < other.corner1.x && other.corner0.x < box.corner1.x && box.corner0.y < other.corner1.y &&
          other.corner0.y < box.corner1.y)
        return true;
    return false;
  };
  for (const auto& [anchor_point, anchor] : candidates) {
    const TextBox box = measure_label(text, font_size, anchor_point, anchor);
    if (overlaps(box)) continue;
    placed.push_back(draw_label(canvas, text, font_size, anchor_point, anchor, text_colour));
    return;
  }
  placed.push_back(draw_label(canvas, text, font_size, candidates[0].first, candidates[0].second, text_colour));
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

// Speed or time legend: a colour bar with its scale, and the two line styles. Bottom right.
TextBox draw_legend(Canvas& canvas, const PathPlot& plot, ColourBy by, int font_size, double path_width) {
  const double scale = font_size / 15.0;
  const double bar_width = 300.0 * scale, bar_height = 12.0 * scale, pad = 10.0 * scale;
  const double line_height = font_size * 1.45;
  const double box_width = bar_width + 2 * pad;
  const double box_height = pad + line_height + bar_height + 4 * scale + line_height + line_height + pad;
  const glm::dvec2 corner1(canvas.width - 12.0 * scale, canvas.height - 12.0 * scale);
  const glm::dvec2 corner0 = corner1 - glm::dvec2(box_width, box_height);
  fill_rect(canvas, corner0, corner1, Colour(0.0f, 0.0f, 0.0f, 0.6f));
  const bool by_speed = by == ColourBy::speed;
  const double top_value = by_speed ? plot.max_speed : plot.duration;
  double y = corner0.y + pad + font_size;
  draw_text(canvas, by_speed ? "path colour: speed (m/s)" : "path colour: time (s)", font_size, {corner0.x + pad, y},
            Colour(1.0f));
  y += line_height - font_size + 4 * scale;
  const double bar_x = corner0.x + pad;
  for (int i = 0; i < static_cast<int>(std::ceil(bar_width)); ++i)
    fill_rect(canvas, {bar_x + i, y}, {std::min(bar_x + i + 1, bar_x + bar_width), y + bar_height},
              scale_colour(i / bar_width));
  y += bar_height + 4 * scale + font_size;
  const int decimals = top_value >= 10.0 ? 0 : 1;
  const std::string labels[3] = {"0", format_fixed(top_value * 0.5, decimals), format_fixed(top_value, decimals)};
  for (int i = 0; i < 3; ++i) {
    const TextBox box = measure_label(labels[i], font_size, {0, 0}, TextAnchor::top_left);
    const double text_width = box.corner1.x - box.corner0.x - 8.0;
    draw_text(canvas, labels[i], font_size, {bar_x + bar_width * i * 0.5 - text_width * i * 0.5, y}, Colour(0.9f, 0.9f, 0.9f, 1.0f));
  }
  y += line_height * 0.5 + 2 * scale;
  // Line styles.
  const double sample = 40.0 * scale;
  const glm::dvec2 solid_a(bar_x, y + font_size * 0.5), solid_b(bar_x + sample, y + font_size * 0.5);
  draw_line(canvas, solid_a, solid_b, kOutline, StrokeStyle{path_width + 3.0});
  draw_line(canvas, solid_a, solid_b, scale_colour(0.5), StrokeStyle{path_width});
  draw_text(canvas, "visible", font_size, {solid_b.x + 6 * scale, y + font_size * 0.9}, Colour(1.0f));
  const double second = bar_x + bar_width * 0.45;
  const glm::dvec2 dash_a(second, y + font_size * 0.5), dash_b(second + sample, y + font_size * 0.5);
  draw_line(canvas, dash_a, dash_b, with_alpha(scale_colour(0.5), 0.6f),
            StrokeStyle{path_width * 0.8, path_width * 2.5, path_width * 2.0});
  draw_text(canvas, "behind geometry", font_size, {dash_b.x + 6 * scale, y + font_size * 0.9}, Colour(1.0f));
  return {corner0, corner1};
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
                                       const PathPlot& plot) {
  return {scene_name + "  |  " + path_name,
          std::to_string(shot.frame_count()) + " frames at " + format_fixed(shot.fps(), shot.fps() == std::floor(shot.fps()) ? 0 : 2) +
              " fps  |  " + format_fixed(plot.duration, 2) + " s  |  path " + format_fixed(plot.length, 1) +
              " m  |  max speed " + format_fixed(plot.max_speed, 2) + " m/s"};
}

Canvas draw_overview_overlay(const FrameCamera& view, const CameraPath& path, const Shot& shot, const PathPlot& plot,
                             const PathVisibility& visibility, const OverviewOverlayOptions& options) {
  Canvas canvas(view.width, view.height);
  const int font_size = auto_font_size(options.font_size, view.height);
  const double path_width = options.path_width > 0.0 ? options.path_width : std::max(2.5, view.height / 200.0);
  const double near = kOverlayNear;
  const double aspect = static_cast<double>(path.width) / path.height;
  auto key_hidden = [&](std::size_t k) { return k < visibility.keys_hidden.size() && visibility.keys_hidden[k]; };

  // Frusta under everything else: every N frames (faint), then the keys (white).
  if (options.frustum_every > 0) {
    for (int frame = 0; frame < shot.frame_count(); frame += options.frustum_every)
      draw_frustum(canvas, view, shot.sample(frame).pose, aspect, options.frustum_depth * 0.8,
                   with_alpha(kFrustumColour, 0.45f), 1.0, near);
  }
  const double begin_time = shot.track().begin_time();
  for (std::size_t k = 0; k < plot.keys.size(); ++k) {
    const CameraPose pose = shot.sample_at_time(begin_time + plot.keys[k].shot_time).pose;
    draw_frustum(canvas, view, pose, aspect, options.frustum_depth, with_alpha(kKeyColour, key_hidden(k) ? 0.45f : 0.95f),
                 std::max(1.5, path_width * 0.6), near);
  }

  // Look-at targets: a dotted line from the key to its target, and a cross.
  for (const KeyPass& key : plot.keys) {
    const auto& target = path.keyframes[static_cast<std::size_t>(key.key)].look_at;
    if (!target) continue;
    draw_world_line(canvas, view, key.position, *target, with_alpha(kLookAtColour, 0.85f),
                    StrokeStyle{1.5, 3.0, 4.0}, near);
    if (const auto p = project_point(view, *target, near)) draw_cross(canvas, p->pixel, 5.0 * font_size / 15.0, kLookAtColour);
  }

  draw_runs(canvas, view, path_runs(plot, visibility.samples_hidden, sample_colours(plot, options.colour_by)), path_width, near);

  // Overlays that must stay readable: legend and caption first, so key labels avoid them.
  std::vector<TextBox> placed;
  placed.push_back(draw_legend(canvas, plot, options.colour_by, font_size, path_width));
  if (!options.caption.empty()) {
    std::string caption;
    for (const std::string& line : options.caption) caption += (caption.empty() ? "" : "\n") + line;
    placed.push_back(draw_label(canvas, caption, font_size, {12.0, 12.0}, TextAnchor::top_left));
  }
  const double radius = std::max(4.0, font_size * 0.38);
  for (std::size_t k = 0; k < plot.keys.size(); ++k) {
    const auto p = project_point(view, plot.keys[k].position, near);
    if (!p) continue;
    draw_key_marker(canvas, p->pixel, radius, key_hidden(k));
  }
  for (std::size_t k = 0; k < plot.keys.size(); ++k) {
    const auto p = project_point(view, plot.keys[k].position, near);
    if (!p) continue;
    const KeyPass& key = plot.keys[k];
    const std::string& name = path.keyframes[static_cast<std::size_t>(key.key)].name;
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "K" + string.
    std::string text = "K";
    text += std::to_string(key.key);
    if (!name.empty()) text += " " + name;
    text += "  " + format_fixed(key.shot_time, 2) + " s";
    place_label(canvas, placed, text, font_size, p->pixel, radius + 3.0);
  }
  return canvas;
}

Canvas draw_frame_overlay(const FrameCamera& camera, const CameraPath& path, const Shot& shot, int frame,
                          const render::RayTracer* tracer, const FrameOverlayOptions& options) {
  Canvas canvas(camera.width, camera.height);
  const int font_size = auto_font_size(options.font_size, camera.height);
  const double width = std::max(2.5, camera.height / 220.0);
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
  if (!plot.degenerate) draw_runs(canvas, camera, path_runs(plot, visibility.samples_hidden, colours), width, near);

  // Upcoming keys, beyond the current moment, in order.
  const PathPlot keys = plot_path(path, shot, 1.0, now + 1e-6, -1.0);
  std::vector<TextBox> placed;
  int marked = 0;
  for (const KeyPass& key : keys.keys) {
    if (marked >= options.next_keys) break;
    ++marked;
    const auto p = project_point(camera, key.position, near);
    if (!p || !in_view(camera, key.position, near)) continue;
    draw_key_marker(canvas, p->pixel, std::max(4.0, font_size * 0.38), false);
    std::string text = "K";
    text += std::to_string(key.key);
    text += " in " + format_fixed(key.shot_time - now, 1) + " s";
    place_label(canvas, placed, text, font_size, p->pixel, font_size * 0.6);
  }

  const std::string stamp = "frame " + std::to_string(frame) + " / " + std::to_string(shot.frame_count() - 1) + "   t " +
                            format_fixed(now, 3) + " s / " + format_fixed(shot.clock().duration(), 2) + " s";
  draw_label(canvas, stamp, font_size, {12.0, camera.height - 12.0}, TextAnchor::bottom_left);
  return canvas;
}

}  // namespace camanim
