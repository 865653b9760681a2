// Writing rendered frames: linear scene-referred buffers to PNG, JPEG, TIFF
// (exposure, tone map, sRGB) or OpenEXR (linear), atomically, with metadata.
//
// The display transform for 8/16-bit outputs (docs/output.md):
//   1. exposure   x = max(0, c * 2^exposure_ev)
//   2. tone map   agx: camanim's AgX-style view across the channels (agx_view.hpp);
//                 the others per channel: none: min(x, 1); aces: Narkowicz 2015,
//                 (x (2.51 x + 0.03)) / (x (2.43 x + 0.59) + 0.14) clamped to [0, 1];
//                 reinhard: x / (1 + x)
//   3. sRGB OETF  12.92 y for y <= 0.0031308, else 1.055 y^(1/2.4) - 0.055
//   4. quantise   round(v * (2^bits - 1))
// Alpha is coverage and is quantised linearly. EXR gets step 1 only (raw
// scene-referred values scaled by the exposure), no tone map, no OETF.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/image/frame_buffer.hpp"

namespace camanim {

struct Canvas;  // image/canvas.hpp

enum class ToneMap { none, agx, aces, reinhard };

struct ToneMapInfo {
  ToneMap value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<ToneMapInfo, 4> kToneMaps{{
    {ToneMap::none, "none", "clamp to [0, 1]: exact for values already in display range"},
    {ToneMap::agx, "agx",
     "AgX-style view (the default): 16.5 stops, soft shoulder, bright colours go to white without hue skews"},
    {ToneMap::aces, "aces", "Narkowicz's fitted ACES filmic curve per channel: more contrast, saturated highlights"},
    {ToneMap::reinhard, "reinhard", "x / (1 + x) per channel: gentle, never clips, flattens contrast"},
}};

std::string_view to_string(ToneMap tone_map);
std::optional<ToneMap> parse_tone_map(std::string_view name);

struct OutputSettings {
  ToneMap tone_map = ToneMap::agx;  // 8/16-bit outputs only; EXR is never tone mapped
  double exposure_ev = 0.0;          // colour is multiplied by 2^exposure_ev (all formats)
  // 0 = the format's default: 8 for png/jpg/tif, 16 (half) for exr.
  // png and tif also allow 16; exr allows 32 (float); jpg only 8.
  int bits = 0;
  bool write_alpha = true;  // ignored by jpg, which has no alpha
  // png: no row filters before zlib (level 1 either way): several times less
  // encoding work, the same pixels, files of about the same size on clean
  // renders and larger on noisy ones. Not part of fingerprints (the pixels are equal).
  bool fast_encode = false;
};

// Stored in the image header (keys listed in docs/output.md).
struct FrameMetadata {
  int frame = 0;                                   // shot frame number, from 0
  double time = 0.0;                               // shot time, seconds
  double fps = 0.0;                                // frames per second of the shot (video encoding)
  std::array<double, 3> position{};                // camera position, world space, metres
  std::array<double, 4> rotation_xyzw{0, 0, 0, 1};  // camera-to-world quaternion
  double vfov_degrees = 0.0;
  std::string fingerprint;  // Hasher::hex() of the inputs, for --skip-existing
  std::string settings;     // free-text summary of the render settings
};

enum class FrameFormat { png, jpeg, tiff, exr };

// The format for a file name's extension (case-insensitive): .png, .jpg/.jpeg,
// .tif/.tiff, .exr. Throws InputError naming the file for anything else.
FrameFormat frame_format(const std::filesystem::path& file);

// Checks `settings.bits` against the file's format. Throws InputError naming
// the file (unknown extension, unsupported bit depth). write_frame() calls it
// too; the CLI can call it before rendering anything.
void validate_output_settings(const std::filesystem::path& file, const OutputSettings& settings);

// Where an LDR frame's AOV goes: frame_0001.png + "depth" -> frame_0001.depth.exr.
std::filesystem::path aov_path(const std::filesystem::path& frame_file, std::string_view aov);

// The display transform of one pixel, steps 1-3 of the header comment for
// unassociated linear values; results are in [0, 1]. NaN gives 0.
void display_encode_rgb(const float linear[3], ToneMap tone_map, double exposure_ev, float display[3]);
// The same for one channel of a grey pixel (exact for the per-channel tone maps).
float display_encode(float linear, ToneMap tone_map, double exposure_ev);
float tone_map_value(float exposed, ToneMap tone_map);  // step 2 only; step 3 is srgb_oetf() (srgb.hpp)

// The display transform as one line of "key=value" text (fingerprints, headers).
std::string describe_output_settings(const OutputSettings& settings);

struct WriteReport {
  std::size_t nonfinite_values = 0;      // NaN/inf values in rgba, written as 0
  std::size_t nonfinite_aov_values = 0;  // NaN/inf in normal/albedo/variance, NaN/-inf in depth, written as 0
  std::vector<std::filesystem::path> files;  // every file written, the frame last
};

// Writes `buffer` to `file` in the format of its extension, with `metadata`
// in the header. AOVs present in the buffer become extra channels of an EXR
// frame (Z; N.X N.Y N.Z; albedo.R albedo.G albedo.B; samples; variance;
// diffuse.R..B; specular.R..B; diffuse_half.R..B; specular_half.R..B) or, for
// png/jpg/tif, separate EXR files named by aov_path() ("depth", "normal",
// "albedo", "samples", "variance", "diffuse", "specular", "diffuse_half", "specular_half").
// Missing parent directories are created. Every file is first written to a
// hidden temporary in the target's directory and renamed over the target only
// when complete (AOV files first, the frame last), so a failure never leaves a
// partial file and an existing frame implies its AOVs are complete.
// Throws InputError for an unknown extension or unsupported bits, OutputError
// ("file: problem") when a directory or file cannot be written, and
// InternalError when buffer sizes disagree with width x height.
WriteReport write_frame(const std::filesystem::path& file, const FrameBuffer& buffer,
                        const OutputSettings& settings, const FrameMetadata& metadata);

// Same, with `overlay` (a display-referred canvas of the frame's size, e.g. a
// path overlay; nullptr = none) composited over the frame after the display
// transform, so overlay colours are exact in 8/16-bit files. EXR frames get the
// overlay converted to linear (sRGB EOTF) and composited over the exposed
// linear colour. Throws InternalError when the canvas size differs.
WriteReport write_frame(const std::filesystem::path& file, const FrameBuffer& buffer,
                        const OutputSettings& settings, const FrameMetadata& metadata, const Canvas* overlay);

// Writes frames as write_frame() does, keeping what one write sets up for the
// next (the display quantiser of the last settings, the pixel buffers), so a
// sequence allocates nothing per frame. Not thread-safe: one per writing thread.
class FrameWriter {
 public:
  FrameWriter();
  ~FrameWriter();
  FrameWriter(FrameWriter&&) noexcept;
  FrameWriter& operator=(FrameWriter&&) noexcept;

  // write_frame() with `overlay` (nullptr = none); the same bytes, the same errors.
  WriteReport write(const std::filesystem::path& file, const FrameBuffer& buffer, const OutputSettings& settings,
                    const FrameMetadata& metadata, const Canvas* overlay = nullptr);

 private:
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

// The camanim:* header entries of a frame written by write_frame() (plus
// "Software"), all as text; empty when the file is missing or unreadable.
std::map<std::string, std::string> read_frame_metadata(const std::filesystem::path& file);

// The camanim:fingerprint of a frame; nullopt if the file is missing,
// unreadable or has no fingerprint. Never throws for a bad file.
std::optional<std::string> read_frame_fingerprint(const std::filesystem::path& file);

}  // namespace camanim
