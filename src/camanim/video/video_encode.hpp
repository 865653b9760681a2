// Video files from rendered image sequences (docs/video.md). The encoder is
// Debian's ffmpeg, run as a process (OpenImageIO reads movies but cannot write
// them); the frames are handed over as a numbered sequence of links, so any
// frame list encodes without copying pixels.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace camanim {

enum class VideoCodec { h264, h265, vp9, prores, ffv1 };

struct VideoCodecInfo {
  VideoCodec value;
  std::string_view name;
  std::string_view encoder;  // ffmpeg's encoder
  int default_crf;           // 0 = the codec takes no --crf
  int max_crf;
  std::string_view help;
};

inline constexpr std::array<VideoCodecInfo, 5> kVideoCodecs{{
    {VideoCodec::h264, "h264", "libx264", 18, 51, "H.264 (x264), yuv420p: plays everywhere (the default)"},
    {VideoCodec::h265, "h265", "libx265", 20, 51, "H.265/HEVC (x265), yuv420p: smaller files, tagged hvc1 for Apple players"},
    {VideoCodec::vp9, "vp9", "libvpx-vp9", 24, 63, "VP9 (libvpx), yuv420p, constant quality: for .webm"},
    {VideoCodec::prores, "prores", "prores_ks", 0, 0, "ProRes 422 HQ, yuv422p10le: for editing (.mov, .mkv)"},
    {VideoCodec::ffv1, "ffv1", "ffv1", 0, 0, "FFV1 level 3, lossless RGB(A): archival and exact checks (.mkv)"},
}};

std::string_view to_string(VideoCodec codec);
std::optional<VideoCodec> parse_video_codec(std::string_view name);
const VideoCodecInfo& codec_info(VideoCodec codec);

struct VideoOptions {
  std::filesystem::path output;     // .mp4, .mov, .mkv or .webm
  std::optional<double> fps;        // default: the frames' camanim:fps metadata
  std::optional<VideoCodec> codec;  // default: vp9 for .webm, h264 otherwise
  std::optional<int> crf;           // default: the codec's (kVideoCodecs)
  bool overwrite = false;           // replace an existing video
};

// Everything that can be checked before any frame exists: the container and
// codec agree, --crf is in the codec's range, the output does not exist yet
// (unless overwriting) and ffmpeg is installed. Throws InputError naming the
// file or the option.
void check_video_options(const VideoOptions& options);

// Video takes display-referred frames only: throws InputError for EXR/HDR files.
void check_video_frame_format(const std::filesystem::path& frame, const std::string& source);

struct VideoReport {
  int frames = 0;
  double fps = 0.0;
  VideoCodec codec = VideoCodec::h264;
  int crf = 0;
  int width = 0, height = 0;  // of the input frames; the video is padded to even sizes for 4:2:0/4:2:2
};

// Encodes `frames` (files of one image sequence, in order) into options.output.
// The video is written under a temporary name beside the output and renamed
// only when ffmpeg succeeded, so a failure leaves no partial file. `source`
// names the frames in messages (the pattern). Throws InputError for missing or
// linear (EXR) frames, a missing frame rate or ffmpeg, OutputError when ffmpeg fails.
VideoReport encode_video(std::span<const std::filesystem::path> frames, const VideoOptions& options,
                         const std::string& source);

// The frames of `pattern` listed in `frame_list` (frame_list.hpp syntax;
// empty = every frame on disk), each of which must exist. Throws InputError.
std::vector<std::filesystem::path> sequence_frame_files(std::string_view pattern, std::string_view frame_list);

// "encoded 24 frames (64x48) at 24 fps with h264, crf 18: shot.mp4"
std::string describe(const VideoReport& report, const std::filesystem::path& output);

}  // namespace camanim
