#include "camanim/path/path_lens.hpp"

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/path/path_file.hpp"

namespace camanim {

namespace {

// An optional length in metres, at least `low` when given.
std::optional<double> optional_length(const JsonObject& reader, std::string_view field, double low, const char* rule) {
  if (!reader.has(field)) return std::nullopt;
  const double value = reader.number(field);
  if (!(value >= low && value <= kMaxPathCoordinate))
    reader.fail(field, std::string("must be ") + rule + ", got " + format_double(value));
  return value;
}

std::optional<double> optional_f_stop(const JsonObject& reader) {
  if (!reader.has("f_stop")) return std::nullopt;
  const double value = reader.number("f_stop");
  if (!(value >= kMinFStop && value <= kMaxFStop))
    reader.fail("f_stop", "must be in [" + format_double(kMinFStop) + ", " + format_double(kMaxFStop) + "], got " +
                              format_double(value));
  return value;
}

std::string key_item(std::size_t index, std::string_view field) {
  return "keyframes[" + std::to_string(index) + "]." + std::string(field);
}

}  // namespace

void parse_path_lens(const JsonObject& reader, CameraPath& path) {
  path.aperture_radius = reader.number_or("aperture_radius", 0.0, -kMaxPathCoordinate, kMaxPathCoordinate);
  if (path.aperture_radius < 0.0) reader.fail("aperture_radius", "must be >= 0 metres");
  path.focus_distance = reader.number_or("focus_distance", 0.0, -kMaxPathCoordinate, kMaxPathCoordinate);
  if (path.focus_distance < 0.0) reader.fail("focus_distance", "must be > 0 metres");
  if (path.focus_distance > 0.0 && path.focus_distance < kMinFocusDistance)
    reader.fail("focus_distance", "must be at least " + format_double(kMinFocusDistance) + " metres, got " +
                                      format_double(path.focus_distance));
  path.f_stop = optional_f_stop(reader).value_or(0.0);
  if (reader.has("focus")) {
    const std::string focus = reader.string("focus");
    const auto mode = parse_focus_mode(focus);
    if (!mode) reader.fail("focus", "unknown value '" + focus + "' (expected distance, look_at or auto)");
    path.focus = *mode;
  }
}

void parse_key_lens(const JsonObject& reader, PathKeyframe& keyframe) {
  keyframe.focus_distance = optional_length(reader, "focus_distance", kMinFocusDistance, "at least 1e-06 metres");
  keyframe.aperture_radius = optional_length(reader, "aperture_radius", 0.0, ">= 0 metres");
  keyframe.f_stop = optional_f_stop(reader);
}

void check_lens(const JsonObject& reader, const CameraPath& path) {
  std::string radius_item = reader.has("aperture_radius") ? "aperture_radius" : "";
  std::string f_stop_item = path.f_stop > 0.0 ? "f_stop" : "";
  bool focus = path.focus_distance > 0.0;
  bool open = path.aperture_radius > 0.0 || path.f_stop > 0.0;
  for (std::size_t i = 0; i < path.keyframes.size(); ++i) {
    const PathKeyframe& key = path.keyframes[i];
    if (key.aperture_radius && radius_item.empty()) radius_item = key_item(i, "aperture_radius");
    if (key.f_stop && f_stop_item.empty()) f_stop_item = key_item(i, "f_stop");
    focus = focus || key.focus_distance.has_value();
    open = open || key.aperture_radius.value_or(0.0) > 0.0 || key.f_stop.has_value();
    if (key.focus_distance && path.focus == FocusMode::look_at)
      throw InputError(located_message(path.source, key_item(i, "focus_distance"),
                                       "not used with focus 'look_at' (the focus follows the look_at target)"));
    if (path.focus == FocusMode::look_at && !key.look_at)
      throw InputError(located_message(path.source, "keyframes[" + std::to_string(i) + "]",
                                       "needs look_at: focus 'look_at' focuses on every key's look_at target"));
  }
  if (!radius_item.empty() && !f_stop_item.empty())
    throw InputError(located_message(path.source, f_stop_item,
                                     "give the aperture as aperture_radius or as f_stop, not both (" + radius_item +
                                         " is set)"));
  if (open && path.focus == FocusMode::distance && !focus)
    reader.fail("focus_distance", "must be > 0 metres when the aperture is open (or set focus to look_at or auto)");
}

}  // namespace camanim
