#include "camanim/sequence/render_job.hpp"

#include <chrono>
#include <future>
#include <iostream>
#include <sstream>

#include "camanim/base/errors.hpp"
#include "camanim/base/hash.hpp"
#include "camanim/base/text.hpp"
#include "camanim/camera/frame_camera.hpp"
#include "camanim/image/float_image.hpp"
#include "camanim/overlay/path_overlay.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "camanim/sequence/frame_list.hpp"
#include "camanim/sequence/progress.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void check_resolution(int width, int height) {
  constexpr long long kMaxPixels = 1LL << 28;  // 268 Mpixel: beyond this a frame buffer alone needs > 4 GiB
  if (width < 1 || height < 1 || width > 65536 || height > 65536 || static_cast<long long>(width) * height > kMaxPixels)
    throw InputError(located_message("", "--resolution", std::to_string(width) + "x" + std::to_string(height) +
                                                             " is not a usable frame size"));
}

// Refuses to replace a user's files unasked, before any work is done.
void check_existing_outputs(const RenderJob& job, const std::vector<int>& frames) {
  if (job.overwrite || job.skip_existing || job.pixel) return;
  for (int frame : frames) {
    const std::filesystem::path file = frame_output_path(job.output_pattern, frame);
    if (std::filesystem::exists(file))
      throw InputError(located_message(file.string(), "", "exists; pass --overwrite to replace it or --skip-existing to keep frames that are up to date"));
  }
}

void prepare_output_directory(const std::filesystem::path& first_frame) {
  const std::filesystem::path directory = first_frame.parent_path();
  if (directory.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory))
    throw OutputError(located_message(directory.string(), "", "cannot create output directory: " + error.message()));
}

}  // namespace

FrameMetadata shot_frame_metadata(const PathSample& sample, const std::string& fingerprint, const std::string& settings) {
  FrameMetadata metadata;
  metadata.frame = sample.frame;
  metadata.time = sample.time;
  metadata.position = {sample.pose.position.x, sample.pose.position.y, sample.pose.position.z};
  metadata.rotation_xyzw = quat_to_xyzw(short_arc(sample.pose.rotation));
  metadata.vfov_degrees = sample.pose.vfov_degrees;
  metadata.fingerprint = fingerprint;
  metadata.settings = settings;
  return metadata;
}

FrameCamera shot_frame_camera(const CameraPath& path, const PathSample& sample, int width, int height) {
  FrameCamera camera = make_frame_camera(sample.pose, width, height);
  camera.aperture_radius = path.aperture_radius;
  camera.focus_distance = path.focus_distance;
  return camera;
}

std::string describe_settings(const RenderJob& job, int width, int height) {
  const RenderSettings& s = job.settings;
  std::ostringstream text;
  text << "integrator=" << to_string(s.integrator) << " spp=" << s.samples_per_pixel() << " max_bounces=" << s.max_bounces
       << " seed=" << s.seed << " resolution=" << width << "x" << height << " scene_index=" << job.scene_index
       << " environment=" << static_cast<int>(s.environment.kind) << ":" << s.environment.map.string() << ":"
       << format_double(s.environment.color.x) << "," << format_double(s.environment.color.y) << ","
       << format_double(s.environment.color.z) << "*" << format_double(s.environment.intensity) << "@"
       << format_double(s.environment.rotation_degrees) << " default_sun=" << s.default_sun
       << " clamp=" << format_double(s.clamp_indirect) << " ao_distance=" << format_double(s.ao_distance)
       << " tonemap=" << to_string(job.output.tone_map) << " exposure=" << format_double(job.output.exposure_ev)
       << " bits=" << job.output.bits << " alpha=" << job.output.write_alpha << " aov=" << s.aov_depth << s.aov_normal
       << s.aov_albedo << (job.overlay_path ? " overlay=path" : "") << " version=" << CAMANIM_VERSION;
  return text.str();
}

