// `camanim render SCENE PATH -o OUT_PATTERN`: renders a shot to an image sequence.
#include <iostream>

#include "app/cli_common.hpp"
#include "app/cli_shot_options.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"

namespace camanim::app {

namespace {

struct RenderOptions : ShotOptions {
  std::filesystem::path video_file;
  std::string video_codec;
  VideoOptions video;
};

void apply_video_options(RenderOptions& o) {
  if (!o.video_file.empty()) {
    o.video.output = o.video_file;
    o.video.overwrite = o.job.output.overwrite || o.job.output.skip_existing;  // the video follows its frames
    apply_video_codec(o.video, o.video_codec);
    o.job.video = o.video;
  } else if (!o.video_codec.empty() || o.video.crf) {
    throw InputError(located_message("", o.video.crf ? "--crf" : "--codec", "only applies with --video"));
  }
}

}  // namespace

void add_render_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<RenderOptions>();
  RenderJob& job = o->job;
  CLI::App* command = app.add_subcommand("render", "Render a camera path through a glTF scene to an image sequence");
  add_shot_options(command, *o);
  command->add_option("--pixel", o->pixel, "X,Y: print this pixel's value for each frame instead of writing files");
  CLI::Option* const skip_existing = command->add_flag("--skip-existing", job.output.skip_existing,
                    "Keep frames whose stored fingerprint (scene, path, settings, frame) matches; re-render stale ones");
  command->add_flag("--overwrite", job.output.overwrite, "Replace existing frames (otherwise existing files are an error)")
      ->excludes(skip_existing);
  command->add_flag("--claim", job.claim,
                    "Share the frame list with other workers (docs/farm.md): --skip-existing, and each frame is "
                    "claimed beside its file before it renders; frames other workers claimed are left to them");
  add_claim_timeout_option(command, job.claim_timeout_seconds);
  command->add_option("--video", o->video_file,
                      "Also encode the frames into this video (.mp4, .mov, .mkv, .webm) with ffmpeg once every frame "
                      "of the list is on disk, at the path's fps (see camanim encode)");
  add_video_options(*command, o->video, o->video_codec);
  command->footer(
      "Frames are written atomically with the camera pose and a settings fingerprint in the header. "
      "Existing frames are never replaced unless --overwrite, --skip-existing or --claim is given.\n"
      "Exit codes: 0 ok, 2 bad input or output error, 3 internal error.");
  command->callback([o, &action] {
    action = [o] {
      apply_shot_options(*o);
      apply_video_options(*o);
      o->job.verbose = verbose();
      run_render_job(o->job, command_log(), log_is_terminal(), std::cout);
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
