// `camanim encode PATTERN -o shot.mp4`: an image sequence to a video file (ffmpeg).
#include <iostream>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/video/video_encode.hpp"

namespace camanim::app {

namespace {

struct EncodeOptions {
  std::string pattern;
  std::string frames;
  std::string codec;
  VideoOptions video;
};

std::string codec_help() {
  std::string text = "Video codec (default: vp9 for .webm, h264 otherwise):";
  for (const VideoCodecInfo& info : kVideoCodecs) {
    text += "\n  " + std::string(info.name) + ": " + std::string(info.help);
    if (info.default_crf > 0) text += " (default crf " + std::to_string(info.default_crf) + ")";
  }
  return text;
}

}  // namespace

std::vector<std::string> video_codec_names() {
  std::vector<std::string> names;
  for (const VideoCodecInfo& info : kVideoCodecs) names.emplace_back(info.name);
  return names;
}

void add_video_options(CLI::App& command, VideoOptions& video, std::string& codec) {
  command.add_option("--codec", codec, codec_help())->check(CLI::IsMember(video_codec_names()));
  command.add_option("--crf", video.crf, "Constant quality for h264/h265/vp9: lower is better (default per codec)");
}

void apply_video_codec(VideoOptions& video, const std::string& codec) {
  if (!codec.empty()) video.codec = parse_video_codec(codec);
}

void add_encode_command(CLI::App& app, CommandAction& action) {
  auto o = std::make_shared<EncodeOptions>();
  CLI::App* command = app.add_subcommand("encode", "Encode a rendered image sequence into a video file with ffmpeg");
  command->add_option("PATTERN", o->pattern, "Frame pattern with #### or %04d, e.g. out/frame_####.png")->required();
  command->add_option("-o,--output", o->video.output, "Video file: .mp4, .mov, .mkv or .webm")->required();
  command->add_option("--fps", o->video.fps, "Frames per second (default: the frames' camanim:fps metadata)");
  add_video_options(*command, o->video, o->codec);
  command->add_option("--frames", o->frames, "Frames to encode, e.g. 0-100,120 (default: every frame on disk)");
  command->add_flag("--overwrite", o->video.overwrite, "Replace an existing video");
  command->footer(
      "Needs the ffmpeg program (Debian package ffmpeg). h264, h265 and vp9 are written as yuv420p, prores as "
      "yuv422p10le, all tagged BT.709 primaries and matrix with the sRGB transfer curve, odd sizes padded to even; "
      "ffv1 keeps the frames' RGB(A) exactly. mp4 and mov get +faststart. The video is written under a "
      "temporary name and renamed when complete.\n"
      "Exit codes: 0 ok, 2 bad input, missing ffmpeg or failed encode.");
  command->callback([o, &action] {
    action = [o] {
      apply_video_codec(o->video, o->codec);
      check_video_options(o->video);
      const std::vector<std::filesystem::path> files = sequence_frame_files(o->pattern, o->frames);
      const VideoReport report = encode_video(files, o->video, o->pattern);
      command_log() << "camanim: " << describe(report, o->video.output) << '\n';
      return static_cast<int>(ExitCode::ok);
    };
  });
}

}  // namespace camanim::app
