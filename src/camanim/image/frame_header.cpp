#include "camanim/image/frame_header.hpp"

#include <filesystem>
#include <memory>
#include <system_error>

#include "camanim/base/text.hpp"

namespace camanim {
namespace fs = std::filesystem;

namespace {

std::string format_vector(const double* values, std::size_t count) {
  std::string text = "[";
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) text += ", ";
    text += format_double(values[i]);
  }
  return text + "]";
}

}  // namespace

std::string transform_summary(FrameFormat format, const OutputSettings& settings, int bits) {
  std::string text = "exposure_ev=" + format_double(settings.exposure_ev);
  if (format == FrameFormat::exr) return text + " linear bits=" + std::to_string(bits);
  return text + " tone_map=" + std::string(to_string(settings.tone_map)) + " oetf=srgb bits=" +
         std::to_string(bits);
}

HeaderEntries metadata_entries(const FrameMetadata& metadata, std::string transform) {
  return {
      {"camanim:frame", std::to_string(metadata.frame)},
      {"camanim:time", format_double(metadata.time)},
      {"camanim:fps", format_double(metadata.fps)},
      {"camanim:position", format_vector(metadata.position.data(), 3)},
      {"camanim:rotation", format_vector(metadata.rotation_xyzw.data(), 4)},
      {"camanim:vfov", format_double(metadata.vfov_degrees)},
      {"camanim:fingerprint", metadata.fingerprint},
      {"camanim:settings", metadata.settings},
      {"camanim:transform", std::move(transform)},
      {"camanim:version", CAMANIM_VERSION},
  };
}

namespace {

// TIFF and JPEG drop unknown attributes, so there the entries go into
// ImageDescription as "key=value" lines, with '\' and newlines escaped.
std::string encode_description(const HeaderEntries& entries) {
  std::string text;
  for (const auto& [key, value] : entries) {
    text += key + "=";
    for (const char c : value) {
      if (c == '\\') text += "\\\\";
      else if (c == '\n') text += "\\n";
      else text += c;
    }
    text += '\n';
  }
  return text;
}

void decode_description(std::string_view text, std::map<std::string, std::string>& out) {
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    const std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view{} : text.substr(newline + 1);
    const std::size_t equals = line.find('=');
    if (equals == std::string_view::npos || line.substr(0, 8) != "camanim:") continue;
    std::string value;
    for (std::size_t i = equals + 1; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size()) {
        ++i;
        value += line[i] == 'n' ? '\n' : line[i];
      } else {
        value += line[i];
      }
    }
    out.emplace(std::string(line.substr(0, equals)), std::move(value));
  }
}

}  // namespace

void add_metadata(OIIO::ImageSpec& spec, FrameFormat format, const HeaderEntries& entries) {
  spec.attribute("Software", "camanim " CAMANIM_VERSION);
  if (format == FrameFormat::png || format == FrameFormat::exr) {
    // PNG keeps string attributes as tEXt chunks, EXR as string attributes.
    for (const auto& [key, value] : entries) spec.attribute(key, value);
  } else {
    spec.attribute("ImageDescription", encode_description(entries));
  }
}

std::map<std::string, std::string> read_frame_metadata(const fs::path& file) {
  std::map<std::string, std::string> result;
  std::error_code error;
  if (!fs::is_regular_file(file, error)) return result;
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(file.string());
  if (!in) {
    OIIO::geterror();  // clear OIIO's per-thread message
    return result;
  }
  const OIIO::ImageSpec& spec = in->spec();
  for (const OIIO::ParamValue& param : spec.extra_attribs) {
    const std::string name = param.name().string();
    if (param.type() != OIIO::TypeDesc::STRING) continue;
    if (name.rfind("camanim:", 0) == 0 || name == "Software") result.emplace(name, param.get_string());
  }
  const std::string description = spec.get_string_attribute("ImageDescription");
  decode_description(description, result);
  in->close();
  return result;
}

std::optional<std::string> read_frame_fingerprint(const fs::path& file) {
  const auto metadata = read_frame_metadata(file);
  const auto found = metadata.find("camanim:fingerprint");
  if (found == metadata.end() || found->second.empty()) return std::nullopt;
  return found->second;
}

}  // namespace camanim
