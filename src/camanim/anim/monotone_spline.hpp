// Monotone cubic splines for scalars that must not overshoot their keys (lens
// focus distances, apertures, f-stops): Catmull-Rom velocities limited as
// Fritsch and Carlson (1980) show suffices for monotone pieces, with Hyman's
// (1983) rule of a zero velocity at local extrema.
//
// With the secants d_{j-1} = (c_j - c_{j-1}) / h_{j-1} and d_j around key j:
//     v_j = 0                                  when d_{j-1} d_j <= 0 (an extremum)
//     v_j = sign(d_j) min(|v_cr|, 3 min(|d_{j-1}|, |d_j|))  otherwise,
// where v_cr is the Catmull-Rom velocity of catmull_rom.hpp. Each piece then
// stays between its two keys, so positive keys give positive values and a focus
// pull from A to B never passes B; the curve is C1 like the other splines.
#pragma once

#include <vector>

#include "camanim/anim/catmull_rom.hpp"

namespace camanim {

std::vector<CubicSegment<double>> monotone_segments(const ExtendedKeys<double>& keys);

}  // namespace camanim
