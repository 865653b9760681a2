#include "camanim/pipeline/shot_status.hpp"

#include "camanim/image/frame_output.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim {

std::vector<int> ShotStatus::not_done() const {
  std::vector<int> frames_left;
  for (const FrameStatus& status : frames)
    if (status.state != FrameState::done) frames_left.push_back(status.frame);
  return frames_left;
}

ShotStatus shot_status(const ShotPlan& plan, const ImageSequenceOptions& output, double claim_timeout_seconds) {
  const ImageSequenceSink images(output);
  validate_frame_pattern(output.pattern);
  const ShotFingerprints fingerprints(plan, images.extra_settings());
  ShotStatus status;
  for (const int frame : plan.frames()) {
    FrameStatus entry;
    entry.frame = frame;
    entry.file = images.file_of(frame);
    const std::optional<std::string> stored = read_frame_fingerprint(entry.file);
    if (stored && *stored == fingerprints.of(frame)) {
      entry.state = FrameState::done;  // a claim left beside a finished frame changes nothing
    } else if ((entry.claim = read_claim(entry.file, claim_timeout_seconds))) {
      entry.state = entry.claim->abandoned ? FrameState::abandoned : FrameState::claimed;
    } else {
      entry.state = std::filesystem::exists(entry.file) ? FrameState::stale : FrameState::missing;
    }
    ++status.counts[static_cast<std::size_t>(entry.state)];
    status.frames.push_back(std::move(entry));
  }
  return status;
}

std::string format_frame_list(std::span<const int> frames) {
  std::string text;
  const auto append = [&text](const std::string& item) { text += (text.empty() ? "" : ",") + item; };
  std::size_t i = 0;
  while (i < frames.size()) {
    // The longest evenly spaced run from frames[i]; a step-1 run of two is written "A-B", other pairs as two items.
    std::size_t end = i + 1;
    if (i + 1 < frames.size()) {
      const int step = frames[i + 1] - frames[i];
      while (end < frames.size() && frames[end] - frames[end - 1] == step) ++end;
      if (step != 1 && end - i < 3) end = i + 1;
    }
    const int first = frames[i], last = frames[end - 1];
    if (end - i == 1) append(std::to_string(first));
    else if (frames[i + 1] - first == 1) append(std::to_string(first) + "-" + std::to_string(last));
    else append(std::to_string(first) + "-" + std::to_string(last) + ":" + std::to_string(frames[i + 1] - first));
    i = end;
  }
  return text;
}

}  // namespace camanim
