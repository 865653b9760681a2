// The sRGB transfer functions (IEC 61966-2-1), the one copy that the frame
// writer, the image readers, comparisons and texture decoding all use.
#pragma once

#include <algorithm>
#include <cmath>

namespace camanim {

// Display-encoded value in [0, 1] -> linear light; inputs are clamped to [0, 1].
template <class Real>
Real srgb_eotf(Real encoded) {
  const Real v = std::clamp(encoded, Real(0), Real(1));
  return v <= Real(0.04045) ? v / Real(12.92) : std::pow((v + Real(0.055)) / Real(1.055), Real(2.4));
}

// Linear light -> display-encoded value in [0, 1]; inputs are clamped to [0, 1].
template <class Real>
Real srgb_oetf(Real linear) {
  const Real y = std::clamp(linear, Real(0), Real(1));
  return y <= Real(0.0031308) ? Real(12.92) * y : Real(1.055) * std::pow(y, Real(1) / Real(2.4)) - Real(0.055);
}

}  // namespace camanim
