// `camanim lint`: checks a camera path for moves that are legal but probably not
// what the author meant, and reports each with the keyframes involved.
#pragma once

#include <string>
#include <vector>

#include "camanim/path/path_file.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

struct LintLimits {
  double max_key_turn_degrees = 120.0;    // between consecutive keys
  double min_up_view_degrees = 5.0;       // look-at up vs line of sight
  double spike_ratio = 3.0;               // peak over the shot's median
  double min_angular_spike_degrees = 45.0;  // per second; slower turns never count as spikes
  double overshoot_fraction = 0.10;       // of the keys' bounding-box diagonal
  int samples_per_segment = 256;
  // Long paths get fewer samples per segment (never fewer than 8), so lint stays
  // linear and cheap: about this many dense samples in all.
  int dense_sample_budget = 65536;
};

struct LintFinding {
  std::string item;     // e.g. "keyframes[2]->keyframes[3]"
  std::string message;  // one line, no file name
};

// Frames, inclusive: where the scene checks (pipeline/scene_lint.hpp) report a finding.
struct FrameSpan {
  int first = 0;
  int last = 0;
};

std::vector<LintFinding> lint_path(const CameraPath& path, const LintLimits& limits = {});

}  // namespace camanim
