// The render run: plan -> check outputs -> frames still to render -> session
// (scene and BVH once) -> render_sequence into the image sink, each frame
// claimed first when the job shares its frames with other workers.
#include "camanim/pipeline/render_job.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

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

// Claims frames just before they render and releases each once its file is
// written, so the claim covers exactly the time another worker must keep off.
class ClaimGate {
 public:
  ClaimGate(double timeout_seconds, ImageSequenceSink& images, const ShotFingerprints& fingerprints, RenderReport& report,
            std::ostream& log)
      : claims_(timeout_seconds), images_(images), fingerprints_(fingerprints), report_(report), log_(log) {
    images_.on_written([this](int frame) {
      const std::lock_guard lock(mutex_);
      held_.erase(frame);
    });
  }
  // A write still in flight calls back into this gate: it must end first.
  ~ClaimGate() {
    images_.wait_for_write();
    images_.on_written({});
  }
  ClaimGate(const ClaimGate&) = delete;
  ClaimGate& operator=(const ClaimGate&) = delete;

  bool operator()(int frame) {
    ClaimAttempt attempt = claims_.try_claim(images_.file_of(frame));
    if (!attempt.held) {
      ++report_.frames_claimed_elsewhere;
      log_ << "camanim: " << frame_label(frame) << ": claimed by " << (attempt.other ? describe(*attempt.other) : "another worker")
           << "; left to it\n";
      return false;
    }
    if (attempt.taken_over) {
      ++report_.claims_taken_over;
      log_ << "camanim: " << frame_label(frame) << ": taking over from " << describe(*attempt.taken_over) << " ("
           << attempt.taken_over->why_abandoned << ")\n";
    }
    // Another worker may have finished it between the first look and the claim.
    if (images_.up_to_date(fingerprints_, frame)) {
      ++report_.frames_skipped;
      return false;
    }
    const std::lock_guard lock(mutex_);
    held_.emplace(frame, std::move(attempt.held));
    return true;
  }

 private:
  static std::string describe(const ClaimInfo& claim) {
    return claim.owner.name() + " since " + format_utc_time(claim.owner.since_unix);
  }

  FrameClaims claims_;
  ImageSequenceSink& images_;
  const ShotFingerprints& fingerprints_;
  RenderReport& report_;
  std::ostream& log_;
  std::mutex mutex_;                                 // held_ is released from the writing thread
  std::map<int, std::unique_ptr<HeldClaim>> held_;  // destroyed before claims_
};

}  // namespace

std::string frame_label(int frame) {
  char text[32];
  std::snprintf(text, sizeof text, "frame %04d", frame);
  return text;
}

RenderReport run_render_job(const RenderJob& job, std::ostream& log, bool log_is_terminal, std::ostream& out) {
  const auto start = Clock::now();
  RenderReport report;

  // Everything that can be checked without the scene is checked first.
  ShotPlan plan(job.shot);
  log_warnings(plan.path().warnings, log);
  ImageSequenceOptions output = job.output;
  if (job.claim) output.skip_existing = true;
  ImageSequenceSink images(output);
  if (job.pixel && job.video) throw InputError(located_message("", "--video", "cannot be combined with --pixel"));
  if (job.pixel) {
    const auto [x, y] = *job.pixel;
    if (x < 0 || x >= plan.width() || y < 0 || y >= plan.height())
      throw InputError(located_message("", "--pixel", "outside the " + std::to_string(plan.width()) + "x" +
                                                          std::to_string(plan.height()) + " frame"));
    SceneLibrary library;
    const ShotSession session(std::move(plan), library, log);
    print_pixels(session, *job.pixel, out);
    report.total_seconds = seconds_since(start);
    return report;
  }
  images.check(plan);
  std::optional<VideoOptions> video = job.video;
  if (video) {
    if (!video->fps) video->fps = plan.shot().fps();
    check_video_options(*video);
    if (!plan.frames().empty()) check_video_frame_format(images.file_of(plan.frames().front()), job.output.pattern);
  }
  const std::vector<int> frames = plan.frames();
  // Skipped frames are part of the video too: every frame of the list is on disk then.
  const auto encode_frames = [&] {
    if (!video) return;
    const auto encode_start = Clock::now();
    std::vector<std::filesystem::path> files;
    for (const int frame : frames) files.push_back(images.file_of(frame));
    const VideoReport encoded = encode_video(files, *video, job.output.pattern);
    log << "camanim: " << describe(encoded, video->output) << '\n';
    report.encode_seconds = seconds_since(encode_start);
  };

  // A run killed while writing (SIGKILL, a lost node) leaves a hidden temporary; its writer is gone, so it goes.
  for (const std::filesystem::path& file : images.remove_stale_temporaries(frames))
    log << "camanim: removed " << file.string() << ", a temporary whose writer is gone\n";
  // Up-to-date frames are set aside before the scene loads: a finished shot costs no load.
  const std::string content_hash = shot_content_hash(plan.spec());  // once: the library below reuses it
  const std::vector<int> pending = images.pending(ShotFingerprints(plan, images.extra_settings(), content_hash), frames);
  report.frames_skipped = static_cast<int>(frames.size() - pending.size());
  if (report.frames_skipped > 0)
    log << "camanim: keeping " << report.frames_skipped << " of " << count_of(frames.size(), "frame")
        << (frames.size() == 1 ? " that is" : " that are") << " up to date (--skip-existing)\n";
  if (pending.empty()) {
    encode_frames();
    report.total_seconds = seconds_since(start);
    return report;
  }
  SceneLibrary library(log_is_terminal);
  library.know_content_hash(plan.spec(), content_hash);
  const ShotSession session(std::move(plan), library, log);
  report.load_seconds = session.scene().load_seconds;
  report.build_seconds = session.scene().build_seconds;
  images.create_folder(pending);  // only now: a scene that fails to load leaves no folder behind
  const ShotFingerprints fingerprints(session.plan(), images.extra_settings(), session.scene().content_hash);
  std::optional<ClaimGate> gate;
  if (job.claim) gate.emplace(job.claim_timeout_seconds, images, fingerprints, report, log);

  if (job.verbose)
    log << "camanim: settings " << session.settings_text(images.extra_settings()) << "\ncamanim: scene loaded in "
        << format_double(std::round(report.load_seconds * 1000) / 1000) << " s, built in "
        << format_double(std::round(report.build_seconds * 1000) / 1000) << " s; rendering " << pending.size() << " of "
        << count_of(frames.size(), "frame") << " to " << job.output.pattern << '\n';
  ProgressReporter progress(static_cast<int>(pending.size()), log, log_is_terminal, {}, job.verbose);
  FrameSink* const sinks[] = {&images};
  const SequenceReport rendered =
      render_sequence(session, pending, sinks, &progress, log, gate ? FrameGate(std::ref(*gate)) : FrameGate());
  if (rendered.frames_rendered > 0) progress.finish(job.output.pattern);
  if (report.frames_claimed_elsewhere > 0)
    log << "camanim: left " << count_of(report.frames_claimed_elsewhere, "frame")
        << " to the other workers that claimed them\n";
  report.frames_rendered = rendered.frames_rendered;
  report.render_seconds = rendered.render_seconds;
  report.rays = rendered.rays;
  report.write_seconds = images.write_seconds();
  encode_frames();
  report.total_seconds = seconds_since(start);
  return report;
}

}  // namespace camanim
