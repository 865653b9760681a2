// `camanim lint PATH --scene SCENE`: the path checked against the scene it is
// shot in, by Embree rays (render/scene_probes.hpp): the camera inside closed
// geometry, moves through geometry, keys inside geometry, geometry clipping the
// near field and views of almost nothing. Findings are merged into frame ranges.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "camanim/path/path_file.hpp"
#include "camanim/render/ray_tracer.hpp"
#include "camanim/scene/scene_animation.hpp"
#include "camanim/sequence/lint.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

struct SceneLintLimits {
  double camera_radius = 0.1;   // world units: the camera as a sphere, for collisions
  double near_clearance = 0.2;  // world units: geometry in view closer than this clips the near field
  double min_coverage = 0.05;   // fraction of the view that should show geometry
  int coverage_columns = 16;    // columns of the coverage grid (rows from the aspect, 9 at 16:9)
  // Between consecutive frames the chord is halved (at most this many times)
  // until its middle lies within max(camera_radius / 4, 1 mm) of the curve.
  int max_subdivisions = 4;
};

// The names of the scene checks, as the JSON output gives them.
inline constexpr const char* kCheckInside = "inside";
inline constexpr const char* kCheckCollision = "collision";
inline constexpr const char* kCheckKeyInside = "key_inside";
inline constexpr const char* kCheckNearClip = "near_clip";
inline constexpr const char* kCheckCoverage = "coverage";

struct SceneFinding {
  std::string check;    // one of the kCheck* names
  std::string item;     // "frames 46-49", "frame 12" or "keyframes[2]"
  std::string message;  // one line with the time range and the nearest key, no file name
  FrameSpan frames;
  double begin_time = 0.0, end_time = 0.0;  // seconds, in the keyframes' time
  int nearest_key = -1;                     // index in the path file's keyframes; -1 when no key is passed
};

struct SceneLintReport {
  std::vector<SceneFinding> findings;  // by first frame
  std::vector<FrameSpan> colliding;    // the frames of collision and inside findings, merged (drawn red by preview)
  std::uint64_t rays = 0;
  double seconds = 0.0;  // the checks alone, without loading the scene
  double load_seconds = 0.0;  // lint_scene_file: loading the scene and building its BVH
};

// Puts an animated scene's instances where they are at a shot time (the
// keyframes' time), so that each check sees the scene as the camera meets it.
using ScenePoser = std::function<void(double shot_time)>;

// Checks every frame of the shot and every move between consecutive frames.
// Limits must be valid (see check_scene_lint_limits). With `pose`, each frame,
// and the move from it to the next, is checked against the scene posed at the
// frame's time, and each key at the key's time; without it, as the tracer stands.
SceneLintReport lint_scene(const CameraPath& path, const Shot& shot, const render::RayTracer& tracer,
                           const SceneLintLimits& limits = {}, const ScenePoser& pose = {});

// Throws InputError naming the option when a limit is negative, not finite or out of range.
void check_scene_lint_limits(const SceneLintLimits& limits);

struct SceneLintJob {
  std::filesystem::path scene_file;
  int scene_index = -1;  // glTF scene; -1 = the file's default
  bool lenient = false;
  bool allow_outside_uris = false;
  // The scene's node animation the checks see (as render's --animation), and
  // the seconds added to the path's time to get the animation's time.
  std::string animation = kDefaultAnimationChoice;
  double scene_time_offset = 0.0;
  SceneLintLimits limits;
};

// Loads the scene (pipeline/scene_library.hpp) and runs lint_scene on it.
// Throws InputError for bad limits or an unreadable scene; warnings go to `log`.
SceneLintReport lint_scene_file(const CameraPath& path, const SceneLintJob& job, std::ostream& log);

}  // namespace camanim
