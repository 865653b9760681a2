// What a frame looks like on a display, in numbers: the checks behind the
// default look (docs/output.md) and bench/frame_look.
#pragma once

#include <cstddef>
#include <vector>

#include "camanim/image/frame_output.hpp"

namespace camanim {

struct DisplayStatistics {
  double mean_luma = 0.0;             // mean Rec.709 luma of the display-encoded pixels, 0-1
  double near_white_fraction = 0.0;   // pixels whose every channel is at least 250/255
  double clipped_fraction = 0.0;      // pixels with any channel at 255/255 (a hue lost to clipping)
  double near_black_fraction = 0.0;   // pixels whose luma is at most 5/255
};

// Statistics of linear RGBA pixels (4 floats each, alpha ignored) through the
// display transform of `settings` (tone map and exposure).
DisplayStatistics display_statistics(const std::vector<float>& rgba, const OutputSettings& settings);

}  // namespace camanim
