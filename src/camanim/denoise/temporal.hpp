// Temporal reuse along the camera path: the irradiance of neighbouring frames,
// reprojected exactly through the centre frame's depth and both frames' stored
// cameras (camanim renders static scenes, so a surface point stays where it is),
// with samples rejected where the frames disagree about the surface.
//
// Pixel p of the target frame sees the world point X = o + depth_p * d_p (its
// pixel-centre ray, as the depth AOV was made). X is projected into the source
// frame, and each of the four bilinear taps q around the projection is kept only
// when
//   - q has a surface, and X lies on q's tangent plane: |n_p . (X_q - X)| <=
//     max_plane_distance * depth_p (disocclusions, silhouettes);
//   - n_p . n_q >= min_normal_cosine (creases, the other side of a thin wall);
//   - the demodulation factors (albedo) differ by at most max_albedo_difference,
//     relatively (factor_difference(); texture and material edges);
// and the whole source frame is skipped for p when the directions from the two
// camera positions to X differ by more than max_view_angle_degrees: without a
// separate specular AOV this keeps view-dependent light (highlights,
// reflections) from being dragged across frames; diffuse light would allow any
// angle. The kept taps are bilinearly re-weighted.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/denoise/feature_frame.hpp"

namespace camanim::denoise {

struct TemporalSettings {
  int radius = 0;  // frames reused on each side (--temporal N)
  float max_plane_distance = 0.01f;
  float min_normal_cosine = 0.9f;
  float max_albedo_difference = 0.1f;
  float max_view_angle_degrees = 10.0f;
  // accumulate_temporal(): a reprojected value whose luminance is more than k
  // deviations from the centre frame's 3x3 neighbourhood is dropped; 0 = off.
  float consistency_sigma = 2.0f;
};

// `source_values` (one per source pixel) resampled at the target's pixels;
// valid[p] = 0 where nothing passed the tests (value and variance are then 0).
// `source_variance` may be null; then variance stays empty.
struct Reprojected {
  std::vector<glm::vec3> value;
  std::vector<float> variance;  // of the value's luminance, from the taps' variances
  std::vector<std::uint8_t> valid;
};
Reprojected reproject(const FeatureFrame& target, const FeatureFrame& source, const std::vector<glm::vec3>& source_values,
                      const std::vector<float>* source_variance, const TemporalSettings& settings);

// The geometric half of reproject(), which does not depend on the signal: per
// target pixel the taps that passed the tests, with their bilinear weights, and
// the cosine of the view-angle change (tested by resample(), so one set of taps
// serves signals with different angle limits).
struct PixelTaps {
  std::array<std::uint32_t, 4> index{};
  std::array<float, 4> weight{};
  std::uint8_t count = 0;
  double view_cosine = -2.0;
};
struct ReprojectionTaps {
  std::vector<PixelTaps> taps;
};
ReprojectionTaps reprojection_taps(const FeatureFrame& target, const FeatureFrame& source, const TemporalSettings& settings);
// The same into `taps`, reusing its memory.
void reprojection_taps(const FeatureFrame& target, const FeatureFrame& source, const TemporalSettings& settings,
                       ReprojectionTaps& taps);
// reproject() with the taps already found; settings.max_view_angle_degrees is `max_view_angle_degrees`.
Reprojected resample(const ReprojectionTaps& taps, const std::vector<glm::vec3>& source_values,
                     const std::vector<float>* source_variance, float max_view_angle_degrees);

// The centre frame with its irradiance replaced by the equal-weight mean of its
// own and every neighbour's reprojected irradiance (neighbours rendered with the
// same samples per pixel), and its variance by that mean's variance. Besides the
// geometric tests, a reprojected value r is kept only where
//   |l(r) - mean_3x3(l)| <= consistency_sigma * sqrt(var_3x3(l) + var(r)),
// with mean and variance over the centre frame's 3x3 neighbourhood: the
// neighbourhood clipping of temporal antialiasing (Salvi, "An Excursion in
// Temporal Supersampling", GDC 2016) used as a rejection test. It catches what
// the geometry cannot: highlights and reflections that moved with the view. `reused`,
// when given, receives the number of neighbour frames each pixel took.
FeatureFrame accumulate_temporal(const FeatureFrame& centre, const std::vector<const FeatureFrame*>& neighbours,
                                 const TemporalSettings& settings, std::vector<std::uint8_t>* reused = nullptr);

// One per-pixel signal of a frame (irradiance, or a half of the diffuse or specular
// AOV) with the variance of its luminance.
struct Signal {
  const std::vector<glm::vec3>* value;
  const std::vector<float>* variance;
};
struct AccumulatedSignal {
  std::vector<glm::vec3> value;
  std::vector<float> variance;
  std::vector<std::uint8_t> reused;  // neighbour frames each pixel took
};
// accumulate_temporal() for any signal: `signals[i]` belongs to `neighbours[i]`.
AccumulatedSignal accumulate_signal(const FeatureFrame& centre, Signal centre_signal,
                                    const std::vector<const FeatureFrame*>& neighbours, const std::vector<Signal>& signals,
                                    const TemporalSettings& settings);
// The same for several signals of the same frames at once, each neighbour
// reprojected once: signal s of the centre is centre_signals[s], of neighbour i
// signals[i][s], and its view dependence is limited to max_view_angles_degrees[s]
// (in place of settings.max_view_angle_degrees). Same results as one call each.
std::vector<AccumulatedSignal> accumulate_signals(const FeatureFrame& centre, const std::vector<Signal>& centre_signals,
                                                  const std::vector<float>& max_view_angles_degrees,
                                                  const std::vector<const FeatureFrame*>& neighbours,
                                                  const std::vector<std::vector<Signal>>& signals,
                                                  const TemporalSettings& settings);

}  // namespace camanim::denoise
