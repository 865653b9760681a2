// The diffuse and specular AOVs of a frame as the denoiser uses them: each in two
// independent halves (the mean of a pixel's first spp / 2 samples, and of the
// rest), the diffuse one demodulated by the first-hit albedo, each half with the
// variance of its luminance estimated from the difference of the two halves.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "camanim/denoise/feature_frame.hpp"
#include "camanim/image/frame_buffer.hpp"

namespace camanim::denoise {

struct HalfSignal {
  std::vector<glm::vec3> a, b;  // the two halves; their mean is the full estimate
  // Of one half's luminance, per pixel: (l(a) - l(b))^2 / 2, averaged over the 3x3
  // pixels of the same kind (surface or not). The full estimate's is half of it.
  std::vector<float> variance;

  std::vector<glm::vec3> mean() const;
};

struct SplitFrame {
  HalfSignal diffuse;   // diffuse radiance / FeatureFrame::factor (irradiance)
  HalfSignal specular;  // specular radiance, not demodulated
};

// The variance field of `signal` as HalfSignal::variance describes it.
std::vector<float> half_variance(const FeatureFrame& frame, const HalfSignal& signal);

// True when `buffer` holds the diffuse, specular and half AOVs (render --aov denoise).
bool has_split_aovs(const FrameBuffer& buffer);

// The split of `buffer` (has_split_aovs() must hold) for `frame`, made from the
// same buffer: unassociated like the frame's colour, the second half as
// 2 x full - first half (exact for even spp), fireflies of each half clamped
// with clamp_fireflies(firefly_sigma).
SplitFrame make_split_frame(const FeatureFrame& frame, const FrameBuffer& buffer, float firefly_sigma);

// The colour diffuse * factor + specular with alpha re-associated, in a copy of
// `original` (whose AOVs are carried over unchanged).
FrameBuffer remodulate_split(const FeatureFrame& frame, const std::vector<glm::vec3>& diffuse,
                             const std::vector<glm::vec3>& specular, const FrameBuffer& original);

}  // namespace camanim::denoise
