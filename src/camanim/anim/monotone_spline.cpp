#include "camanim/anim/monotone_spline.hpp"

#include <algorithm>
#include <cmath>

namespace camanim {

namespace {

double limited_velocity(const ExtendedKeys<double>& keys, std::size_t j) {
  const double before = (keys.values[j] - keys.values[j - 1]) / (keys.times[j] - keys.times[j - 1]);
  const double after = (keys.values[j + 1] - keys.values[j]) / (keys.times[j + 1] - keys.times[j]);
  if (!(before * after > 0.0)) return 0.0;
  const double catmull_rom = (keys.values[j + 1] - keys.values[j - 1]) / (keys.times[j + 1] - keys.times[j - 1]);
  const double limit = 3.0 * std::min(std::abs(before), std::abs(after));
  return std::copysign(std::min(std::abs(catmull_rom), limit), after);
}

}  // namespace

std::vector<CubicSegment<double>> monotone_segments(const ExtendedKeys<double>& keys) {
  std::vector<CubicSegment<double>> segments(keys.segment_count());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::size_t j = s + 1;  // from key j to key j + 1, as catmull_rom_segments
    const double h = keys.times[j + 1] - keys.times[j];
    CubicSegment<double>& segment = segments[s];
    segment.t_begin = keys.times[j];
    segment.t_end = keys.times[j + 1];
    segment.controls = {keys.values[j], keys.values[j] + h / 3.0 * limited_velocity(keys, j),
                        keys.values[j + 1] - h / 3.0 * limited_velocity(keys, j + 1), keys.values[j + 1]};
  }
  return segments;
}

}  // namespace camanim
