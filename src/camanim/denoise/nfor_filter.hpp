// The spatial filter after NFOR (Bitterli, Rousselle, Moon, Iglesias-Guitián,
// Adler, Mitchell, Jarosz, Novák, "Nonlinearly Weighted First-order Regression
// for Denoising Monte Carlo Renderings", EGSR 2016): at each pixel p, a weighted
// least-squares fit of the colour over a (2r+1)^2 window as a first-order
// (affine) function of the features
//   x_q = (1, n_q - n_p, a_q - a_p, clamp((z_q - z_p) / z_p, -1, 1), (q - p) / (r + 1))
// (shading normal, albedo, depth, screen position), evaluated at p: the fit's
// constant term. The weights are non-local means on the colour (Rousselle,
// Knaus, Zwicker, "Adaptive rendering with non-local means filtering", 2012) with
// variance cancellation, over (2f+1)^2 patches:
//   d2(p, q) = mean over patch offsets o and channels c of
//     ((u_{p+o} - u_{q+o})^2 - (v_{p+o} + min(v_{p+o}, v_{q+o}))) / (1e-10 + k^2 (v_{p+o} + v_{q+o}))
//   w(p, q) = exp(-max(0, d2)),
// and, as in NFOR, they are computed from the *other* half of the samples: half a
// is fitted with weights from half b and b with weights from a, so the weights
// never correlate with the noise they average; the result is the mean of the two
// fits. Departures from the paper, for cost: no feature prefiltering (camanim's
// depth and normal come from the pixel-centre ray and the albedo from 16
// samples, so they are nearly noise free), one bandwidth k instead of a
// per-pixel selection between two, and each pixel keeps only its own fit (not
// the collaborative average of every window's fit).
// Pixels without a surface are fitted only with each other. Deterministic: every
// output pixel is a fixed function of its inputs, whatever the thread count.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "camanim/denoise/feature_frame.hpp"
#include "camanim/denoise/split_frame.hpp"

namespace camanim::denoise {

struct NforSettings {
  int radius = 7;          // window (2r+1)^2 pixels
  int patch_radius = 1;    // f: (2f+1)^2-pixel patches
  float bandwidth = 0.5f;  // k; chosen by measured error (docs/denoise.md)
};

// The cross-filtered mean of `signal`'s two halves, guided by `frame`'s features.
std::vector<glm::vec3> filter_nfor(const FeatureFrame& frame, const HalfSignal& signal, const NforSettings& settings);

}  // namespace camanim::denoise
