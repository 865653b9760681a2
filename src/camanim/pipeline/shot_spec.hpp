// What a shot is rendered from: the files, the frames and every setting that
// changes its pixels. The CLI and regression manifests fill the same struct
// from the same defaults, so `render` and `regress` agree on every default.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "camanim/camera/shutter.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/render/render_settings.hpp"
#include "camanim/scene/scene_animation.hpp"

namespace camanim {

struct ShotSpec {
  std::filesystem::path scene_file;
  int scene_index = -1;  // glTF scene; -1 = the file's default scene
  bool lenient = false;  // missing textures warn instead of failing
  bool allow_outside_uris = false;  // scene resources may lie outside the scene's folder
  std::filesystem::path path_file;
  // Instead of a path file: the scene's own camera (node or camera name, or a
  // camera index), imported as `camanim path import` does (interchange/camera_import.hpp).
  std::string scene_camera;
  std::string frames;                // Blender-style list; empty = every frame
  std::optional<int> width, height;  // override the path's resolution
  // settings.transparent_background is derived from output.write_alpha.
  RenderSettings settings;
  // Motion blur and rolling shutter (--shutter, --rolling-shutter); inactive by default.
  ShutterSettings shutter;
  // The scene's node animation (--animation: all, none, a clip's name or index)
  // and where its clock sits: scene time = path time + scene_time_offset seconds.
  std::string animation = kDefaultAnimationChoice;
  double scene_time_offset = 0.0;
  std::string animation_source = "--animation";
  OutputSettings output{.write_alpha = false};
  // Each frame is the mean of this many independent renders of spp / batches
  // samples (seeds from batch_seed()); regression tests compare their statistics.
  int batches = 1;
  int threads = 0;  // worker threads, 0 = all cores; never changes the pixels
  // render --denoise: each frame is rendered with the denoise AOVs and filtered
  // spatially (denoise/denoise.hpp) before it is written; the AOVs are written
  // only when asked for. Not with batches > 1.
  bool denoise = false;
  // Where the frame list, the resolution override and adaptive came from, for messages:
  // the options, or a manifest's "file: cases[2].frames".
  std::string frames_source = "--frames";
  std::string resolution_source = "--resolution";
  std::string adaptive_source = "--adaptive";
};

}  // namespace camanim
