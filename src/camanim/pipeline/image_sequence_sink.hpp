// The image-sequence sink: each frame written atomically to its file of an
// output pattern, with its pose and fingerprint in the header, optionally with
// the path overlay drawn in (review copies), in the background while the next
// frame renders.
#pragma once

#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "camanim/pipeline/frame_sink.hpp"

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
  // After it loads, before rendering: creates the output folder (OutputError
  // when it cannot) and returns the frames still to render, dropping those
  // whose file is up to date under --skip-existing.
  std::vector<int> prepare(const ShotSession& session, std::vector<int> frames) const;

  void consume(const ShotSession& session, const FramePtr& frame) override;
  void finish() override;

  std::filesystem::path file_of(int frame) const;
  double write_seconds() const { return write_seconds_; }

 private:
  std::string extra_settings() const;

  ImageSequenceOptions options_;
  std::future<double> pending_write_;  // at most one write overlaps rendering
  double write_seconds_ = 0.0;
};

}  // namespace camanim
