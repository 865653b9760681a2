#include "camanim/pipeline/shot_fingerprint.hpp"

#include <bit>
#include <filesystem>
#include <initializer_list>

#include "camanim/base/files.hpp"
#include "camanim/base/hash.hpp"
#include "camanim/base/text.hpp"
#include "camanim/denoise/denoise.hpp"
#include "camanim/scene/gltf_resources.hpp"

namespace camanim {

namespace {

// Each double bit for bit, little-endian.
void add_doubles(Hasher& hasher, std::initializer_list<double> values) {
  std::string bits;
  for (const double value : values) {
    const auto word = std::bit_cast<std::uint64_t>(value);
    for (int shift = 0; shift < 64; shift += 8) bits += static_cast<char>((word >> shift) & 0xffU);
  }
  hasher.add(bits);
}

// Every double of the camera: two cameras hash equal only when they generate the same rays.
void add_camera(Hasher& hasher, const FrameCamera& camera) {
  add_doubles(hasher, {static_cast<double>(camera.projection == Projection::perspective ? 0 : 1), camera.origin.x,
                       camera.origin.y, camera.origin.z, camera.right.x, camera.right.y, camera.right.z, camera.up.x,
                       camera.up.y, camera.up.z, camera.forward.x, camera.forward.y, camera.forward.z,
                       static_cast<double>(camera.width), static_cast<double>(camera.height), camera.tan_half_vfov,
                       camera.half_height, camera.aperture_radius, camera.focus_distance});
}

}  // namespace

std::string shot_content_hash(const ShotSpec& spec) {
  // Checked first: hashing a FIFO or a device would block or never end.
  require_regular_file(spec.scene_file, "scene");
  Hasher scene;
  scene.add_file(spec.scene_file);
  scene.add(std::to_string(spec.scene_index));
  // A .gltf's .bin and textures decide the pixels as much as its JSON does.
  // Only those the loader may read are read (the others make it refuse the scene).
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::weakly_canonical(spec.scene_file, error).parent_path();
  for (const std::filesystem::path& resource : gltf_external_resources(spec.scene_file)) {
    scene.add(resource.lexically_relative(spec.scene_file.parent_path()).generic_string());  // not where the folder is
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(resource, error);
    const bool allowed = !error && (spec.allow_outside_uris || path_is_inside(folder, resolved));
    if (allowed && std::filesystem::is_regular_file(resolved, error)) scene.add_file(resolved);
    else scene.add("(not read)");
  }
  Hasher content;
  content.add(scene.hex());
  const EnvironmentSettings& environment = spec.settings.lighting.environment;
  if (environment.kind == EnvironmentKind::map) {
    require_regular_file(environment.map, "environment map");
    content.add_file(environment.map);
  }
  return content.hex();
}

RenderSettings effective_render_settings(const ShotSpec& spec) {
  RenderSettings settings = spec.settings;
  settings.transparent_background = spec.output.write_alpha;
  return settings;
}

std::string shot_settings_text(const ShotPlan& plan, std::string_view extra) {
  const ShotSpec& spec = plan.spec();
  KeyValueText text;
  text.append(describe_render_settings(effective_render_settings(spec)))
      .append(describe_output_settings(spec.output))
      .add("resolution", std::to_string(plan.width()) + "x" + std::to_string(plan.height()))
      .add("scene_index", std::to_string(spec.scene_index));
  if (spec.batches > 1) text.add("batches", std::to_string(spec.batches));
  if (spec.denoise && spec.batches <= 1) text.append(denoise::describe_denoise_settings({}));
  text.append(describe_shutter(spec.shutter));  // empty without a shutter
  // The scene's animation, when not the default (a scene without animation renders the same either way).
  if (spec.animation != kDefaultAnimationChoice) text.add("animation", spec.animation);
  if (spec.scene_time_offset != 0.0) text.add("scene_time_offset", format_double(spec.scene_time_offset));
  return text.append(extra).add("version", CAMANIM_VERSION).add("pixels", kPixelRevision).str();
}

std::string frame_fingerprint(const ShotPlan& plan, std::string_view content_hash, int frame, std::string_view extra) {
  Hasher hasher;
  hasher.add("camanim frame fingerprint 2");
  hasher.add(content_hash);
  hasher.add(shot_settings_text(plan, extra));
  hasher.add(std::to_string(frame));  // the random streams
  add_camera(hasher, plan.camera(frame));
  // Focus "auto" depends on the scene (hashed above) through the image centre's depth.
  if (plan.path().focus == FocusMode::auto_depth) hasher.add("focus=auto");
  // Under a shutter the whole window's cameras: a key edit can move them and not the frame's own pose.
  if (const std::optional<CameraMotion> motion = plan.motion(frame))
    for (const FrameCamera& camera : motion->nodes()) add_camera(hasher, camera);
  // Where an animation may play, the scene times the frame sees: a retimed path
  // (or a still camera) shows the scene at another moment with the same cameras.
  if (plan.spec().animation != "none") {
    const ShotPlan::SceneWindow window = plan.scene_window(frame);
    add_doubles(hasher, {window.start, window.end});
  }
  return hasher.hex();
}

ShotFingerprints::ShotFingerprints(const ShotPlan& plan, std::string extra)
    : ShotFingerprints(plan, std::move(extra), shot_content_hash(plan.spec())) {}

ShotFingerprints::ShotFingerprints(const ShotPlan& plan, std::string extra, std::string content_hash)
    : plan_(plan), extra_(std::move(extra)), content_hash_(std::move(content_hash)) {}

}  // namespace camanim
