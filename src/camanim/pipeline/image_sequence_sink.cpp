#include "camanim/pipeline/image_sequence_sink.hpp"

#include <chrono>
#include <optional>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/overlay/path_overlay.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim {
namespace fs = std::filesystem;

ImageSequenceSink::ImageSequenceSink(ImageSequenceOptions options) : options_(std::move(options)) {}

ImageSequenceSink::~ImageSequenceSink() {
  // An exception elsewhere must not leave a write running on a frame being destroyed.
  if (pending_write_.valid()) pending_write_.wait();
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

std::vector<int> ImageSequenceSink::prepare(const ShotSession& session, std::vector<int> frames) const {
  if (frames.empty()) return frames;
  create_parent_folders(file_of(frames.front()));
  if (options_.skip_existing) {
    const std::string extra = extra_settings();
    std::erase_if(frames, [&](int frame) { return read_frame_fingerprint(file_of(frame)) == session.fingerprint(frame, extra); });
  }
  return frames;
}

void ImageSequenceSink::consume(const ShotSession& session, const FramePtr& frame) {
  std::optional<Canvas> overlay;
  if (options_.overlay_path) {
    const ShotPlan& plan = session.plan();
    overlay = draw_frame_overlay(frame->camera, plan.path(), plan.shot(), frame->frame, &session.render_scene().tracer());
  }
  // The previous frame's file must be complete before this one is handed over, so
  // at most one write overlaps rendering and its errors surface one frame late at most.
  if (pending_write_.valid()) write_seconds_ += pending_write_.get();
  pending_write_ = std::async(std::launch::async, [frame, file = file_of(frame->frame), output = session.plan().spec().output,
                                                   metadata = session.metadata(*frame, extra_settings()),
                                                   overlay = std::move(overlay)] {
    const auto start = std::chrono::steady_clock::now();
    write_frame(file, frame->image, output, metadata, overlay ? &*overlay : nullptr);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  });
}

void ImageSequenceSink::finish() {
  if (pending_write_.valid()) write_seconds_ += pending_write_.get();
}

}  // namespace camanim