RenderReport run_render_job(const RenderJob& job, std::ostream& log, bool log_is_terminal) {
  const auto start = Clock::now();
  RenderReport report;

  // Load and validate everything before the first frame.
  const CameraPath path = load_path_file(job.path_file);
  for (const std::string& warning : path.warnings) log << "camanim: warning: " << warning << '\n';
  const Shot shot(path);
  const std::vector<int> frames = parse_frame_list(job.frames, shot.frame_count());
  const int width = job.width.value_or(path.width);
  const int height = job.height.value_or(path.height);
  check_resolution(width, height);
  if (!job.pixel) {
    validate_frame_pattern(job.output_pattern);
    validate_output_settings(frame_output_path(job.output_pattern, frames.front()), job.output);
    check_existing_outputs(job, frames);
  }
  GltfLoadOptions load_options;
  load_options.scene_index = job.scene_index;
  load_options.lenient = job.lenient;
  const Scene scene = load_gltf(job.scene_file, load_options);
  for (const std::string& warning : scene.warnings) log << "camanim: warning: " << warning << '\n';
  FloatImage environment_map;
  if (job.settings.environment.kind == EnvironmentKind::map) environment_map = read_float_image(job.settings.environment.map);
  if (job.pixel && (job.pixel->first < 0 || job.pixel->first >= width || job.pixel->second < 0 || job.pixel->second >= height))
    throw InputError(located_message("", "--pixel", "outside the " + std::to_string(width) + "x" + std::to_string(height) + " frame"));
  if (!job.pixel) prepare_output_directory(frame_output_path(job.output_pattern, frames.front()));
  report.load_seconds = seconds_since(start);

  // Build the acceleration structure once for the whole sequence.
  const ThreadLimit thread_limit(job.threads);
  const auto build_start = Clock::now();
  RenderSettings settings = job.settings;
  settings.width = width;
  settings.height = height;
  settings.transparent_background = job.output.write_alpha;
  const RenderScene render_scene(scene, settings, std::move(environment_map));
  report.build_seconds = seconds_since(build_start);

  const std::string settings_text = describe_settings(job, width, height);
  Hasher inputs;
  inputs.add_file(job.scene_file);
  inputs.add_file(job.path_file);
  if (settings.environment.kind == EnvironmentKind::map) inputs.add_file(settings.environment.map);
  inputs.add(settings_text);

  const auto frame_fingerprint = [&inputs](int frame) {
    Hasher fingerprint = inputs;
    fingerprint.add(std::to_string(frame));
    return fingerprint.hex();
  };
  // Up-to-date frames are set aside first, so that progress counts only real work.
  std::vector<int> pending = frames;
  if (job.skip_existing && !job.pixel) {
    std::erase_if(pending, [&](int frame) {
      return read_frame_fingerprint(frame_output_path(job.output_pattern, frame)) == frame_fingerprint(frame);
    });
    report.frames_skipped = static_cast<int>(frames.size() - pending.size());
    if (report.frames_skipped > 0)
      log << "camanim: keeping " << report.frames_skipped << " of " << frames.size()
          << " frames that are up to date (--skip-existing)\n";
  }
  ProgressReporter progress(static_cast<int>(pending.size()), log, log_is_terminal);
  // Frame N is written (PNG compression is single-threaded) while frame N + 1 renders.
  std::future<double> pending_write;
  for (std::size_t i = 0; i < pending.size(); ++i) {
    const int frame = pending[i];
    const PathSample sample = shot.sample(frame);
    const FrameCamera camera = shot_frame_camera(path, sample, width, height);
    if (job.pixel) {
      const glm::vec4 value = render_pixel(render_scene, camera, settings, frame, job.pixel->first, job.pixel->second);
      std::cout << "frame " << frame << " pixel " << job.pixel->first << "," << job.pixel->second << ": rgba "
                << format_double(value.r) << " " << format_double(value.g) << " " << format_double(value.b) << " "
                << format_double(value.a) << '\n';
      continue;
    }
    const std::filesystem::path file = frame_output_path(job.output_pattern, frame);
    const std::string fingerprint = frame_fingerprint(frame);
    FrameStats stats;
    FrameBuffer buffer = render_frame(render_scene, camera, settings, frame, &stats);
    if (stats.nonfinite_samples > 0)
      log << "camanim: warning: " << file.string() << ": " << stats.nonfinite_samples
          << " non-finite samples were zeroed\n";
    // The previous frame's file must be complete before this one is handed over, so
    // at most one write overlaps rendering and errors surface one frame late at most.
    if (pending_write.valid()) report.write_seconds += pending_write.get();
    std::optional<Canvas> overlay;
    if (job.overlay_path) overlay = draw_frame_overlay(camera, path, shot, frame, &render_scene.tracer());
    pending_write = std::async(std::launch::async, [&job, file, metadata = shot_frame_metadata(sample, fingerprint, settings_text),
                                                    buffer = std::move(buffer), overlay = std::move(overlay)] {
      const auto write_start = Clock::now();
      write_frame(file, buffer, job.output, metadata, overlay ? &*overlay : nullptr);
      return seconds_since(write_start);
    });
    report.render_seconds += stats.seconds;
    report.rays += stats.rays;
    ++report.frames_rendered;
    progress.frame_done(static_cast<int>(i), frame, stats.seconds, static_cast<double>(stats.rays));
  }
  if (pending_write.valid()) report.write_seconds += pending_write.get();
  if (!job.pixel && !pending.empty()) progress.finish();
  report.total_seconds = seconds_since(start);
  return report;
}

}  // namespace camanim
