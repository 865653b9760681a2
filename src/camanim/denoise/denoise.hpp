// Denoising one frame: temporal reuse from neighbouring frames (temporal.hpp),
// then a spatial filter (nfor_filter.hpp or atrous_filter.hpp). Frames with the
// diffuse / specular AOVs (split_frame.hpp) are filtered as two signals, the
// diffuse one demodulated by the first-hit albedo, and summed at the end; frames
// without them are filtered with à-trous on the colour demodulated by the
// albedo (feature_frame.hpp). docs/denoise.md.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/denoise/atrous_filter.hpp"
#include "camanim/denoise/feature_frame.hpp"
#include "camanim/denoise/nfor_filter.hpp"
#include "camanim/denoise/split_frame.hpp"
#include "camanim/denoise/temporal.hpp"

namespace camanim::denoise {

enum class SpatialFilter { nfor, atrous };

struct SpatialFilterInfo {
  SpatialFilter value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<SpatialFilterInfo, 2> kSpatialFilters{{
    {SpatialFilter::nfor, "nfor", "first-order regression over the features, cross-filtered halves (the default; needs the diffuse/specular AOVs)"},
    {SpatialFilter::atrous, "atrous", "edge-avoiding à-trous wavelet guided by the variance (faster)"},
}};

std::string_view to_string(SpatialFilter filter);
std::optional<SpatialFilter> parse_spatial_filter(std::string_view name);

struct DenoiseSettings {
  float firefly_sigma = 3.0f;  // clamp_fireflies() k, applied to every frame read; 0 = off
  // nfor needs the split AOVs; frames without them take atrous on the colour.
  SpatialFilter filter = SpatialFilter::nfor;
  SpatialSettings spatial;
  NforSettings nfor;
  // Without the split AOVs temporal.max_view_angle_degrees limits the reuse of the
  // colour. With them diffuse light is reused at any view angle and specular light
  // within this angle (0 never reuses it). 3 degrees, chosen by measured error
  // (docs/denoise.md): 1 and 6 degrees were both worse.
  float specular_view_angle_degrees = 3.0f;
  TemporalSettings temporal;
};

// The settings as one line of "key=value" text (frame headers).
std::string describe_denoise_settings(const DenoiseSettings& settings);

struct DenoisedFrame {
  FrameBuffer buffer;            // the original's AOVs, denoised colour, same alpha
  double mean_frames_reused = 0;  // neighbour frames a surface pixel took, on average (diffuse, with the split)
  bool split = false;             // filtered as diffuse + specular (else: the colour, with à-trous)
};

// One frame as the denoiser reads it: its features, and its split when the
// buffer has the diffuse / specular AOVs.
struct DenoiseInput {
  const FeatureFrame* features = nullptr;
  const SplitFrame* split = nullptr;  // null without the split AOVs
};

// Denoises `centre` (made from `original`) with `neighbours`: with the split
// when the centre has it (neighbours without it are not reused), else as denoise_frame().
DenoisedFrame denoise_input(const DenoiseInput& centre, const FrameBuffer& original,
                            const std::vector<DenoiseInput>& neighbours, const DenoiseSettings& settings);

// Denoises `centre` (made from `original`) with `neighbours` (the frames within
// settings.temporal.radius, any order; may be empty).
DenoisedFrame denoise_frame(const FeatureFrame& centre, const FrameBuffer& original,
                            const std::vector<const FeatureFrame*>& neighbours, const DenoiseSettings& settings);

// The in-memory form for `render --denoise`: spatial only, on a buffer that holds
// the depth, normal and albedo AOVs (and ideally variance and the split).
FrameBuffer denoise_buffer(const FrameBuffer& buffer, const FrameCamera& camera, bool transparent,
                           const DenoiseSettings& settings);

}  // namespace camanim::denoise
