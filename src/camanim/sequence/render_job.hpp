// `camanim render` as a library call: the whole run, from files to frames on disk.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/render/render_settings.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

struct RenderJob {
  std::filesystem::path scene_file;
  std::filesystem::path path_file;
  std::string output_pattern;  // e.g. out/frame_####.png
  std::string frames;          // Blender-style list; empty = every frame
  std::optional<int> width, height;  // override the path's resolution
  RenderSettings settings;
  OutputSettings output;
  int scene_index = -1;
  bool lenient = false;
  int threads = 0;  // 0 = all cores
  bool skip_existing = false;  // keep frames whose fingerprint matches
  bool overwrite = false;      // replace existing frames
  bool overlay_path = false;   // --overlay path: draw the upcoming path, next keys and a frame stamp in
  std::optional<std::pair<int, int>> pixel;  // print this pixel only; write nothing
};

struct RenderReport {
  int frames_rendered = 0;
  int frames_skipped = 0;
  double load_seconds = 0.0;   // reading the scene and path
  double build_seconds = 0.0;  // BVH, lights, environment
  double render_seconds = 0.0;  // inside render_frame()
  double write_seconds = 0.0;
  double total_seconds = 0.0;
  std::uint64_t rays = 0;
};

// Runs the job. Problems with the inputs throw InputError before anything is
// written; frames are written atomically; progress goes to `log`.
RenderReport run_render_job(const RenderJob& job, std::ostream& log, bool log_is_terminal);

// The settings as one line of text (part of each frame's fingerprint and header).
std::string describe_settings(const RenderJob& job, int width, int height);

// The camera of one frame of a shot: the sampled pose at width x height, with the
// path's thin lens (also used by `camanim regress`).
FrameCamera shot_frame_camera(const CameraPath& path, const PathSample& sample, int width, int height);

// The header entries of a rendered frame (docs/output.md, "Metadata").
FrameMetadata shot_frame_metadata(const PathSample& sample, const std::string& fingerprint, const std::string& settings);

}  // namespace camanim
