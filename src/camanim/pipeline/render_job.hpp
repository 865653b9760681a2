// `camanim render` as a library call: a shot session feeding an image-sequence
// sink, from files to frames on disk, optionally claiming each frame on a
// shared folder first so that many workers can share one frame list.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <utility>

#include "camanim/pipeline/frame_claim.hpp"
#include "camanim/pipeline/image_sequence_sink.hpp"
#include "camanim/pipeline/shot_spec.hpp"
#include "camanim/video/video_encode.hpp"

namespace camanim {

struct RenderJob {
  ShotSpec shot;
  ImageSequenceOptions output;                // -o pattern, --overwrite, --skip-existing, --overlay path
  std::optional<std::pair<int, int>> pixel;  // print this pixel of each frame; write nothing
  // --claim: claim each frame beside its file before rendering it and leave
  // frames other workers hold alone (frame_claim.hpp); implies skip_existing.
  bool claim = false;
  double claim_timeout_seconds = kDefaultClaimTimeoutSeconds;
  std::optional<VideoOptions> video;         // --video: encode every frame of the list once all are on disk
  bool verbose = false;                       // log the settings, load and build times, and every frame's time
};

struct RenderReport {
  int frames_rendered = 0;
  int frames_skipped = 0;             // up to date (before the run, or finished meanwhile by another worker)
  int frames_claimed_elsewhere = 0;   // left to the live claims of other workers
  int claims_taken_over = 0;          // abandoned claims this run replaced
  double load_seconds = 0.0;    // reading the scene, path and environment map
  double build_seconds = 0.0;   // BVH, lights, environment
  double render_seconds = 0.0;  // inside render_frame()
  double write_seconds = 0.0;
  double encode_seconds = 0.0;  // ffmpeg, with --video
  double total_seconds = 0.0;
  std::uint64_t rays = 0;
};

// Runs the job. Problems with the inputs throw InputError before anything is
// written; frames are written atomically; progress and warnings go to `log`,
// --pixel values to `out`. When every frame is up to date the scene is not loaded.
RenderReport run_render_job(const RenderJob& job, std::ostream& log, bool log_is_terminal, std::ostream& out);

// "frame 0007": how logs and `status` name a frame.
std::string frame_label(int frame);

}  // namespace camanim
