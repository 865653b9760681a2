#include "camanim/pipeline/image_sequence_sink.hpp"

#include <chrono>
#include <optional>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/overlay/path_overlay.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim {
namespace fs = std::filesystem;

ImageSequenceSink::ImageSequenceSink(ImageSequenceOptions options)
    : options_(std::move(options)), writes_(options_.writer_threads, options_.frames_in_flight) {}

// An exception elsewhere must not leave a write running on a frame being destroyed.
ImageSequenceSink::~ImageSequenceSink() { wait_for_write(); }

double ImageSequenceSink::write_seconds() const {
  const std::lock_guard lock(seconds_mutex_);
  return write_seconds_;
}

fs::path ImageSequenceSink::file_of(int frame) const { return frame_output_path(options_.pattern, frame); }

std::string ImageSequenceSink::extra_settings() const { return options_.overlay_path ? "overlay=path" : ""; }

void ImageSequenceSink::check(const ShotPlan& plan) const {
  validate_frame_pattern(options_.pattern);
  const std::vector<int>& frames = plan.frames();
  if (frames.empty()) return;
  validate_output_settings(file_of(frames.front()), plan.spec().output);
  require_writable_folder(file_of(frames.front()).parent_path());
  if (options_.overwrite || options_.skip_existing) return;
  for (const int frame : frames) {
    const fs::path file = file_of(frame);
    if (fs::exists(file))
      throw InputError(located_message(file.string(), "",
                                       "exists; pass --overwrite to replace it or --skip-existing to keep frames that are up to date"));
  }
}

std::vector<int> ImageSequenceSink::pending(const ShotFingerprints& fingerprints, std::vector<int> frames) const {
  if (options_.skip_existing) std::erase_if(frames, [&](int frame) { return up_to_date(fingerprints, frame); });
  return frames;
}

void ImageSequenceSink::create_folder(const std::vector<int>& frames) const {
  if (!frames.empty()) create_parent_folders(file_of(frames.front()));
}

std::vector<fs::path> ImageSequenceSink::remove_stale_temporaries(const std::vector<int>& frames) const {
  if (frames.empty()) return {};
  return camanim::remove_stale_temporaries(file_of(frames.front()).parent_path());
}

bool ImageSequenceSink::up_to_date(const ShotFingerprints& fingerprints, int frame) const {
  return read_frame_fingerprint(file_of(frame)) == fingerprints.of(frame);
}

void ImageSequenceSink::consume(const ShotSession& session, const FramePtr& frame) {
  std::optional<Canvas> overlay;
  if (options_.overlay_path) {
    const ShotPlan& plan = session.plan();
    overlay = draw_frame_overlay(frame->camera, plan.path(), plan.shot(), frame->frame, &session.render_scene().tracer());
  }
  // Waits while the queue is full, and rethrows an earlier frame's write error.
  writes_.push([this, frame, file = file_of(frame->frame), output = session.plan().spec().output,
                metadata = session.metadata(*frame, extra_settings()), overlay = std::move(overlay),
                written = written_](FrameWriter& writer) {
    const auto start = std::chrono::steady_clock::now();
    writer.write(file, frame->image, output, metadata, overlay ? &*overlay : nullptr);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (written) written(frame->frame);  // at once: a claim must not outlive its frame's rename
    const std::lock_guard lock(seconds_mutex_);
    write_seconds_ += seconds;
  });
  writes_.settle(1);
}

void ImageSequenceSink::finish() { writes_.finish(); }

}  // namespace camanim
