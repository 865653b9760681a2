// Frame writing with OpenImageIO: the display transform and quantisation are
// done here (so rounding is ours, not a plugin's), OIIO only encodes.
#include "camanim/image/frame_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <system_error>
#include <utility>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include "camanim/base/name_table.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/agx_view.hpp"
#include "camanim/image/canvas.hpp"
#include "camanim/image/display_quantizer.hpp"
#include "camanim/image/frame_header.hpp"
#include "camanim/image/srgb.hpp"

namespace camanim {
namespace fs = std::filesystem;

std::string_view to_string(ToneMap tone_map) { return name_in(kToneMaps, tone_map); }

std::optional<ToneMap> parse_tone_map(std::string_view name) { return value_in(kToneMaps, name); }

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return text;
}

std::string_view format_name(FrameFormat format) {
  switch (format) {
    case FrameFormat::png: return "png";
    case FrameFormat::jpeg: return "jpg";
    case FrameFormat::tiff: return "tif";
    case FrameFormat::exr: return "exr";
  }
  return "?";
}

[[noreturn]] void output_failed(const fs::path& file, const std::string& problem) {
  throw OutputError(located_message(file.string(), "", problem));
}

// Fails unless `file` decodes whole: a full disk can cut a file short without
// any write reporting it (libtiff's TIFFClose returns nothing).
void require_complete_image(const fs::path& file, const fs::path& target) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(file.string());
  bool complete = in != nullptr;
  if (in) {
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<unsigned char> pixels(spec.image_bytes());
    complete = in->read_image(0, 0, 0, spec.nchannels, spec.format, pixels.data()) && in->close();
  }
  OIIO::geterror();  // clear OIIO's per-thread message
  if (!complete) output_failed(target, "the file was not written completely (is the disk full?)");
}

// Writes one image with OIIO; `data` holds spec.nchannels values of
// `data_type` per pixel, interleaved. Messages name `target`, not the temporary.
// PNG, EXR and JPEG are encoded into memory and the bytes written here, every
// write checked: OIIO's own file writes can lose a full disk's error at the
// final flush and leave a truncated file that would then be renamed into place.
// TIFF goes to the file directly (through OIIO 2.4's memory proxy libtiff
// writes files that do not read back) and is read back whole instead.
void write_image_file(const fs::path& temporary, const fs::path& target, const OIIO::ImageSpec& spec,
                      OIIO::TypeDesc data_type, const void* data) {
  OIIO::Filesystem::IOVecOutput encoded;
  const bool in_memory = frame_format(target) != FrameFormat::tiff;
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(temporary.string(), in_memory ? &encoded : nullptr);
  if (!out) output_failed(target, first_line(OIIO::geterror(), "no writer for this format"));
  if (in_memory && !out->supports("ioproxy"))
    throw InternalError("write_frame: the " + std::string(out->format_name()) + " writer cannot encode into memory");
  if (!out->open(temporary.string(), spec)) {
    output_failed(target, first_line(out->geterror(), "cannot create the file"));
  }
  if (!out->write_image(data_type, data)) {
    const std::string reason = first_line(out->geterror(), "cannot write the pixels");
    out->close();
    output_failed(target, reason);
  }
  if (!out->close() || out->has_error()) {
    output_failed(target, first_line(out->geterror(), "cannot finish the file"));
  }
  if (!in_memory) {
    require_complete_image(temporary, target);
    return;
  }
  const std::vector<unsigned char>& bytes = encoded.buffer();
  if (bytes.empty()) output_failed(target, "the encoder produced no data");
  write_whole_file(temporary, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), target);
}

// --------------------------------------------------------------- pixels

// Zeroes non-finite values in place and counts them; depth keeps +inf (misses).
std::size_t sanitise(std::vector<float>& values, bool allow_positive_infinity) {
  std::size_t count = 0;
  for (float& v : values) {
    if (std::isfinite(v) || (allow_positive_infinity && v == INFINITY)) continue;
    v = 0.0f;
    ++count;
  }
  return count;
}

void check_size(const std::vector<float>& values, std::size_t pixels, std::size_t per_pixel, const char* name,
                bool optional) {
  if (optional && values.empty()) return;
  if (values.size() != pixels * per_pixel) {
    throw InternalError(std::string("write_frame: ") + name + " has " + std::to_string(values.size()) +
                        " values, expected " + std::to_string(pixels * per_pixel));
  }
}

