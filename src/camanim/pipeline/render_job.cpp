// The render run: plan -> check outputs -> session (scene and BVH once) ->
// frames still to render -> render_sequence into the image sink.
#include "camanim/pipeline/render_job.hpp"

#include <chrono>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void log_warnings(const std::vector<std::string>& warnings, std::ostream& log) {
  for (const std::string& warning : warnings) log << "camanim: warning: " << warning << '\n';
}

void print_pixels(const ShotSession& session, std::pair<int, int> pixel, std::ostream& out) {
  const auto [x, y] = pixel;
  for (const int frame : session.plan().frames()) {
    const glm::vec4 value = session.render_pixel(frame, x, y);
    out << "frame " << frame << " pixel " << x << "," << y << ": rgba " << format_double(value.r) << " "
        << format_double(value.g) << " " << format_double(value.b) << " " << format_double(value.a) << '\n';
  }
}

}  // namespace

RenderReport run_render_job(const RenderJob& job, std::ostream& log, bool log_is_terminal, std::ostream& out) {
  const auto start = Clock::now();
  RenderReport report;

  // Everything that can be checked without the scene is checked first.
  ShotPlan plan(job.shot);
  log_warnings(plan.path().warnings, log);
  ImageSequenceSink images(job.output);
  if (job.pixel) {
    const auto [x, y] = *job.pixel;
    if (x < 0 || x >= plan.width() || y < 0 || y >= plan.height())
      throw InputError(located_message("", "--pixel", "outside the " + std::to_string(plan.width()) + "x" +
                                                          std::to_string(plan.height()) + " frame"));
  } else {
    images.check(plan);
  }
  std::optional<VideoOptions> video = job.video;
  if (video) {
    if (job.pixel) throw InputError(located_message("", "--video", "cannot be combined with --pixel"));
    if (!video->fps) video->fps = plan.shot().fps();
    check_video_options(*video);
    if (!plan.frames().empty()) check_video_frame_format(images.file_of(plan.frames().front()), job.output.pattern);
  }

  SceneLibrary library;
  const ShotSession session(std::move(plan), library, log);
  report.load_seconds = session.scene().load_seconds;
  report.build_seconds = session.scene().build_seconds;
  if (job.pixel) {
    print_pixels(session, *job.pixel, out);
    report.total_seconds = seconds_since(start);
    return report;
  }

  const std::vector<int>& frames = session.plan().frames();
  const std::vector<int> pending = images.prepare(session, frames);
  report.frames_skipped = static_cast<int>(frames.size() - pending.size());
  if (report.frames_skipped > 0)
    log << "camanim: keeping " << report.frames_skipped << " of " << frames.size()
        << " frames that are up to date (--skip-existing)\n";
  ProgressReporter progress(static_cast<int>(pending.size()), log, log_is_terminal);
  FrameSink* const sinks[] = {&images};
  const SequenceReport rendered = render_sequence(session, pending, sinks, &progress, log);
  if (!pending.empty()) progress.finish();
  report.frames_rendered = rendered.frames_rendered;
  report.render_seconds = rendered.render_seconds;
  report.rays = rendered.rays;
  report.write_seconds = images.write_seconds();
  if (video) {
    // Skipped frames are part of the video too: every frame of the list is on disk now.
    const auto encode_start = Clock::now();
    std::vector<std::filesystem::path> files;
    for (const int frame : frames) files.push_back(images.file_of(frame));
    const VideoReport encoded = encode_video(files, *video, job.output.pattern);
    log << "camanim: " << describe(encoded, video->output) << '\n';
    report.encode_seconds = seconds_since(encode_start);
  }
  report.total_seconds = seconds_since(start);
  return report;
}

}  // namespace camanim
