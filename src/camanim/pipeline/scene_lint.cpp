#include "camanim/pipeline/scene_lint.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string_view>

#include "camanim/base/errors.hpp"
#include "camanim/overlay/path_plot.hpp"
#include "camanim/pipeline/scene_library.hpp"
#include "camanim/render/scene_probes.hpp"

namespace camanim {

namespace {

using Clock = std::chrono::steady_clock;

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// What one frame (or the move from it to the next) showed.
struct FrameProbe {
  render::InsideTest inside;
  std::optional<render::SweepHit> move;  // from this frame to the next
  render::ViewProbe view;
};

// Everything a finding needs to name its frames.
struct ShotContext {
  const CameraPath& path;
  const Shot& shot;
  const render::RayTracer& tracer;
  std::vector<KeyPass> keys;  // the keys the shot passes, in order
  const ScenePoser& pose;     // empty: the scene as the tracer stands

  void pose_at(double shot_time) const {
    if (pose) pose(shot_time);
  }
};

std::string object_name(const ShotContext& context, int instance) {
  if (instance < 0) return "geometry";
  const Scene& scene = context.tracer.geometry().scene();
  const MeshInstance& drawn = scene.instances[static_cast<std::size_t>(instance)];
  const std::string& mesh = scene.meshes[static_cast<std::size_t>(drawn.mesh)].name;
  return (mesh.empty() ? "mesh " + std::to_string(drawn.mesh) : "mesh '" + mesh + "'") + " (node " +
         std::to_string(drawn.node) + ")";
}

int nearest_key(const ShotContext& context, FrameSpan frames) {
  const double fps = context.shot.fps();
  const double begin = frames.first / fps, end = frames.last / fps;
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (const KeyPass& key : context.keys) {
    const double gap = key.shot_time < begin ? begin - key.shot_time : std::max(0.0, key.shot_time - end);
    if (gap < best_gap) {
      best_gap = gap;
      best = key.key;
    }
  }
  return best;
}

SceneFinding make_finding(const ShotContext& context, const char* check, FrameSpan frames, const std::string& what) {
  SceneFinding finding;
  finding.check = check;
  finding.frames = frames;
  finding.item = frames.first == frames.last ? "frame " + std::to_string(frames.first)
                                             : "frames " + std::to_string(frames.first) + "-" + std::to_string(frames.last);
  finding.begin_time = context.shot.frame_time(frames.first);
  finding.end_time = context.shot.frame_time(frames.last);
  finding.nearest_key = nearest_key(context, frames);
  std::string when = "t = " + fixed(finding.begin_time, 3);
  if (frames.last != frames.first) when += "-" + fixed(finding.end_time, 3);
  when += " s";
  if (finding.nearest_key >= 0 && std::string_view(check) != kCheckKeyInside)
    when += ", nearest keyframes[" + std::to_string(finding.nearest_key) + "]";
  finding.message = what + " (" + when + ")";
  return finding;
}

// Runs of consecutive flagged frames.
std::vector<FrameSpan> flagged_runs(const std::vector<bool>& flagged) {
  std::vector<FrameSpan> runs;
  for (int f = 0; f < static_cast<int>(flagged.size()); ++f) {
    if (!flagged[static_cast<std::size_t>(f)]) continue;
    if (!runs.empty() && runs.back().last == f - 1) {
      runs.back().last = f;
    } else {
      runs.push_back({f, f});
    }
  }
  return runs;
}

// The sphere swept from frame time t0 (position p0) to t1 (p1), the chord halved
// while its middle strays from the curve by more than `tolerance`. `at_frame`:
// t0 is the frame's own time (its sphere is the frame's, not the move's).
void sweep_move(const ShotContext& context, const SceneLintLimits& limits, double tolerance, double t0,
                const glm::dvec3& p0, double t1, const glm::dvec3& p1, int depth, bool at_frame,
                std::optional<render::SweepHit>& hit, std::uint64_t& rays) {
  const double middle_time = 0.5 * (t0 + t1);
  const glm::dvec3 middle = context.shot.sample_at_time(middle_time).pose.position;
  if (depth < limits.max_subdivisions && glm::length(middle - 0.5 * (p0 + p1)) > tolerance) {
    sweep_move(context, limits, tolerance, t0, p0, middle_time, middle, depth + 1, at_frame, hit, rays);
    sweep_move(context, limits, tolerance, middle_time, middle, t1, p1, depth + 1, false, hit, rays);
    return;
  }
  render::SweepTest test = render::sweep_sphere(context.tracer, p0, p1, limits.camera_radius);
  rays += test.rays;
  if (!test.hit) return;
  if (!at_frame) test.hit->swept = true;
  if (!hit) {
    hit = test.hit;
  } else {
    hit->through = hit->through || test.hit->through;
    hit->swept = hit->swept || test.hit->swept;
  }
}

std::vector<FrameProbe> probe_frames(const ShotContext& context, const SceneLintLimits& limits, std::uint64_t& rays) {
  const Shot& shot = context.shot;
  const int count = shot.frame_count();
  const double tolerance = std::max(limits.camera_radius / 4.0, 1e-3);
  std::vector<FrameProbe> probes(static_cast<std::size_t>(count));
  for (int f = 0; f < count; ++f) {
    FrameProbe& probe = probes[static_cast<std::size_t>(f)];
    const PathSample sample = shot.sample(f);
    context.pose_at(shot.frame_time(f));
    probe.inside = render::inside_closed_geometry(context.tracer, sample.pose.position);
    rays += probe.inside.rays;
    if (f + 1 < count) {
      sweep_move(context, limits, tolerance, shot.frame_time(f), sample.pose.position, shot.frame_time(f + 1),
                 shot.sample(f + 1).pose.position, 0, true, probe.move, rays);
    } else {
      // The last frame's own sphere (earlier frames' are the start of their move).
      const render::SweepTest test = render::sweep_sphere(context.tracer, sample.pose.position, sample.pose.position,
                                                          limits.camera_radius);
      rays += test.rays;
      probe.move = test.hit;
    }
    if (probe.inside.inside()) continue;  // what a camera inside geometry sees says nothing more
    probe.view = render::probe_view(context.tracer, make_frame_camera(sample.pose, context.path.width, context.path.height),
                                    limits.coverage_columns);
    rays += probe.view.rays;
  }
  return probes;
}

void report_inside(const ShotContext& context, const std::vector<FrameProbe>& probes, std::vector<SceneFinding>& out) {
  std::vector<bool> flagged;
  for (const FrameProbe& probe : probes) flagged.push_back(probe.inside.inside());
  for (const FrameSpan run : flagged_runs(flagged))
    out.push_back(make_finding(context, kCheckInside, run,
                               "the camera is inside closed geometry, " +
                                   object_name(context, probes[static_cast<std::size_t>(run.first)].inside.instance)));
}

void report_collisions(const ShotContext& context, const SceneLintLimits& limits, const std::vector<FrameProbe>& probes,
                       std::vector<SceneFinding>& out) {
  // A hit along the move from frame f to f + 1 flags both frames; one of the
  // sphere round frame f alone flags f.
  std::vector<bool> flagged(probes.size(), false);
  for (std::size_t f = 0; f < probes.size(); ++f) {
    if (!probes[f].move) continue;
    flagged[f] = true;
    if (probes[f].move->swept && f + 1 < probes.size()) flagged[f + 1] = true;
  }
  for (const FrameSpan run : flagged_runs(flagged)) {
    bool through = false;
    int instance = -1;
    for (int f = run.first; f <= run.last; ++f) {
      const auto& move = probes[static_cast<std::size_t>(f)].move;
      if (!move) continue;
      through = through || move->through;
      if (instance < 0) instance = move->instance;
    }
    const std::string what = through ? "the path passes through " + object_name(context, instance)
                                     : "the camera (radius " + fixed(limits.camera_radius, 2) + " m) comes closer than its radius to " +
                                           object_name(context, instance);
    out.push_back(make_finding(context, kCheckCollision, run, what));
  }
}

void report_keys(const ShotContext& context, std::vector<SceneFinding>& out, std::uint64_t& rays) {
  for (const KeyPass& key : context.keys) {
    context.pose_at(key.shot_time);
    const render::InsideTest inside = render::inside_closed_geometry(context.tracer, key.position);
    rays += inside.rays;
    if (!inside.inside()) continue;
    const int frame = std::clamp(static_cast<int>(std::lround(key.shot_time * context.shot.fps())), 0,
                                 context.shot.frame_count() - 1);
    SceneFinding finding = make_finding(context, kCheckKeyInside, {frame, frame},
                                        "lies inside closed geometry, " + object_name(context, inside.instance));
    finding.item = "keyframes[" + std::to_string(key.key) + "]";
    out.push_back(std::move(finding));
  }
}

void report_views(const ShotContext& context, const SceneLintLimits& limits, const std::vector<FrameProbe>& probes,
                  std::vector<SceneFinding>& out) {
  auto viewed = [&](const FrameProbe& probe) { return !probe.inside.inside(); };
  std::vector<bool> near, empty;
  for (const FrameProbe& probe : probes) {
    near.push_back(viewed(probe) && probe.view.nearest && *probe.view.nearest < limits.near_clearance);
    empty.push_back(viewed(probe) && probe.view.coverage < limits.min_coverage);
  }
  for (const FrameSpan run : flagged_runs(near)) {
    const FrameProbe* closest = nullptr;
    for (int f = run.first; f <= run.last; ++f) {
      const FrameProbe& probe = probes[static_cast<std::size_t>(f)];
      if (!closest || *probe.view.nearest < *closest->view.nearest) closest = &probe;
    }
    out.push_back(make_finding(context, kCheckNearClip, run,
                               object_name(context, closest->view.nearest_instance) + " is " +
                                   fixed(*closest->view.nearest, 3) + " m from the camera in view (closer than " +
                                   fixed(limits.near_clearance, 2) + " m)"));
  }
  for (const FrameSpan run : flagged_runs(empty)) {
    double most = 0.0;
    for (int f = run.first; f <= run.last; ++f) most = std::max(most, probes[static_cast<std::size_t>(f)].view.coverage);
    out.push_back(make_finding(context, kCheckCoverage, run,
                               "geometry covers at most " + fixed(100.0 * most, 0) + "% of the view (less than " +
                                   fixed(100.0 * limits.min_coverage, 0) + "%): the camera looks at almost nothing"));
  }
}

// Frames of collision and inside findings, merged.
std::vector<FrameSpan> colliding_frames(const std::vector<SceneFinding>& findings, int frame_count) {
  std::vector<bool> flagged(static_cast<std::size_t>(std::max(frame_count, 0)), false);
  for (const SceneFinding& finding : findings) {
    if (finding.check != kCheckCollision && finding.check != kCheckInside) continue;
    for (int f = finding.frames.first; f <= finding.frames.last; ++f) flagged[static_cast<std::size_t>(f)] = true;
  }
  return flagged_runs(flagged);
}

void check_limit(bool ok, const char* option, const std::string& problem) {
  if (!ok) throw InputError(located_message("", option, problem));
}

}  // namespace

void check_scene_lint_limits(const SceneLintLimits& limits) {
  check_limit(std::isfinite(limits.camera_radius) && limits.camera_radius >= 0.0 && limits.camera_radius <= 1e6,
              "--camera-radius", "must be in [0, 1e6] world units");
  check_limit(std::isfinite(limits.near_clearance) && limits.near_clearance >= 0.0 && limits.near_clearance <= 1e6,
              "--near-clearance", "must be in [0, 1e6] world units");
  check_limit(std::isfinite(limits.min_coverage) && limits.min_coverage >= 0.0 && limits.min_coverage <= 1.0,
              "--min-coverage", "must be in [0, 1]");
  check_limit(limits.coverage_columns >= 1 && limits.coverage_columns <= 1024, "coverage_columns", "must be in [1, 1024]");
  check_limit(limits.max_subdivisions >= 0 && limits.max_subdivisions <= 16, "max_subdivisions", "must be in [0, 16]");
}

SceneLintReport lint_scene(const CameraPath& path, const Shot& shot, const render::RayTracer& tracer,
                           const SceneLintLimits& limits, const ScenePoser& pose) {
  const auto start = Clock::now();
  SceneLintReport report;
  const ShotContext context{path, shot, tracer, plot_path(path, shot, 1.0).keys, pose};
  const std::vector<FrameProbe> probes = probe_frames(context, limits, report.rays);
  report_inside(context, probes, report.findings);
  report_collisions(context, limits, probes, report.findings);
  report_keys(context, report.findings, report.rays);
  report_views(context, limits, probes, report.findings);
  // In the order a viewer meets them; at one frame, in the order of the checks above.
  std::stable_sort(report.findings.begin(), report.findings.end(),
                   [](const SceneFinding& a, const SceneFinding& b) { return a.frames.first < b.frames.first; });
  report.colliding = colliding_frames(report.findings, shot.frame_count());
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

SceneLintReport lint_scene_file(const CameraPath& path, const SceneLintJob& job, std::ostream& log) {
  check_scene_lint_limits(job.limits);
  ShotSpec spec;
  spec.scene_file = job.scene_file;
  spec.scene_index = job.scene_index;
  spec.lenient = job.lenient;
  spec.allow_outside_uris = job.allow_outside_uris;
  SceneLibrary library;
  const LoadedScene loaded = library.get(spec, log);
  const Shot shot(path);
  RenderScene& render_scene = *loaded.render_scene;
  // Made even for a still scene: it checks the --animation choice as render does.
  const SceneAnimator animator(*loaded.scene, choose_clips(*loaded.scene, job.animation, "--animation"));
  ScenePoser pose;
  if (render_scene.animatable()) {
    pose = [&](double shot_time) {
      const double t = shot_time + job.scene_time_offset;
      render_scene.pose(animator, t, t, true);
    };
  }
  SceneLintReport report = lint_scene(path, shot, render_scene.tracer(), job.limits, pose);
  report.load_seconds = loaded.load_seconds + loaded.build_seconds;
  return report;
}

}  // namespace camanim
