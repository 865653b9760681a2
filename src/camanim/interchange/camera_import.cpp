#include "camanim/interchange/camera_import.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "camanim/anim/quat_math.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim {
using Json = nlohmann::json;

namespace {

constexpr double kDefaultFps = 24.0;
constexpr int kDefaultHeight = 720;  // CameraPath's default height; the width follows aspectRatio

const char* interpolation_name(std::optional<GltfInterpolation> interpolation) {
  if (!interpolation) return "mixed";
  switch (*interpolation) {
    case GltfInterpolation::step: return "STEP";
    case GltfInterpolation::linear: return "LINEAR";
    case GltfInterpolation::cubic_spline: return "CUBICSPLINE";
  }
  return "mixed";
}

Json key_json(double time, const CameraPose& pose, bool with_vfov) {
  const auto xyzw = quat_to_xyzw(pose.rotation);
  Json key = {{"time", time},
              {"position", {pose.position.x, pose.position.y, pose.position.z}},
              {"rotation", {xyzw[0], xyzw[1], xyzw[2], xyzw[3]}}};
  if (with_vfov) key["vfov"] = pose.vfov_degrees;
  return key;
}

}  // namespace

std::vector<double> frame_key_times(double start, double end, double fps) {
  std::vector<double> times;
  const long long last = static_cast<long long>(std::floor((end - start) * fps + 1e-4));
  for (long long f = 0; f <= last; ++f) times.push_back(start + static_cast<double>(f) / fps);
  // Key times stored as float32 fall up to ~1e-7 s short of a frame: 1e-4 of a frame keeps that frame.
  // A final key closer than a microsecond to the last frame would only add a degenerate segment.
  if (end - times.back() > 1e-6) times.push_back(end);
  return times;
}

CameraImport import_gltf_camera(const std::filesystem::path& scene, const CameraImportOptions& options) {
  const GltfFile file(scene);
  const GltfCameraRig rig(file, options.choice);
  CameraImport result;
  if (!options.resample && !rig.stored_path().empty()) {
    result.path_text = rig.stored_path();
    result.notes.push_back("camera " + rig.node_name() + ": the camanim path stored by `path export` (--resample samples the animation instead)");
    return result;
  }
  const double fps = options.fps.value_or(kDefaultFps);
  if (!(fps > 0.0 && fps <= 1000.0)) throw InputError(located_message("", "--fps", "must be in (0, 1000]"));

  Json path = Json::object();
  std::string description = "Imported from " + scene.filename().string() + ", camera " + rig.node_name();
  path["fps"] = fps;
  const int width = rig.aspect_ratio() ? static_cast<int>(std::lround(kDefaultHeight * *rig.aspect_ratio())) : 1280;
  path["resolution"] = {std::max(width, 1), kDefaultHeight};

  std::vector<double> times;
  const bool moving = rig.animated() && rig.end_time() > rig.start_time();
  if (moving) {
    times = frame_key_times(rig.start_time(), rig.end_time(), fps);
    description += ", animation '" + rig.animation_name() + "' (" + interpolation_name(rig.interpolation()) +
                   "), sampled at every frame at " + format_double(fps) + " fps";
  } else {
    const double t = rig.animated() ? rig.start_time() : 0.0;
    times = {t, t + 1.0};  // a still shot of one second
    description += rig.animated() ? ", a single-key animation: a still shot" : ", not animated: a still shot";
  }
  if (rig.znear() > 0.0) description += "; glTF znear " + format_double(rig.znear()) + " (camanim does not clip)";
  path["description"] = description;

  const bool vfov_moves = rig.vfov_animated() && moving;
  path["vfov"] = rig.pose_at(times.front()).vfov_degrees;
  Json keys = Json::array();
  Quat previous = rig.pose_at(times.front()).rotation;
  for (const double t : times) {
    CameraPose pose = rig.pose_at(moving ? t : times.front());
    pose.rotation = align_hemisphere(previous, pose.rotation);  // keys on one hemisphere: no sign flips in the file
    previous = pose.rotation;
    keys.push_back(key_json(t, pose, vfov_moves));
  }
  path["keyframes"] = std::move(keys);
  if (rig.max_shear() > 1e-6)
    result.warnings.push_back(scene.string() + ": camera " + rig.node_name() +
                              ": its ancestors scale non-uniformly or mirror; the rotation is the nearest orthonormal "
                              "one (deviation " + format_double(rig.max_shear()) + ")");
  result.path_text = path.dump(2) + "\n";
  result.notes.push_back(description);
  return result;
}

}  // namespace camanim
