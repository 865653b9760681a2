#include "camanim/path/path_file.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/json_fields.hpp"
#include "camanim/base/name_table.hpp"
#include "camanim/base/text.hpp"
#include "camanim/camera/look_at.hpp"
#include "camanim/path/path_lens.hpp"

namespace camanim {

namespace {

// Up vectors closer than this to the line of sight leave the roll undefined.
constexpr double kParallelUpDegrees = 1e-3;
constexpr double kUnitTolerance = 1e-6;

std::string names_of(const auto& table) {
  std::string names;
  for (const auto& info : table) names += (names.empty() ? "" : ", ") + std::string(info.name);
  return names;
}

template <class Table, class Parse>
auto parse_choice(const JsonObject& reader, std::string_view field, const Table& table, Parse parse) {
  const std::string name = reader.string(field);
  const auto value = parse(name);
  if (!value) reader.fail(field, "unknown value '" + name + "' (expected one of: " + names_of(table) + ")");
  return *value;
}

TimingOptions parse_timing(const Json& top, const std::string& source) {
  const Json& value = top.at("timing");
  TimingOptions timing;
  const auto mode_from_string = [&](const std::string& name, const std::string& item) {
    const auto mode = parse_timing_mode(name);
    if (!mode)
      throw InputError(located_message(source, item, "unknown value '" + name +
                                                         "' (expected one of: " + names_of(kTimingModes) + ")"));
    return *mode;
  };
  if (value.is_string()) {
    timing.mode = mode_from_string(value.get<std::string>(), "timing");
    return timing;
  }
  const JsonObject reader(value, source, "timing", {"mode", "ease_in", "ease_out"});
  if (!reader.has("mode")) reader.fail("mode", "missing (keys or constant-speed)");
  timing.mode = mode_from_string(reader.string("mode"), "timing.mode");
  timing.ease_in = reader.number_or("ease_in", 0.0, -kMaxPathTime, kMaxPathTime);
  timing.ease_out = reader.number_or("ease_out", 0.0, -kMaxPathTime, kMaxPathTime);
  if (timing.ease_in < 0.0) reader.fail("ease_in", "must be >= 0 seconds");
  if (timing.ease_out < 0.0) reader.fail("ease_out", "must be >= 0 seconds");
  return timing;
}

// A 3-vector whose components all lie within kMaxPathCoordinate.
glm::dvec3 bounded_vec3(const JsonObject& reader, std::string_view field) {
  const glm::dvec3 v = reader.vec3(field);
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(v[i]) <= kMaxPathCoordinate))
      reader.fail(field, "element " + std::to_string(i) + " is " + format_double(v[i]) + ", beyond the " +
                             format_double(kMaxPathCoordinate) + " accepted");
  return v;
}

double bounded_time(const JsonObject& reader, std::string_view field) {
  const double t = reader.number(field);
  if (!(std::abs(t) <= kMaxPathTime))
    reader.fail(field, format_double(t) + " s is beyond the " + format_double(kMaxPathTime) + " s accepted");
  return t;
}

Quat parse_rotation(const JsonObject& reader, std::vector<std::string>& warnings,
                    const std::string& source, const std::string& item) {
  const auto xyzw = reader.numbers<4>("rotation");
  const Quat q = quat_from_xyzw(xyzw[0], xyzw[1], xyzw[2], xyzw[3]);
  const double norm = std::sqrt(glm::dot(q, q));
  if (!(norm > 1e-12)) reader.fail("rotation", "zero quaternion is not a rotation");
  if (std::abs(norm - 1.0) > kUnitTolerance)
    warnings.push_back(located_message(source, item + ".rotation",
                                       "quaternion has length " + format_double(norm) + "; normalised"));
  return q / norm;
}

