// The `camanim denoise` pass over a finished image sequence: EXR frames with
// the denoise AOVs in, denoised frames out, frame by frame in ascending order
// with a window of 2 N + 1 frames in memory, so it works on farm output
// rendered in any order and its memory is bounded by the window, not the shot.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "camanim/denoise/denoise.hpp"
#include "camanim/image/frame_output.hpp"

namespace camanim {

struct DenoiseJob {
  std::string input_pattern;   // frames written by render: in/frame_####.exr
  std::string output_pattern;  // any format write_frame() takes
  std::string frames;          // frame list (frame_list.hpp); empty = every input frame found
  denoise::DenoiseSettings settings;
  OutputSettings output{.write_alpha = true};  // alpha is written only when the input has it
  bool overwrite = false;
  int threads = 0;  // 0 = all cores; never changes the pixels
};

struct DenoiseReport {
  std::vector<std::filesystem::path> written;
  double mean_frames_reused = 0.0;  // over the frames, of each frame's mean
};

// The frames of `pattern` that exist, ascending (a directory scan).
std::vector<int> find_sequence_frames(const std::string& pattern);

// Checks everything first (patterns, formats, every input listed, no output
// over an input or over an existing file unless overwrite), then denoises.
// Throws InputError naming the file or option; OutputError when writing fails.
// Progress lines go to `log`.
DenoiseReport run_denoise_job(const DenoiseJob& job, std::ostream& log, bool log_is_terminal);

}  // namespace camanim
