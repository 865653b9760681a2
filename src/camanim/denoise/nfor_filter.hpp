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
// never correlate with the noise they average.
//
// Bandwidth selection, as in NFOR: every fit is made with two bandwidths, k and
// a wider one, and each pixel takes the candidate with the smaller estimated
// error. The estimate comes from the halves: the fit f_a of half a against the
// unfiltered half b, (f_a - b)^2 - var(b), estimates f_a's mean squared error
// (b's noise is independent of a's); the same for f_b against a; (f_a - f_b)^2 / 2
// estimates one fit's variance, half of which the mean of the two fits loses.
// The estimates, relative to the candidate's value like the error measure of
// docs/denoise.md, are averaged over a (2s+1)^2 neighbourhood before the choice.
// A second pass (NFOR's) repeats the fits with weights computed on the first
// pass's output, whose noise is a fraction of the halves', with its variance
// estimated from the two filtered halves; then the first pass takes only the
// narrow bandwidth and the choice is made in the second.
//
// Collaborative filtering, as in NFOR but sparse, for cost: fits are made only
// at every fit_stride-th pixel, each fit reconstructs the pixels of its dense
// core, and each pixel is the mean of the reconstructions it received, weighted
// by their regression weights. Departure from the paper, for cost: no feature
// prefiltering (camanim's depth and normal come from the pixel-centre ray and
// the albedo from 16 samples, so they are nearly noise free).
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
  // Beyond a dense core of (2 dense_radius + 1)^2 pixels the window takes every
  // stride-th row and column, each tap weighted for the stride^2 pixels it
  // stands for (cost; stride 1 is the full window).
  int dense_radius = 3;
  int stride = 2;
  float bandwidth = 0.5f;  // k of the first candidate; chosen by measured error (docs/denoise.md)
  float wide_bandwidth = 1.0f;  // k of the second candidate; 0 = one candidate only
  int selection_radius = 3;     // s: error estimates averaged over (2s+1)^2 pixels
  bool second_pass = true;      // refit with weights from the first pass's output
  // NFOR's collaborative filtering, for cost: fits only at every fit_stride-th
  // pixel in x and y, each reconstructing the pixels of its dense core, and each
  // pixel the mean of the reconstructions it received, weighted by their
  // regression weights. 0 = a fit at every pixel, each keeping only its own.
  // The default fits every pixel and averages: lower error than each pixel's own
  // fit, and with the sparse first pass below cheaper (docs/denoise.md).
  int fit_stride = 1;
  // The same for the first of two passes, which only makes the second pass's guide
  // (every third pixel is a little cheaper, but a worse guide on smooth regions).
  int first_fit_stride = 2;
};

// The cross-filtered mean of `signal`'s two halves, guided by `frame`'s features.
std::vector<glm::vec3> filter_nfor(const FeatureFrame& frame, const HalfSignal& signal, const NforSettings& settings);

}  // namespace camanim::denoise