PathKeyframe parse_keyframe(const Json& value, std::size_t index, const CameraPath& path,
                            std::vector<std::string>& warnings) {
  const std::string item = "keyframes[" + std::to_string(index) + "]";
  const JsonObject reader(value, path.source, item,
                          {"time", "position", "rotation", "look_at", "up", "roll", "vfov", "name", "focus_distance",
                           "aperture_radius", "f_stop"});
  PathKeyframe keyframe;
  if (!reader.has("time")) reader.fail("time", "missing");
  if (!reader.has("position")) reader.fail("position", "missing");
  keyframe.key.time = bounded_time(reader, "time");
  keyframe.key.position = bounded_vec3(reader, "position");
  if (reader.has("name")) keyframe.name = reader.string("name");

  const bool has_rotation = reader.has("rotation");
  const bool has_look_at = reader.has("look_at");
  if (has_rotation && has_look_at) reader.fail("", "give either rotation or look_at, not both");
  if (!has_rotation && !has_look_at) reader.fail("", "needs an orientation: rotation [x, y, z, w] or look_at [x, y, z]");
  if (has_rotation) {
    if (reader.has("up")) reader.fail("up", "only used with look_at");
    if (reader.has("roll")) reader.fail("roll", "only used with look_at");
    keyframe.key.rotation = parse_rotation(reader, warnings, path.source, item);
  } else {
    const glm::dvec3 target = bounded_vec3(reader, "look_at");
    if (reader.has("up")) keyframe.up = bounded_vec3(reader, "up");
    keyframe.roll_degrees = reader.number_or("roll", 0.0, -1e6, 1e6);
    if (target == keyframe.key.position) reader.fail("look_at", "equals the position, so there is no view direction");
    const double distance = glm::length(target - keyframe.key.position);
    if (!(distance > kMinLookAtDistance * std::max(1.0, glm::length(keyframe.key.position))))
      reader.fail("look_at", "is only " + format_double(distance) +
                                 " m from the position, too close to give a view direction");
    if (!(glm::length(keyframe.up) > 0.0)) reader.fail("up", "must not be the zero vector");
    const auto parallel = [&] {
      const double angle = up_view_angle_degrees(keyframe.key.position, target, keyframe.up);
      return angle < kParallelUpDegrees || angle > 180.0 - kParallelUpDegrees;
    };
    // Looking straight down or up without an `up`: the image's top points along
    // -Z (down) or +Z (up), the way a top view is usually shown.
    if (!reader.has("up") && parallel()) keyframe.up = {0.0, 0.0, target.y < keyframe.key.position.y ? -1.0 : 1.0};
    if (parallel()) reader.fail("up", "is parallel to the view direction, so the roll is undefined");
    keyframe.look_at = target;
    keyframe.key.rotation = look_at_rotation(keyframe.key.position, target, keyframe.up, keyframe.roll_degrees);
  }

  parse_key_lens(reader, keyframe);
  keyframe.vfov_given = reader.has("vfov");
  keyframe.key.vfov_degrees = keyframe.vfov_given ? reader.number("vfov") : path.default_vfov;
  if (keyframe.vfov_given && !(keyframe.key.vfov_degrees > 0.0 && keyframe.key.vfov_degrees < 180.0))
    reader.fail("vfov", "must be in (0, 180) degrees, got " + format_double(keyframe.key.vfov_degrees));
  return keyframe;
}

// [x, y, z, w] read from a quaternion written w-first.
Quat from_w_first(const Quat& q) { return quat_from_xyzw(q.y, q.z, q.w, q.x); }

