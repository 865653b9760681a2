// The spatial filter: an edge-avoiding à-trous wavelet transform (Dammertz et al.,
// "Edge-Avoiding À-Trous Wavelet Transform for fast Global Illumination
// Filtering", HPG 2010) on demodulated irradiance, guided by depth, normal and
// albedo, and by the per-pixel variance as in SVGF (Schied et al.,
// "Spatiotemporal Variance-Guided Filtering", HPG 2017).
//
// Iteration i (step 2^i pixels) convolves with the 5x5 B3-spline kernel
// h = (1, 4, 6, 4, 1) / 16 per axis, each tap q of pixel p weighted by
//   w_z = exp(-|z_p - z_q| / (sigma_depth * |grad z_p . (p - q)| + 1e-3 z_p |p - q|))
//   w_n = max(0, n_p . n_q)^sigma_normal
//   w_a = exp(-factor_difference(a_p, a_q) / sigma_albedo)   (relative albedo difference)
//   w_l = exp(-|l_p - l_q| / (sigma_luminance * sqrt(g3x3(var_p)) + 1e-6))
// (l luminance, g3x3 a 3x3 Gaussian); the variance is carried through each
// iteration as sum (h w)^2 var_q / (sum h w)^2. Pixels without a surface are
// filtered only with other such pixels. Deterministic: each output pixel is a
// fixed function of its inputs, whatever the thread count.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "camanim/denoise/feature_frame.hpp"

namespace camanim::denoise {

struct SpatialSettings {
  int iterations = 5;  // 0 = no filtering; the footprint is 4 * 2^iterations pixels wide
  float sigma_luminance = 2.0f;  // chosen by measured error (docs/denoise.md); SVGF uses 4 at 1 spp
  float sigma_normal = 128.0f;
  float sigma_depth = 1.0f;
  float sigma_albedo = 0.1f;
};

// Filters `frame.irradiance` (with `frame.variance`) and returns the filtered
// irradiance; `variance_out`, when given, receives the filtered variance.
std::vector<glm::vec3> filter_spatial(const FeatureFrame& frame, const SpatialSettings& settings,
                                      std::vector<float>* variance_out = nullptr);
// The same for any per-pixel `values` with the variance of their luminance, guided by `frame`'s features.
std::vector<glm::vec3> filter_spatial(const FeatureFrame& frame, const std::vector<glm::vec3>& values,
                                      const std::vector<float>& variance, const SpatialSettings& settings,
                                      std::vector<float>* variance_out = nullptr);

}  // namespace camanim::denoise
