// The image-sequence sink: each frame written atomically to its file of an
// output pattern, with its pose and fingerprint in the header, optionally with
// the path overlay drawn in (review copies), in the background while the next
// frames render (write_queue.hpp).
#pragma once

#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "camanim/pipeline/frame_sink.hpp"
#include "camanim/pipeline/shot_fingerprint.hpp"
#include "camanim/pipeline/write_queue.hpp"

namespace camanim {

struct ImageSequenceOptions {
  std::string pattern;         // e.g. out/frame_####.png (frame_list.hpp)
  bool overwrite = false;      // replace existing files
  bool skip_existing = false;  // keep files whose fingerprint matches
  bool overlay_path = false;   // draw the upcoming path, next keys and a frame stamp in
  // Background writing: writer threads, and frames handed over but not yet on
  // disk at most (each holds its frame's buffers). One thread keeps up with
  // rendering on two cores; two frames in flight let a slow encode of one
  // frame overlap the next two renders.
  int writer_threads = 1;
  int frames_in_flight = 2;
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
  // rename, on a writing thread; frames may complete out of order with several threads).
  void on_written(std::function<void(int frame)> callback) { written_ = std::move(callback); }
  // Waits for the writes in flight without reporting their errors (for destructors).
  void wait_for_write() noexcept { writes_.wait(); }

  // Queues the frame's write, then waits for the writes before it: with one
  // writer thread, the frames before this one are on disk when it returns, so
  // a progress line never follows a frame whose write failed.
  void consume(const ShotSession& session, const FramePtr& frame) override;
  void finish() override;
  void check() override { writes_.check(); }

  std::filesystem::path file_of(int frame) const;
  // Writing time summed over the frames written (on the writer threads).
  double write_seconds() const;
  // What this sink changes about a frame, for its fingerprint ("overlay=path").
  std::string extra_settings() const;

 private:
  ImageSequenceOptions options_;
  std::function<void(int frame)> written_;
  mutable std::mutex seconds_mutex_;
  double write_seconds_ = 0.0;
  WriteQueue writes_;  // last: its destructor waits for writes that use the members above
};

}  // namespace camanim
