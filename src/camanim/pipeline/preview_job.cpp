#include "camanim/pipeline/preview_job.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>

#include "camanim/base/errors.hpp"
#include "camanim/overlay/contact_sheet.hpp"
#include "camanim/overlay/overview_annotations.hpp"
#include "camanim/overlay/path_overlay.hpp"
#include "camanim/overlay/projection.hpp"
#include "camanim/pipeline/image_sequence_sink.hpp"
#include "camanim/pipeline/scene_lint.hpp"
#include "camanim/pipeline/shot_session.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// Scenes larger than this across are likely not modelled in metres.
constexpr double kLargeSceneUnits = 300.0;

struct View {
  std::string name;  // file part and caption
  FrameCamera camera;
};

void check_size(int width, int height, const char* option) {
  if (width < 16 || height < 16 || width > 16384 || height > 16384)
    throw InputError(located_message("", option, std::to_string(width) + "x" + std::to_string(height) + " is not a usable image size"));
}

// Fails before any rendering when OUT cannot hold files (not a directory, no permission).
void prepare_output_directory(const fs::path& directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory))
    throw OutputError(located_message(directory.string(), "", "cannot create the output directory" +
                                                                  (error ? ": " + error.message() : std::string())));
  const fs::path probe = directory / (".camanim-probe-" + std::to_string(::getpid()));
  { std::ofstream out(probe); if (!out) throw OutputError(located_message(directory.string(), "", "cannot write files in the output directory")); }
  fs::remove(probe, error);
}

// Every point an automatic overview must show: the path, the look-at targets
// and the scene's subject (its bounds, or the bulk of its triangles when a
// ground plane or sky dome stretches the bounds far beyond it).
std::vector<glm::dvec3> framed_points(const CameraPath& path, const PathPlot& plot, const Bounds& subject) {
  std::vector<glm::dvec3> points;
  for (const PlotSample& sample : plot.samples) points.push_back(sample.position);
  for (const PathKeyframe& key : path.keyframes)
    if (key.look_at) points.push_back(*key.look_at);
  if (!subject.empty())
    for (const glm::dvec3& corner : box_corners(subject)) points.push_back(corner);
  return points;
}

std::vector<View> choose_views(const PreviewJob& job, const Scene& scene, const std::vector<glm::dvec3>& framed,
                               const PathPlot& plot, const OverviewOverlayOptions& overlay) {
  if (job.scene_camera) {
    const int index = *job.scene_camera;
    if (index < 0 || index >= static_cast<int>(scene.cameras.size()))
      throw InputError(located_message(scene.source, "--camera", "camera " + std::to_string(index) + " does not exist (the scene has " +
                                                                      std::to_string(scene.cameras.size()) + ")"));
    return {{"camera", scene_camera_view(scene.cameras[static_cast<std::size_t>(index)], job.width, job.height)}};
  }
  if (job.from_look_at)
    return {{"camera", look_at_camera(job.from_look_at->first, job.from_look_at->second, job.vfov_degrees, job.width, job.height)}};
  std::vector<View> views;
  for (const OverviewView view : job.views) {
    const Projection projection = view == OverviewView::three_quarter ? Projection::perspective : Projection::orthographic;
    const FrameMargins margins = overview_margins(job.width, job.height, projection, plot, overlay);
    views.push_back({std::string(to_string(view)), frame_overview(view, framed, job.width, job.height, margins)});
  }
  return views;
}

FrameMetadata view_metadata(const FrameCamera& camera, const std::string& settings) {
  FrameMetadata metadata;
  metadata.position = {camera.origin.x, camera.origin.y, camera.origin.z};
  metadata.settings = settings;
  return metadata;
}

void warn(PreviewReport& report, std::ostream& log, const std::string& message) {
  log << "camanim: warning: " << message << '\n';
  report.warnings.push_back(message);
}

// The spec every render of a preview shares: the preview integrator, the job's
// samples and threads; review frames (if any) as the job lists them.
ShotSpec preview_spec(const PreviewJob& job) {
  ShotSpec spec = job.shot;
  spec.settings.integrator = Integrator::preview;
  spec.frames = job.frames;
  spec.width.reset();
  spec.height.reset();
  return spec;
}