// 8-bit colour without an overlay, the common case, read straight from the
// frame: a non-finite value counts and gives 0, as sanitise() would make it,
// and the table quantiser gives the codes without a pow() per channel. With
// `agx`, the view runs per pixel first (with the exposure `agx_gain`) and the
// quantiser only encodes sRGB.
std::size_t encode_ldr8(const std::vector<float>& rgba, std::size_t pixels, int out_channels,
                        const DisplayQuantizer8& quantize, const AgxView* agx, float agx_gain, bool unassociate,
                        std::vector<std::uint8_t>& out) {
  out.resize(pixels * static_cast<std::size_t>(out_channels));
  std::size_t nonfinite = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    float in[4];
    for (int c = 0; c < 4; ++c) {
      const float value = rgba[4 * p + static_cast<std::size_t>(c)];
      const bool finite = std::isfinite(value);
      nonfinite += finite ? 0 : 1;
      in[c] = finite ? value : 0.0f;
    }
    const float alpha = std::clamp(in[3], 0.0f, 1.0f);
    const float scale = unassociate && alpha > 0.0f ? 1.0f / alpha : 1.0f;
    std::uint8_t* o = &out[p * static_cast<std::size_t>(out_channels)];
    if (agx) {
      const float gain = scale * agx_gain;
      const float exposed[3] = {in[0] * gain, in[1] * gain, in[2] * gain};
      float display_linear[3];
      agx->apply(exposed, display_linear);
      for (int c = 0; c < 3; ++c) o[c] = quantize(display_linear[c]);
    } else {
      for (int c = 0; c < 3; ++c) o[c] = quantize(in[c] * scale);
    }
    if (out_channels == 4) o[3] = static_cast<std::uint8_t>(std::lround(alpha * 255.0f));
  }
  return nonfinite;
}

// 8/16-bit colour with display_encode() per channel (16-bit, or an overlay composited in).
template <typename Out>
void encode_ldr(const std::vector<float>& rgba, std::size_t pixels, int out_channels, const OutputSettings& settings,
                bool unassociate, const Canvas* overlay, std::vector<Out>& out) {
  constexpr float kMax = static_cast<float>((1u << (8 * sizeof(Out))) - 1u);
  out.resize(pixels * static_cast<std::size_t>(out_channels));
  for (std::size_t p = 0; p < pixels; ++p) {
    const float* in = &rgba[4 * p];
    float alpha = std::clamp(in[3], 0.0f, 1.0f);
    // PNG/TIFF alpha is unassociated: divide coverage back out of the colour.
    const float scale = unassociate && alpha > 0.0f ? 1.0f / alpha : 1.0f;
    Out* o = &out[p * static_cast<std::size_t>(out_channels)];
    const float unassociated[3] = {in[0] * scale, in[1] * scale, in[2] * scale};
    float display[3];
    display_encode_rgb(unassociated, settings.tone_map, settings.exposure_ev, display);
    if (overlay) {
      // Premultiplied display-referred "over"; without alpha output the frame is over black.
      const float* top = &overlay->rgba[4 * p];
      const float frame_alpha = unassociate ? alpha : 1.0f;
      const float out_alpha = top[3] + (1.0f - top[3]) * frame_alpha;
      for (int c = 0; c < 3; ++c) {
        const float premultiplied = top[c] + (1.0f - top[3]) * display[c] * frame_alpha;
        display[c] = unassociate ? (out_alpha > 0.0f ? premultiplied / out_alpha : 0.0f) : premultiplied;
      }
      if (unassociate) alpha = out_alpha;
    }
    for (int c = 0; c < 3; ++c) o[c] = static_cast<Out>(std::lround(std::clamp(display[c], 0.0f, 1.0f) * kMax));
    if (out_channels == 4) o[3] = static_cast<Out>(std::lround(alpha * kMax));
  }
}

struct ExrLayer {
  const char* aov_name;  // file name part for a separate AOV file
  const std::vector<float>* values;
  std::vector<std::string> channels;
  bool full_float;  // depth stays 32-bit even in half files: half has 11 bits of mantissa
};

