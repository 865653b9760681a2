// The image-sequence sink: each frame written atomically to its file of an
// output pattern, with its pose and fingerprint in the header, optionally with
// the path overlay drawn in (review copies), in the background while the next
// frame renders.
#pragma once

#include <filesystem>
#include <functional>
#include <future>
#include <string>
#include <vector>

#include "camanim/pipeline/frame_sink.hpp"
#include "camanim/pipeline/shot_fingerprint.hpp"

namespace camanim {

struct ImageSequenceOptions {
  std::string pattern;         // e.g. out/frame_####.png (frame_list.hpp)
  bool overwrite = false;      // replace existing files
  bool skip_existing = false;  // keep files whose fingerprint matches
  bool overlay_path = false;   // draw the upcoming path, next keys and a frame stamp in
};

class ImageSequenceSink final : public FrameSink {
 public:
  explicit ImageSequenceSink(ImageSequenceOptions options);
  ~ImageSequenceSink() override;

  // Before the scene loads: the pattern, the format and bit depth, and (unless
  // overwriting or skipping) that no frame file exists yet. Throws InputError.
  void check(const ShotPlan& plan) const;
  // Before rendering (the scene need not be loaded): the frames still to
  // render, dropping those whose file is up to date under --skip-existing.
  std::vector<int> pending(const ShotFingerprints& fingerprints, std::vector<int> frames) const;
  // Once the inputs have loaded: creates the folder of the frames (OutputError when it cannot).
  void create_folder(const std::vector<int>& frames) const;
  // Deletes, in the frames' folder, the hidden temporaries of writers that were
  // killed (remove_stale_temporaries in base/files.hpp); returns them.
  std::vector<std::filesystem::path> remove_stale_temporaries(const std::vector<int>& frames) const;
  // Whether `frame`'s file exists with the fingerprint it would have now.
  bool up_to_date(const ShotFingerprints& fingerprints, int frame) const;
  // Called with each frame number once its file is complete (right after the
  // rename, on the writing thread).
  void on_written(std::function<void(int frame)> callback) { written_ = std::move(callback); }
  // Waits for a write in flight without reporting its errors (for destructors).
  void wait_for_write() const noexcept {
    if (pending_write_.valid()) pending_write_.wait();
  }

  void consume(const ShotSession& session, const FramePtr& frame) override;
  void finish() override;

  std::filesystem::path file_of(int frame) const;
  double write_seconds() const { return write_seconds_; }
  // What this sink changes about a frame, for its fingerprint ("overlay=path").
  std::string extra_settings() const;

 private:
  void complete_pending_write();

  ImageSequenceOptions options_;
  std::future<double> pending_write_;  // at most one write overlaps rendering
  std::function<void(int frame)> written_;
  double write_seconds_ = 0.0;
};

}  // namespace camanim
