// Camera path files (paths/*.json, format in docs/path-format.md): reading and
// validating them, and turning the keyframes into a CameraTrack's keys.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/anim/camera_track.hpp"
#include "camanim/anim/timing.hpp"

namespace camanim {

// Limits on what a path may describe, so every number stays far from where
// doubles (and the renderer's floats) lose meaning: positions, targets and
// times beyond 1e15 are an error, not an abort deep inside the renderer.
inline constexpr double kMaxPathCoordinate = 1e15;  // metres, any component
inline constexpr double kMaxPathTime = 1e15;        // seconds, |time| and period
inline constexpr double kMaxFps = 1000.0;
// Frames in one shot (frame numbers are ints; 11.5 hours at 24 fps).
inline constexpr int kMaxShotFrames = 1'000'000;
// A look_at target must be at least this far from the position, relative to
// the position's magnitude (and at least this many metres), to give a direction.
inline constexpr double kMinLookAtDistance = 1e-9;
// Thin-lens focus distances below this (metres) are not a lens.
inline constexpr double kMinFocusDistance = 1e-6;

// f-stops accepted, and the sensor an f-stop's focal length refers to: the
// height of a full-frame 36 x 24 mm sensor, so focal = 12 mm / tan(vfov / 2)
// and the aperture radius = focal / (2 f_stop).
inline constexpr double kMinFStop = 0.5;
inline constexpr double kMaxFStop = 1024.0;
inline constexpr double kSensorHeightMetres = 0.024;

// Where a thin lens focuses: the focus_distance values, the look_at target's
// depth at every instant, or the depth at the image centre found by one ray per frame.
enum class FocusMode { distance, look_at, auto_depth };

struct FocusModeInfo {
  FocusMode value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<FocusModeInfo, 3> kFocusModes{{
    {FocusMode::distance, "distance", "focus_distance, per key or for the whole path (the default)"},
    {FocusMode::look_at, "look_at", "the depth of the look_at target, interpolated between the keys' targets"},
    {FocusMode::auto_depth, "auto", "the depth of the surface at the image centre, one ray per frame"},
}};

std::string_view to_string(FocusMode mode);
std::optional<FocusMode> parse_focus_mode(std::string_view name);

// One keyframe as written, with how its orientation was given (for lint and previews).
struct PathKeyframe {
  CameraKey key;                      // resolved: rotation from look_at when given
  std::optional<glm::dvec3> look_at;  // target, when the key uses look_at
  glm::dvec3 up{0.0, 1.0, 0.0};
  double roll_degrees = 0.0;
  bool vfov_given = false;
  std::string name;
  // The lens at this key, each on its own spline through the keys that give it.
  std::optional<double> focus_distance;   // metres along the view axis
  std::optional<double> aperture_radius;  // metres
  std::optional<double> f_stop;           // aperture from the key's focal length (kSensorHeightMetres)
};

// How look-at keys turn the camera between keys: along the quaternion spline
// through the key rotations, or aimed every frame at a target interpolated
// along its own spline through the keys' targets (sequence/aim_track.hpp);
// `automatic` aims exactly when every key looks at the same point (an orbit).
enum class LookAtTrack { automatic, spline, exact };

struct CameraPath {
  std::string source;  // file name used in messages
  double fps = 24.0;
  int width = 1280;
  int height = 720;
  double default_vfov = 45.0;
  TrackOptions track;
  TimingOptions timing;
  // The lens where no key gives its own values (sequence/lens_track.hpp).
  double aperture_radius = 0.0;  // thin-lens radius in metres; 0 = pinhole
  double focus_distance = 0.0;   // metres; required when the aperture is open and focus is distance
  double f_stop = 0.0;           // instead of aperture_radius; 0 = not given
  FocusMode focus = FocusMode::distance;
  LookAtTrack look_at_track = LookAtTrack::automatic;  // used when every key has look_at
  std::vector<PathKeyframe> keyframes;
  std::vector<std::string> warnings;  // e.g. normalised quaternions
};

// Reads and validates a path file. Throws InputError with a one-line
// "file: item: problem" message for every invalid input.
CameraPath load_path_file(const std::filesystem::path& file);

// Same, from text; `source` names the input in messages.
CameraPath parse_path_text(std::string_view json_text, const std::string& source);

// How long a one-key path (a still) holds its key in its track: far below a frame.
inline constexpr double kStillHoldSeconds = 1e-6;

// The keys in track order, ready for CameraTrack; a still's key comes twice.
std::vector<CameraKey> track_keys(const CameraPath& path);

}  // namespace camanim