// Writes `layers` interleaved into one EXR; colour_format is HALF or FLOAT.
void write_exr(const fs::path& temporary, const fs::path& target, int width, int height,
               const std::vector<ExrLayer>& layers, OIIO::TypeDesc colour_format,
               const std::vector<std::pair<std::string, std::string>>& entries, std::vector<std::uint8_t>& native) {
  int channel_count = 0;
  for (const ExrLayer& layer : layers) channel_count += static_cast<int>(layer.channels.size());
  OIIO::ImageSpec spec(width, height, channel_count, colour_format);
  spec.channelnames.clear();
  spec.channelformats.clear();
  spec.alpha_channel = -1;
  spec.z_channel = -1;
  for (const ExrLayer& layer : layers) {
    for (const std::string& name : layer.channels) {
      if (name == "A") spec.alpha_channel = static_cast<int>(spec.channelnames.size());
      if (name == "Z") spec.z_channel = static_cast<int>(spec.channelnames.size());
      spec.channelnames.push_back(name);
      spec.channelformats.push_back(layer.full_float ? OIIO::TypeDesc(OIIO::TypeDesc::FLOAT) : colour_format);
    }
  }
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  add_metadata(spec, FrameFormat::exr, entries);

  // The pixels in the file's own per-channel formats (OIIO's TypeUnknown), so that
  // OIIO does not convert them: its float-to-half conversion was a fifth of a
  // frame's write. Imath's half() rounds to nearest even, as OIIO's conversion did.
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t half_bytes = colour_format == OIIO::TypeDesc::HALF ? 2 : 4;
  std::size_t pixel_bytes = 0;
  for (const ExrLayer& layer : layers) pixel_bytes += layer.channels.size() * (layer.full_float ? 4 : half_bytes);
  native.resize(pixels * pixel_bytes);
  std::size_t offset = 0;
  for (const ExrLayer& layer : layers) {
    const std::size_t n = layer.channels.size();
    const std::vector<float>& values = *layer.values;
    std::uint8_t* out = native.data() + offset;
    if (layer.full_float || half_bytes == 4) {
      for (std::size_t p = 0; p < pixels; ++p, out += pixel_bytes) std::memcpy(out, &values[p * n], n * 4);
      offset += n * 4;
    } else {
      for (std::size_t p = 0; p < pixels; ++p, out += pixel_bytes)
        for (std::size_t c = 0; c < n; ++c) {
          const std::uint16_t bits = Imath::half(values[p * n + c]).bits();
          std::memcpy(out + 2 * c, &bits, 2);
        }
      offset += n * 2;
    }
  }
  write_image_file(temporary, target, spec, OIIO::TypeUnknown, native.data());
}

}  // namespace

// ------------------------------------------------------------ public

FrameFormat frame_format(const fs::path& file) {
  const std::string extension = lower(file.extension().string());
  if (extension == ".png") return FrameFormat::png;
  if (extension == ".jpg" || extension == ".jpeg") return FrameFormat::jpeg;
  if (extension == ".tif" || extension == ".tiff") return FrameFormat::tiff;
  if (extension == ".exr") return FrameFormat::exr;
  throw InputError(located_message(file.string(), "",
                                   "unknown image format '" + file.extension().string() +
                                       "' (use .png, .exr, .jpg, .jpeg, .tif or .tiff)"));
}

void validate_output_settings(const fs::path& file, const OutputSettings& settings) {
  const FrameFormat format = frame_format(file);
  const int bits = settings.bits;
  bool ok = bits == 0;
  const char* allowed = "";
  switch (format) {
    case FrameFormat::png:
    case FrameFormat::tiff:
      ok = ok || bits == 8 || bits == 16;
      allowed = "8 or 16";
      break;
    case FrameFormat::jpeg:
      ok = ok || bits == 8;
      allowed = "8";
      break;
    case FrameFormat::exr:
      ok = ok || bits == 16 || bits == 32;
      allowed = "16 (half) or 32 (float)";
      break;
  }
  if (!ok) {
    throw InputError(located_message(file.string(), "bits",
                                     std::string(format_name(format)) + " takes " + allowed + " bits, not " +
                                         std::to_string(bits)));
  }
  if (!std::isfinite(settings.exposure_ev)) {
    throw InputError(located_message(file.string(), "exposure", "must be a finite number of stops"));
  }
}

fs::path aov_path(const fs::path& frame_file, std::string_view aov) {
  fs::path result = frame_file;
  result.replace_extension();
  std::string suffix(1, '.');
  suffix += aov;
  suffix += ".exr";
  result += suffix;
  return result;
}

