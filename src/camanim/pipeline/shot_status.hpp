// Whether a shot is complete on disk: for each frame of a plan, done (its
// file has the fingerprint it would have now), stale, missing, claimed by a
// live worker or abandoned by a dead one. `camanim status` prints this; the
// farm's final job runs it. Reads headers only: no scene load, no rendering.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/pipeline/frame_claim.hpp"
#include "camanim/pipeline/image_sequence_sink.hpp"
#include "camanim/pipeline/shot_plan.hpp"

namespace camanim {

enum class FrameState { done, stale, missing, claimed, abandoned };
inline constexpr std::array<std::string_view, 5> kFrameStateNames = {"done", "stale", "missing", "claimed", "abandoned"};
inline std::string_view to_string(FrameState state) { return kFrameStateNames[static_cast<std::size_t>(state)]; }

struct FrameStatus {
  int frame = 0;
  FrameState state = FrameState::missing;
  std::filesystem::path file;
  std::optional<ClaimInfo> claim;  // for claimed and abandoned frames
};

struct ShotStatus {
  std::vector<FrameStatus> frames;
  std::array<int, 5> counts{};  // by FrameState
  int count(FrameState state) const { return counts[static_cast<std::size_t>(state)]; }
  bool complete() const { return count(FrameState::done) == static_cast<int>(frames.size()); }
  // Every frame that is not done, ready for --frames.
  std::vector<int> not_done() const;
};

// The state of every frame of `plan` written through `output` (its pattern
// and overlay; a done frame is one `render --skip-existing` would keep).
// Throws InputError for a bad pattern or an unreadable scene file.
ShotStatus shot_status(const ShotPlan& plan, const ImageSequenceOptions& output, double claim_timeout_seconds);

// Frames as the shortest list `--frames` reads back to the same frames:
// runs of consecutive frames as A-B, evenly spaced runs of three or more as A-B:S.
std::string format_frame_list(std::span<const int> frames);

}  // namespace camanim
