// Pose goldens: a path's sampled camera poses compared with a committed
// `camanim sample` export (JSON Lines), without rendering anything.
#pragma once

#include <filesystem>
#include <string>

#include "camanim/regress/manifest.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

struct PoseCheckResult {
  int frames = 0;                 // frames in the current shot
  int golden_frames = 0;          // lines in the golden file
  int frames_failed = 0;          // frames over a tolerance
  double max_position_error = 0.0;     // units
  double max_orientation_error = 0.0;  // degrees, the angle of q_golden^-1 q_new
  double max_vfov_error = 0.0;         // degrees
  int worst_frame = -1;                // frame of the largest normalised error
  bool failed = false;
  std::string reason;  // one line; empty when it passed
};

// Compares the shot with the golden. Throws InputError naming the golden file
// when it cannot be read or a line is malformed.
PoseCheckResult check_poses(const Shot& shot, const PoseGolden& golden);

// The golden text for a shot: exactly `camanim sample PATH [--fps N]`.
std::string pose_golden_text(const Shot& shot);

}  // namespace camanim