float tone_map_value(float exposed, ToneMap tone_map) {
  const float x = exposed > 0.0f ? exposed : 0.0f;  // also maps NaN to 0
  switch (tone_map) {
    case ToneMap::none: return std::min(x, 1.0f);
    case ToneMap::agx: return agx_view().curve(x);
    case ToneMap::aces: {
      // Narkowicz, "ACES Filmic Tone Mapping Curve" (2015), a rational fit of
      // the ACES RRT + sRGB ODT; applied as published, without his 0.6 pre-scale.
      // The curve tends to 2.51 / 2.43 > 1, and x * x would overflow to inf / inf.
      if (!(x < 1e6f)) return 1.0f;
      const float mapped = (x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f);
      return std::clamp(mapped, 0.0f, 1.0f);
    }
    case ToneMap::reinhard: return std::isinf(x) ? 1.0f : x / (1.0f + x);
  }
  return 0.0f;
}

std::string describe_output_settings(const OutputSettings& settings) {
  return KeyValueText()
      .add("tone_map", to_string(settings.tone_map))
      .add("exposure", format_double(settings.exposure_ev))
      .add("bits", std::to_string(settings.bits))
      .add("alpha", settings.write_alpha ? "on" : "off")
      .str();
}

float display_encode(float linear, ToneMap tone_map, double exposure_ev) {
  const auto exposed = static_cast<float>(static_cast<double>(linear) * std::exp2(exposure_ev));
  return srgb_oetf(tone_map_value(exposed, tone_map));
}

void display_encode_rgb(const float linear[3], ToneMap tone_map, double exposure_ev, float display[3]) {
  if (tone_map != ToneMap::agx) {
    for (int c = 0; c < 3; ++c) display[c] = display_encode(linear[c], tone_map, exposure_ev);
    return;
  }
  const float gain = static_cast<float>(std::exp2(exposure_ev));
  const float exposed[3] = {linear[0] * gain, linear[1] * gain, linear[2] * gain};
  agx_view().apply(exposed, display);
  for (int c = 0; c < 3; ++c) display[c] = srgb_oetf(display[c]);
}

WriteReport write_frame(const fs::path& file, const FrameBuffer& buffer, const OutputSettings& settings,
                        const FrameMetadata& metadata) {
  return FrameWriter().write(file, buffer, settings, metadata, nullptr);
}

WriteReport write_frame(const fs::path& file, const FrameBuffer& buffer, const OutputSettings& settings,
                        const FrameMetadata& metadata, const Canvas* overlay) {
  return FrameWriter().write(file, buffer, settings, metadata, overlay);
}

struct FrameWriter::Scratch {
  std::optional<DisplayQuantizer8> quantizer;  // for tone_map and exposure_ev
  ToneMap tone_map = ToneMap::none;
  double exposure_ev = 0.0;
  std::vector<float> rgba, depth, normal, albedo, variance, colour;
  std::vector<float> diffuse, specular, diffuse_half, specular_half;
  std::vector<std::uint8_t> bytes;    // 8-bit pixels, or an EXR's pixels in its own formats
  std::vector<std::uint16_t> words;   // 16-bit pixels

  // The agx view runs before the quantiser, which then only encodes sRGB.
  const DisplayQuantizer8& quantizer_for(const OutputSettings& settings) {
    const bool agx = settings.tone_map == ToneMap::agx;
    const ToneMap wanted_tone_map = agx ? ToneMap::none : settings.tone_map;
    const double wanted_exposure = agx ? 0.0 : settings.exposure_ev;
    if (!quantizer || tone_map != wanted_tone_map || exposure_ev != wanted_exposure) {
      quantizer.emplace(wanted_tone_map, wanted_exposure);
      tone_map = wanted_tone_map;
      exposure_ev = wanted_exposure;
    }
    return *quantizer;
  }
};

FrameWriter::FrameWriter() : scratch_(std::make_unique<Scratch>()) {}
FrameWriter::~FrameWriter() = default;
FrameWriter::FrameWriter(FrameWriter&&) noexcept = default;
FrameWriter& FrameWriter::operator=(FrameWriter&&) noexcept = default;

namespace {

// `values` with non-finite entries zeroed, in `scratch` (reused across frames); counts them into `count`.
const std::vector<float>& sanitised(const std::vector<float>& values, std::vector<float>& scratch,
                                    bool allow_positive_infinity, std::size_t& count) {
  scratch.assign(values.begin(), values.end());
  count += sanitise(scratch, allow_positive_infinity);
  return scratch;
}

}  // namespace

