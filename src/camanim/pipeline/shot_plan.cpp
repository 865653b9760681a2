#include "camanim/pipeline/shot_plan.hpp"

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/interchange/camera_import.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim {

namespace {

// The resolution comes from an option or from the path file; the message names the one that set it.
void check_frame_size(const ShotSpec& spec, const CameraPath& path, int width, int height) {
  if (width >= 1 && height >= 1 && width <= 65536 && height <= 65536 &&
      static_cast<long long>(width) * height <= kMaxFramePixels)
    return;
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (spec.width || spec.height)
    throw InputError(located_message("", spec.resolution_source, size + " is not a usable frame size"));
  throw InputError(located_message(path.source, "resolution", size + " is not a usable frame size"));
}

}  // namespace

FrameCamera shot_camera(const CameraPath& path, const PathSample& sample, int width, int height) {
  FrameCamera camera = make_frame_camera(sample.pose, width, height);
  camera.aperture_radius = sample.lens.aperture_radius;
  camera.focus_distance = sample.lens.focus_distance;
  if (!is_renderable(camera))
    throw InputError(located_message(path.source, "frame " + std::to_string(sample.frame),
                                     "the camera is too far out or degenerate to render (position " +
                                         format_double(sample.pose.position.x) + ", " + format_double(sample.pose.position.y) +
                                         ", " + format_double(sample.pose.position.z) + ")"));
  return camera;
}

ShotPlan::ShotPlan(ShotSpec spec) : spec_(std::move(spec)) {
  if (!spec_.scene_camera.empty()) {
    CameraImportOptions options;
    options.choice.camera = spec_.scene_camera;
    CameraImport imported = import_gltf_camera(spec_.scene_file, options);
    path_ = std::make_unique<CameraPath>(
        parse_path_text(imported.path_text, spec_.scene_file.string() + " (camera " + spec_.scene_camera + ")"));
    path_->warnings.insert(path_->warnings.end(), imported.warnings.begin(), imported.warnings.end());
  } else {
    path_ = std::make_unique<CameraPath>(load_path_file(spec_.path_file));
  }
  shot_ = std::make_unique<Shot>(*path_);
  frames_ = parse_frame_list(spec_.frames, shot_->frame_count(), spec_.frames_source);
  width_ = spec_.width.value_or(path_->width);
  height_ = spec_.height.value_or(path_->height);
  check_frame_size(spec_, *path_, width_, height_);
  const RenderSettings& settings = spec_.settings;
  if (settings.adaptive.enabled && !settings.adaptive_sampling())
    throw InputError(located_message("", spec_.adaptive_source,
                                     "applies to the path and ao integrators, not " +
                                         std::string(to_string(settings.integrator))));
  if (spec_.batches < 1 || spec_.batches > spec_.settings.samples_per_pixel())
    throw InputError(located_message("", "batches", "need at least one sample each: spp " +
                                                        std::to_string(spec_.settings.samples_per_pixel()) + ", batches " +
                                                        std::to_string(spec_.batches)));
}

FrameCamera ShotPlan::camera(int frame, int width, int height) const {
  return shot_camera(*path_, shot_->sample(frame), width, height);
}

std::optional<CameraMotion> ShotPlan::motion(int frame, std::optional<double> focus) const {
  const ShutterSettings& shutter = spec_.shutter;
  if (!shutter.active()) return std::nullopt;
  const double frame_time = shot_->frame_time(frame);
  const double interval = 1.0 / shot_->fps();
  return CameraMotion(shutter, [this, frame, frame_time, interval, &shutter, focus](double w) {
    PathSample sample = shot_->sample_in_exposure(frame_time + (shutter.window_start() + w * shutter.window()) * interval);
    sample.frame = frame;
    if (focus) sample.lens.focus_distance = *focus;
    return shot_camera(*path_, sample, width_, height_);
  });
}

ShotPlan::SceneWindow ShotPlan::scene_window(int frame) const {
  const ShutterSettings& shutter = spec_.shutter;
  const double instant = shot_->frame_time(frame) + spec_.scene_time_offset;
  if (!shutter.active()) return {instant, instant, true};
  const double interval = 1.0 / shot_->fps();
  const double start = instant + shutter.window_start() * interval;
  return {start, start + shutter.window() * interval, false};
}

}  // namespace camanim
