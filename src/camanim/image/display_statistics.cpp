#include "camanim/image/display_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace camanim {

DisplayStatistics display_statistics(const std::vector<float>& rgba, const OutputSettings& settings) {
  DisplayStatistics stats;
  const std::size_t pixels = rgba.size() / 4;
  if (pixels == 0) return stats;
  std::size_t near_white = 0, clipped = 0, near_black = 0;
  double luma_sum = 0.0;
  for (std::size_t p = 0; p < pixels; ++p) {
    float display[3];
    display_encode_rgb(&rgba[4 * p], settings.tone_map, settings.exposure_ev, display);
    float code[3];
    for (int c = 0; c < 3; ++c) code[c] = std::round(std::clamp(display[c], 0.0f, 1.0f) * 255.0f);
    const double luma = 0.2126 * display[0] + 0.7152 * display[1] + 0.0722 * display[2];
    luma_sum += luma;
    near_white += std::min({code[0], code[1], code[2]}) >= 250.0f ? 1 : 0;
    clipped += std::max({code[0], code[1], code[2]}) >= 255.0f ? 1 : 0;
    near_black += luma * 255.0 <= 5.0 ? 1 : 0;
  }
  const auto n = static_cast<double>(pixels);
  stats.mean_luma = luma_sum / n;
  stats.near_white_fraction = static_cast<double>(near_white) / n;
  stats.clipped_fraction = static_cast<double>(clipped) / n;
  stats.near_black_fraction = static_cast<double>(near_black) / n;
  return stats;
}

}  // namespace camanim