// A rotation written [w, x, y, z] (the order of many math libraries) reads as a
// wild turn: warn when the reordered key is much closer to its neighbours, or,
// alone, when it is the half turn [1, 0, 0, 0] that the identity becomes.
void warn_w_first_rotations(CameraPath& path) {
  const std::size_t n = path.keyframes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const PathKeyframe& keyframe = path.keyframes[i];
    if (keyframe.look_at) continue;
    const Quat q = keyframe.key.rotation;
    const Quat reordered = from_w_first(q);
    double as_written = 0.0, as_w_first = 0.0;
    for (const std::size_t j : {i - 1, i + 1}) {
      if (j >= n) continue;  // i - 1 wraps for i == 0
      as_written += angle_between(q, path.keyframes[j].key.rotation);
      as_w_first += angle_between(reordered, path.keyframes[j].key.rotation);
    }
    const bool lone_half_turn = n == 1 && std::abs(q.x) > 1.0 - 1e-9;
    const bool closer_reordered = as_written > glm::radians(90.0) && as_w_first < 0.25 * as_written;
    if (!lone_half_turn && !closer_reordered) continue;
    path.warnings.push_back(located_message(
        path.source, "keyframes[" + std::to_string(i) + "].rotation",
        "looks written [w, x, y, z]; camanim reads [x, y, z, w] as glTF does (the identity is [0, 0, 0, 1]), so "
        "this key turns the camera " + format_double(std::round(glm::degrees(angle_between(q, quat_from_xyzw(0, 0, 0, 1))))) +
            " degrees"));
  }
}

void check_times(const CameraPath& path) {
  for (std::size_t i = 1; i < path.keyframes.size(); ++i) {
    const double previous = path.keyframes[i - 1].key.time;
    const double time = path.keyframes[i].key.time;
    if (!(time > previous))
      throw InputError(located_message(
          path.source, "keyframes[" + std::to_string(i) + "].time",
          "times must increase strictly: " + format_double(time) + " is not after keyframes[" +
              std::to_string(i - 1) + "].time " + format_double(previous)));
  }
}

void check_shot(const CameraPath& path) {
  const CameraTrack track(track_keys(path), path.track);
  const double duration = track.end_time() - track.begin_time();
  if (path.timing.ease_in + path.timing.ease_out > duration)
    throw InputError(located_message(path.source, "timing",
                                     "ease_in + ease_out (" + format_double(path.timing.ease_in + path.timing.ease_out) +
                                         " s) is longer than the shot (" + format_double(duration) + " s)"));
  if (!(duration * path.fps <= static_cast<double>(kMaxShotFrames)))
    throw InputError(located_message(path.source, "keyframes",
                                     "the shot lasts " + format_double(duration) + " s, which at " +
                                         format_double(path.fps) + " fps is more than the " +
                                         std::to_string(kMaxShotFrames) + " frames accepted"));
  if (path.timing.mode == TimingMode::constant_speed && path.keyframes.size() > 1 && !(ArcLengthTable(track.position_segments()).total_length() > 0.0))
    throw InputError(located_message(path.source, "timing",
                                     "constant-speed needs a path of non-zero length (all positions are equal)"));
}

}  // namespace