WriteReport FrameWriter::write(const fs::path& file, const FrameBuffer& buffer, const OutputSettings& settings,
                               const FrameMetadata& metadata, const Canvas* overlay) {
  validate_output_settings(file, settings);
  const FrameFormat format = frame_format(file);
  if (buffer.width <= 0 || buffer.height <= 0) {
    throw InternalError("write_frame: empty frame " + std::to_string(buffer.width) + "x" +
                        std::to_string(buffer.height));
  }
  const std::size_t pixels = static_cast<std::size_t>(buffer.width) * static_cast<std::size_t>(buffer.height);
  check_size(buffer.rgba, pixels, 4, "rgba", false);
  check_size(buffer.depth, pixels, 1, "depth", true);
  check_size(buffer.normal, pixels, 3, "normal", true);
  check_size(buffer.albedo, pixels, 3, "albedo", true);
  check_size(buffer.samples, pixels, 1, "samples", true);
  check_size(buffer.variance, pixels, 1, "variance", true);
  check_size(buffer.diffuse, pixels, 3, "diffuse", true);
  check_size(buffer.specular, pixels, 3, "specular", true);
  check_size(buffer.diffuse_half, pixels, 3, "diffuse_half", true);
  check_size(buffer.specular_half, pixels, 3, "specular_half", true);
  if (overlay && (overlay->width != buffer.width || overlay->height != buffer.height))
    throw InternalError("write_frame: overlay is " + std::to_string(overlay->width) + "x" + std::to_string(overlay->height) +
                        ", frame is " + std::to_string(buffer.width) + "x" + std::to_string(buffer.height));

  Scratch& scratch = *scratch_;
  WriteReport report;
  const int bits = settings.bits != 0 ? settings.bits : (format == FrameFormat::exr ? 16 : 8);
  // 8-bit colour without an overlay is quantised straight from the frame (encode_ldr8); the rest from a sanitised copy.
  const bool direct_8bit = format != FrameFormat::exr && bits == 8 && !overlay;
  const std::vector<float>& rgba =
      direct_8bit ? buffer.rgba : sanitised(buffer.rgba, scratch.rgba, false, report.nonfinite_values);
  const std::vector<float>& depth = sanitised(buffer.depth, scratch.depth, true, report.nonfinite_aov_values);
  const std::vector<float>& normal = sanitised(buffer.normal, scratch.normal, false, report.nonfinite_aov_values);
  const std::vector<float>& albedo = sanitised(buffer.albedo, scratch.albedo, false, report.nonfinite_aov_values);
  const std::vector<float>& variance = sanitised(buffer.variance, scratch.variance, false, report.nonfinite_aov_values);
  const std::vector<float>& diffuse = sanitised(buffer.diffuse, scratch.diffuse, false, report.nonfinite_aov_values);
  const std::vector<float>& specular = sanitised(buffer.specular, scratch.specular, false, report.nonfinite_aov_values);
  const std::vector<float>& diffuse_half =
      sanitised(buffer.diffuse_half, scratch.diffuse_half, false, report.nonfinite_aov_values);
  const std::vector<float>& specular_half =
      sanitised(buffer.specular_half, scratch.specular_half, false, report.nonfinite_aov_values);

  const auto entries = metadata_entries(metadata, transform_summary(format, settings, bits));

  create_parent_folders(file);
  AtomicFiles pending;

  const std::vector<ExrLayer> aovs = [&] {
    std::vector<ExrLayer> layers;
    if (!depth.empty()) layers.push_back({"depth", &depth, {"Z"}, true});
    if (!normal.empty()) layers.push_back({"normal", &normal, {"N.X", "N.Y", "N.Z"}, false});
    if (!albedo.empty()) layers.push_back({"albedo", &albedo, {"albedo.R", "albedo.G", "albedo.B"}, false});
    if (!buffer.samples.empty()) layers.push_back({"samples", &buffer.samples, {"samples"}, true});
    if (!variance.empty()) layers.push_back({"variance", &variance, {"variance"}, true});
    // Full float: the denoiser recombines them, and 2 x full - half needs the precision.
    if (!diffuse.empty()) layers.push_back({"diffuse", &diffuse, {"diffuse.R", "diffuse.G", "diffuse.B"}, true});
    if (!specular.empty()) layers.push_back({"specular", &specular, {"specular.R", "specular.G", "specular.B"}, true});
    if (!diffuse_half.empty())
      layers.push_back({"diffuse_half", &diffuse_half, {"diffuse_half.R", "diffuse_half.G", "diffuse_half.B"}, true});
    if (!specular_half.empty())
      layers.push_back({"specular_half", &specular_half, {"specular_half.R", "specular_half.G", "specular_half.B"}, true});
    return layers;
  }();

  if (format == FrameFormat::exr) {
    const OIIO::TypeDesc colour_format = bits == 32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
    const auto gain = static_cast<float>(std::exp2(settings.exposure_ev));
    std::vector<float>& colour = scratch.colour;
    colour.clear();
    colour.reserve(pixels * (settings.write_alpha ? 4 : 3));
    for (std::size_t p = 0; p < pixels; ++p) {
      const float* top = overlay ? &overlay->rgba[4 * p] : nullptr;
      const float keep = top ? 1.0f - top[3] : 1.0f;
      for (int c = 0; c < 3; ++c) {
        // Overlay colour is premultiplied display-referred: unassociate, linearise, re-associate.
        const float over = top && top[3] > 0.0f ? srgb_eotf(top[c] / top[3]) * top[3] : 0.0f;
        colour.push_back(over + keep * rgba[4 * p + static_cast<std::size_t>(c)] * gain);
      }
      if (settings.write_alpha) colour.push_back((top ? top[3] : 0.0f) + keep * rgba[4 * p + 3]);
    }
    std::vector<ExrLayer> layers;
    layers.push_back({"", &colour,
                      settings.write_alpha ? std::vector<std::string>{"R", "G", "B", "A"}
                                           : std::vector<std::string>{"R", "G", "B"},
                      false});
    layers.insert(layers.end(), aovs.begin(), aovs.end());
    write_exr(pending.add(file), file, buffer.width, buffer.height, layers, colour_format, entries, scratch.bytes);
    pending.commit();
    report.files.push_back(file);
    return report;
  }

  // png / jpg / tif: AOVs go to their own EXR files, written (and renamed) first.
  for (const ExrLayer& layer : aovs) {
    const fs::path target = aov_path(file, layer.aov_name);
    write_exr(pending.add(target), target, buffer.width, buffer.height, {layer}, OIIO::TypeDesc::HALF, entries,
              scratch.bytes);
    report.files.push_back(target);
  }

  const bool alpha = settings.write_alpha && format != FrameFormat::jpeg;
  const int channels = alpha ? 4 : 3;
  const OIIO::TypeDesc pixel_type = bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(buffer.width, buffer.height, channels, pixel_type);
  spec.alpha_channel = alpha ? 3 : -1;
  spec.attribute("oiio:ColorSpace", "sRGB");
  if (alpha) spec.attribute("oiio:UnassociatedAlpha", 1);  // already divided; OIIO must not divide again
  if (format == FrameFormat::jpeg) spec.attribute("Compression", "jpeg:95");
  if (format == FrameFormat::tiff) spec.attribute("compression", "zip");
  // zlib level 1 (Blender's default PNG compression is 15%, about the same):
  // frames come out about 6% larger than at zlib's default 6, several times faster.
  if (format == FrameFormat::png) spec.attribute("png:compressionLevel", 1);
  // PNG_FILTER_NONE: libpng's adaptive choice among its five row filters was
  // more than half of a frame's encode at zlib level 1.
  if (format == FrameFormat::png && settings.fast_encode) spec.attribute("png:filter", 0x08);
  add_metadata(spec, format, entries);

  const fs::path temporary = pending.add(file);
  if (bits == 16) {
    encode_ldr<std::uint16_t>(rgba, pixels, channels, settings, alpha, overlay, scratch.words);
    write_image_file(temporary, file, spec, pixel_type, scratch.words.data());
  } else {
    if (direct_8bit)
      report.nonfinite_values = encode_ldr8(
          rgba, pixels, channels, scratch.quantizer_for(settings),
          settings.tone_map == ToneMap::agx ? &agx_view() : nullptr,
          static_cast<float>(std::exp2(settings.exposure_ev)), alpha, scratch.bytes);
    else
      encode_ldr<std::uint8_t>(rgba, pixels, channels, settings, alpha, overlay, scratch.bytes);
    write_image_file(temporary, file, spec, pixel_type, scratch.bytes.data());
  }
  pending.commit();
  report.files.push_back(file);
  return report;
}


}  // namespace camanim