// "frames 10-14, 20" for a warning.
std::string describe_spans(const std::vector<FrameSpan>& spans) {
  std::string text = spans.size() == 1 && spans.front().first == spans.front().last ? "frame " : "frames ";
  for (std::size_t i = 0; i < spans.size(); ++i) {
    if (i > 0) text += ", ";
    text += std::to_string(spans[i].first);
    if (spans[i].last == spans[i].first) continue;
    text += '-';  // appended apart: GCC 12 warns (-Wrestrict, a false positive) on "-" + string
    text += std::to_string(spans[i].last);
  }
  return text;
}

// Where review frames go inside OUT.
fs::path review_frame_pattern(const PreviewJob& job) { return job.output_dir / "frame_####.png"; }

}  // namespace

std::vector<fs::path> preview_outputs(const PreviewJob& job, const std::vector<int>& frames) {
  std::vector<fs::path> files;
  if (job.scene_camera || job.from_look_at) {
    files.push_back(job.output_dir / "overview_camera.png");
  } else {
    for (const OverviewView view : job.views) files.push_back(job.output_dir / ("overview_" + std::string(to_string(view)) + ".png"));
  }
  for (const int frame : frames) files.push_back(frame_output_path(review_frame_pattern(job).string(), frame));
  if (job.contact_sheet) files.push_back(job.output_dir / "contact_sheet.png");
  return files;
}