CameraPath parse_path_text(std::string_view json_text, const std::string& source) {
  // A scene given where the path goes (SCENE and PATH swapped) deserves a plain answer.
  if (json_text.starts_with("glTF"))
    throw InputError(located_message(source, "", "is a glTF binary scene, not a path file (the scene comes first: SCENE PATH)"));
  const Json top = parse_json_text(json_text, source);
  if (top.is_object() && top.contains("asset") && !top.contains("keyframes"))
    throw InputError(located_message(source, "", "is a glTF scene, not a path file (the scene comes first: SCENE PATH)"));

  CameraPath path;
  path.source = source;
  const JsonObject reader(top, source, "",
                          {"$schema", "description", "fps", "resolution", "ends", "timing", "vfov", "period",
                             "rotation_tangents", "aperture_radius", "focus_distance", "f_stop", "focus", "track",
                             "keyframes"});
  path.fps = reader.number_or("fps", path.fps);
  if (!(path.fps > 0.0 && path.fps <= kMaxFps))
    reader.fail("fps", "must be in (0, " + format_double(kMaxFps) + "], got " + format_double(path.fps));
  if (reader.has("resolution")) {
    const auto [width, height] = reader.image_size("resolution", 65536);
    path.width = width;
    path.height = height;
  }
  if (reader.has("ends")) path.track.ends = parse_choice(reader, "ends", kEndConditions, parse_end_condition);
  if (reader.has("rotation_tangents")) {
    path.track.rotation_tangents = parse_choice(reader, "rotation_tangents", kRotationTangents, parse_rotation_tangents);
    if (const std::string name = reader.string("rotation_tangents"); parse_deprecated_rotation_tangents(name))
      path.warnings.push_back(located_message(source, "rotation_tangents", "'" + name + "' was renamed to '" +
                                                                               std::string(to_string(path.track.rotation_tangents)) +
                                                                               "'; the old name still works"));
  }
  if (reader.has("timing")) path.timing = parse_timing(top, source);
  path.default_vfov = reader.number_or("vfov", path.default_vfov);
  if (!(path.default_vfov > 0.0 && path.default_vfov < 180.0))
    reader.fail("vfov", "must be in (0, 180) degrees, got " + format_double(path.default_vfov));
  parse_path_lens(reader, path);

  if (!reader.has("keyframes")) reader.fail("keyframes", "missing");
  const Json& keys = reader.at("keyframes");
  if (!keys.is_array()) reader.fail("keyframes", std::string("expected an array, got ") + json_type_name(keys));
  for (std::size_t i = 0; i < keys.size(); ++i)
    path.keyframes.push_back(parse_keyframe(keys[i], i, path, path.warnings));
  // One key is a still (one frame) with the default ends; the others shape a curve.
  const bool still = path.keyframes.size() == 1 && (path.track.ends == EndCondition::clamp ||
                                                     path.track.ends == EndCondition::reflect);
  const int needed = min_key_count(path.track.ends);
  if (!still && static_cast<int>(path.keyframes.size()) < needed)
    reader.fail("keyframes", "ends '" + std::string(to_string(path.track.ends)) + "' needs at least " +
                                 std::to_string(needed) + " keyframes, got " + std::to_string(path.keyframes.size()));
  check_times(path);
  check_lens(reader, path);
  warn_w_first_rotations(path);
  if (reader.has("track")) {
    const std::string track = reader.string("track");
    if (track == "spline") {
      path.look_at_track = LookAtTrack::spline;
    } else if (track != "exact" && track != "auto") {
      reader.fail("track", "unknown value '" + track + "' (expected auto, exact or spline)");
    } else if (track == "exact") {
      path.look_at_track = LookAtTrack::exact;
      for (std::size_t i = 0; i < path.keyframes.size(); ++i)
        if (!path.keyframes[i].look_at)
          reader.fail("track", "'exact' aims at look_at targets, but keyframes[" + std::to_string(i) + "] has a rotation");
    }
  }

  const bool loop = path.track.ends == EndCondition::loop;
  if (loop) {
    if (!reader.has("period")) reader.fail("period", "missing: ends 'loop' needs the loop's duration in seconds");
    path.track.period = bounded_time(reader, "period");
    const double span = path.keyframes.back().key.time - path.keyframes.front().key.time;
    if (!(path.track.period > span))
      reader.fail("period", "must be longer than the keyframes' time span (" + format_double(span) + " s), got " +
                                format_double(path.track.period));
  } else if (reader.has("period")) {
    reader.fail("period", "only used with ends 'loop'");
  }
  check_shot(path);
  return path;
}

std::string_view to_string(FocusMode mode) { return name_in(kFocusModes, mode); }

std::optional<FocusMode> parse_focus_mode(std::string_view name) { return value_in(kFocusModes, name); }

CameraPath load_path_file(const std::filesystem::path& file) {
  return parse_path_text(read_input_file(file, "path file"), file.string());
}

std::vector<CameraKey> track_keys(const CameraPath& path) {
  std::vector<CameraKey> keys;
  keys.reserve(path.keyframes.size());
  for (const PathKeyframe& keyframe : path.keyframes) keys.push_back(keyframe.key);
  if (keys.size() == 1) {
    // A still: the track needs two keys, so the key is held for a moment far
    // shorter than a frame (Shot gives a one-key path exactly one frame).
    CameraKey held = keys.front();
    held.time += std::max(kStillHoldSeconds, std::abs(held.time) * 1e-15);
    keys.push_back(held);
  }
  return keys;
}

}  // namespace camanim
