// Denoising one frame: temporal reuse from neighbouring frames (temporal.hpp),
// then the spatial filter (atrous_filter.hpp), on irradiance demodulated by the
// first-hit albedo (feature_frame.hpp), remodulated at the end. docs/denoise.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "camanim/denoise/atrous_filter.hpp"
#include "camanim/denoise/feature_frame.hpp"
#include "camanim/denoise/temporal.hpp"

namespace camanim::denoise {

struct DenoiseSettings {
  float firefly_sigma = 3.0f;  // clamp_fireflies() k, applied to every frame read; 0 = off
  SpatialSettings spatial;
  TemporalSettings temporal;
};

// The settings as one line of "key=value" text (frame headers).
std::string describe_denoise_settings(const DenoiseSettings& settings);

struct DenoisedFrame {
  FrameBuffer buffer;            // the original's AOVs, denoised colour, same alpha
  double mean_frames_reused = 0;  // neighbour frames a surface pixel took, on average
};

// Denoises `centre` (made from `original`) with `neighbours` (the frames within
// settings.temporal.radius, any order; may be empty).
DenoisedFrame denoise_frame(const FeatureFrame& centre, const FrameBuffer& original,
                            const std::vector<const FeatureFrame*>& neighbours, const DenoiseSettings& settings);

// The in-memory form for `render --denoise`: spatial only, on a buffer that holds
// the depth, normal and albedo AOVs (and ideally variance).
FrameBuffer denoise_buffer(const FrameBuffer& buffer, const FrameCamera& camera, bool transparent,
                           const DenoiseSettings& settings);

}  // namespace camanim::denoise