PreviewReport run_preview_job(const PreviewJob& job, std::ostream& log, bool log_is_terminal) {
  const auto start = Clock::now();
  PreviewReport report;

  // Load and validate everything before rendering anything.
  ShotPlan plan(preview_spec(job));
  for (const std::string& warning : plan.path().warnings) warn(report, log, warning);
  const std::vector<int> frames = job.frames.empty() ? std::vector<int>{} : plan.frames();
  check_size(job.width, job.height, "--resolution");
  if (job.thumbnail_width < 16 || job.thumbnail_width > 4096)
    throw InputError(located_message("", "--thumbnail-width", "must be in [16, 4096]"));
  if (!job.overwrite)
    for (const fs::path& file : preview_outputs(job, frames))
      if (fs::exists(file)) throw InputError(located_message(file.string(), "", "exists; pass --overwrite to replace it"));
  // Review frames are `render --overlay path` frames: the same sink draws and writes them.
  ImageSequenceSink review_frames(
      {.pattern = review_frame_pattern(job).string(), .overwrite = true, .overlay_path = true});

  SceneLibrary library(log_is_terminal);
  const ShotSession session(std::move(plan), library, log);
  const CameraPath& path = session.plan().path();
  const Shot& shot = session.plan().shot();
  const Scene& scene = *session.scene().scene;
  const PathPlot plot = plot_path(path, shot);
  if (plot.degenerate)
    warn(report, log, located_message(path.source, "", "the camera never moves (the path has zero length): it is drawn as one point"));
  const Bounds subject = subject_bounds(scene);
  report.subject = subject;
  const std::vector<glm::dvec3> framed = framed_points(path, plot, subject);
  if (!job.units && !subject.empty() && glm::length(subject.upper - subject.lower) > kLargeSceneUnits)
    warn(report, log, located_message(scene.source, "", "the scene is " + format_fixed(glm::length(subject.upper - subject.lower), 0) +
                                                            " units across, shown as metres (glTF's unit); if it is modelled "
                                                            "in millimetres or inches, pass --units mm or --units in"));

  // Overviews: render the view, decide visibility by rays from it, draw, write.
  Bounds extent;
  for (const glm::dvec3& p : framed) extent.extend(p);
  OverviewOverlayOptions overlay_options;
  overlay_options.colour_by = job.colour_by;
  overlay_options.frustum_every = job.frustum_every;
  overlay_options.frustum_depth = 0.03 * glm::length(extent.upper - extent.lower);
  overlay_options.unit = job.units.value_or(kMetres);
  const std::vector<std::string> shot_caption = describe_shot(job.shot.scene_file.filename().string(),
                                                              job.shot.path_file.filename().string(), shot, plot, overlay_options.unit);
  // Where the path meets the scene (scene-aware lint's collisions and frames inside geometry): drawn red.
  overlay_options.flagged =
      lint_scene(path, shot, session.render_scene().tracer(), {}, [&](double t) { session.pose_at_shot_time(t); }).colliding;
  if (!overlay_options.flagged.empty())
    warn(report, log, located_message(path.source, "", "the path collides with the scene in " +
                                                           describe_spans(overlay_options.flagged) +
                                                           " (drawn red); see camanim lint --scene"));
  overlay_options.caption = shot_caption;
  overlay_options.caption.insert(overlay_options.caption.begin() + 2, "three_quarter view");  // the widest: every view gets the same margins
  const std::vector<View> views = choose_views(job, scene, framed, plot, overlay_options);
  prepare_output_directory(job.output_dir);

  const OutputSettings& output = session.plan().spec().output;
  const std::string settings_text = "camanim preview " + session.settings_text();
  if (job.verbose) log << "camanim: settings " << settings_text << '\n';
  auto write = [&](const fs::path& file, const FrameBuffer& image, const Canvas& overlay, const FrameMetadata& metadata) {
    write_frame(file, image, output, metadata, &overlay);
    report.files.push_back(file);
    log << "camanim: wrote " << file.string() << '\n';
  };

  for (const View& view : views) {
    const FrameBuffer image = session.render_view(view.camera, 0);
    std::size_t inside = 0;
    for (const PlotSample& sample : plot.samples) inside += in_view(view.camera, sample.position) ? 1 : 0;
    if (inside == 0) warn(report, log, "overview_" + view.name + ": the path is entirely outside the view");
    overlay_options.caption[2] = view.name + " view";
    OverlayLayout layout;
    const Canvas overlay = draw_overview_overlay(view.camera, path, shot, plot,
                                                 path_visibility(session.render_scene().tracer(), view.camera, plot), overlay_options,
                                                 &layout);
    report.layouts.push_back(std::move(layout));
    report.cameras.push_back(view.camera);
    write(job.output_dir / ("overview_" + view.name + ".png"), image, overlay,
          view_metadata(view.camera, settings_text + " view=" + view.name));
  }

  // Review frames at the path's resolution, each from its own camera, lens included.
  FrameSink* const sinks[] = {&review_frames};
  ProgressReporter progress(static_cast<int>(frames.size()), log, log_is_terminal, {}, job.verbose);
  render_sequence(session, frames, sinks, &progress, log);
  progress.clear_line();
  for (const int frame : frames) {
    report.files.push_back(review_frames.file_of(frame));
    log << "camanim: wrote " << review_frames.file_of(frame).string() << '\n';
  }

  // Contact sheet of every Nth frame.
  if (job.contact_sheet) {
    std::vector<std::string> sheet_caption{shot_caption[0] + "  |  " + shot_caption[1], ""};
    for (std::size_t i = 2; i < shot_caption.size(); ++i) sheet_caption[1] += (i > 2 ? "  |  " : "") + shot_caption[i];
    ContactSheetLayout layout;
    layout.columns = job.sheet_columns;
    layout.tile_width = job.thumbnail_width;
    layout.tile_height = std::max(1, static_cast<int>(std::lround(job.thumbnail_width * static_cast<double>(path.height) / path.width)));
    layout.font_size = std::max(12, job.thumbnail_width / 22);
    const std::vector<int> sheet_frames = contact_sheet_frames(shot.frame_count(), job.sheet_every);
    std::size_t thumbnails = 0;
    auto thumbnail = [&](int frame) {
      if (log_is_terminal)
        log << "\rcontact sheet: thumbnail " << ++thumbnails << "/" << sheet_frames.size() << std::flush;
      return session.render_view(session.plan().camera(frame, layout.tile_width, layout.tile_height), frame);
    };
    const ContactSheet sheet = build_contact_sheet(sheet_frames, thumbnail,
                                                   [&](int frame) { return frame / shot.fps(); }, layout, sheet_caption);
    if (log_is_terminal) log << '\r' << std::string(40, ' ') << '\r';
    write(job.output_dir / "contact_sheet.png", sheet.image, sheet.labels, view_metadata(FrameCamera{}, settings_text));
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  log << "camanim: preview: " << report.files.size() << (report.files.size() == 1 ? " file" : " files") << " written to "
      << job.output_dir.string() << " in " << ProgressReporter::format_duration(report.seconds) << '\n';
  return report;
}

}  // namespace camanim
