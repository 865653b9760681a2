// ffmpeg's command line for each codec, and the temporary links and file that
// keep a failed encode from leaving anything behind.
#include "camanim/video/video_encode.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/image/linear_image.hpp"
#include "camanim/sequence/frame_list.hpp"
#include "camanim/video/program.hpp"

namespace camanim {
namespace fs = std::filesystem;

std::string_view to_string(VideoCodec codec) { return codec_info(codec).name; }

std::optional<VideoCodec> parse_video_codec(std::string_view name) {
  for (const VideoCodecInfo& info : kVideoCodecs)
    if (info.name == name) return info.value;
  return std::nullopt;
}

const VideoCodecInfo& codec_info(VideoCodec codec) {
  for (const VideoCodecInfo& info : kVideoCodecs)
    if (info.value == codec) return info;
  throw InternalError("unknown video codec");
}

namespace {

std::string lower_extension(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// Which codecs each container takes (ffmpeg's muxers accept more; these are the
// pairs that players handle).
bool container_takes(std::string_view extension, VideoCodec codec) {
  switch (codec) {
    case VideoCodec::h264:
    case VideoCodec::h265: return extension == ".mp4" || extension == ".mov" || extension == ".mkv";
    case VideoCodec::vp9: return extension == ".webm" || extension == ".mp4" || extension == ".mkv";
    case VideoCodec::prores: return extension == ".mov" || extension == ".mkv";
    case VideoCodec::ffv1: return extension == ".mkv";
  }
  return false;
}

VideoCodec chosen_codec(const VideoOptions& options) {
  if (options.codec) return *options.codec;
  return lower_extension(options.output) == ".webm" ? VideoCodec::vp9 : VideoCodec::h264;
}

fs::path ffmpeg_program() {
  const std::optional<fs::path> program = find_program("ffmpeg");
  if (!program) throw InputError("ffmpeg: not found on PATH; install it (apt-get install ffmpeg)");
  return *program;
}

// The frame rate as ffmpeg reads it: the shortest decimal, which it turns into a rational.
std::string rate_text(double fps) { return format_double(fps); }

double frames_rate(const fs::path& first_frame, const std::string& source) {
  const auto metadata = read_frame_metadata(first_frame);
  const auto found = metadata.find("camanim:fps");
  if (found != metadata.end()) {
    char* end = nullptr;
    const double fps = std::strtod(found->second.c_str(), &end);
    if (end != found->second.c_str() && *end == '\0' && fps > 0.0 && std::isfinite(fps)) return fps;
  }
  throw InputError(located_message(source, first_frame.filename().string(), "has no camanim:fps metadata; pass --fps"));
}

std::vector<std::string> codec_arguments(VideoCodec codec, int crf, std::string_view extension, int width, int height) {
  // 4:2:0 and 4:2:2 need even sizes: an odd last column or row is padded by
  // repeating it (a black pad would bleed into the shared chroma samples).
  // Colour: the frames are sRGB; the YUV codecs get BT.709 primaries and
  // matrix, limited range, and the sRGB transfer curve, all tagged; swscale
  // rounds accurately so that flat colours survive the conversion.
  std::string to_yuv;
  if (width % 2 || height % 2)
    to_yuv = "pad=" + std::to_string(width + width % 2) + ":" + std::to_string(height + height % 2) +
             ",fillborders=right=" + std::to_string(width % 2) + ":bottom=" + std::to_string(height % 2) + ":mode=smear,";
  to_yuv += "scale=out_color_matrix=bt709:out_range=tv:flags=accurate_rnd+full_chroma_int,format=";
  const std::vector<std::string> tags{"-colorspace", "bt709", "-color_primaries", "bt709",
                                      "-color_trc",  "iec61966-2-1", "-color_range", "tv"};
  std::vector<std::string> arguments;
  auto add = [&](std::initializer_list<std::string> items) { arguments.insert(arguments.end(), items); };
  switch (codec) {
    case VideoCodec::h264:
      add({"-vf", to_yuv + "yuv420p", "-c:v", "libx264", "-preset", "medium", "-crf", std::to_string(crf)});
      break;
    case VideoCodec::h265:
      add({"-vf", to_yuv + "yuv420p", "-c:v", "libx265", "-preset", "medium", "-crf", std::to_string(crf),
           "-x265-params", "log-level=error", "-tag:v", "hvc1"});
      break;
    case VideoCodec::vp9:
      add({"-vf", to_yuv + "yuv420p", "-c:v", "libvpx-vp9", "-crf", std::to_string(crf), "-b:v", "0", "-row-mt", "1"});
      break;
    case VideoCodec::prores:
      add({"-vf", to_yuv + "yuv422p10le", "-c:v", "prores_ks", "-profile:v", "3"});
      break;
    case VideoCodec::ffv1:
      // RGB(A) as decoded from the frames: lossless, so no colour conversion and no padding.
      add({"-c:v", "ffv1", "-level", "3", "-color_primaries", "bt709", "-color_trc", "iec61966-2-1"});
      return arguments;
  }
  arguments.insert(arguments.end(), tags.begin(), tags.end());
  if (extension == ".mp4" || extension == ".mov") add({"-movflags", "+faststart"});
  return arguments;
}

// A hidden folder beside the video holding links 000000.png, 000001.png, ... to
// the frames in order; removed with everything in it on every path out.
class FrameLinks {
 public:
  FrameLinks(const fs::path& output, std::span<const fs::path> frames, const std::string& extension) {
    std::string name = ".";
    name += output.filename().string();
    name += ".frames-";
    name += std::to_string(getpid());
    folder_ = output.parent_path() / name;
    std::error_code error;
    fs::remove_all(folder_, error);
    if (!fs::create_directory(folder_, error) || error)
      throw OutputError(located_message(folder_.string(), "", "cannot create: " + error.message()));
    for (std::size_t i = 0; i < frames.size(); ++i) {
      fs::create_symlink(fs::absolute(frames[i]), folder_ / (link_name(i) + extension), error);
      if (error) throw OutputError(located_message(folder_.string(), "", "cannot link a frame: " + error.message()));
    }
    input_ = (folder_ / ("%06d" + extension)).string();
  }
  FrameLinks(const FrameLinks&) = delete;
  FrameLinks& operator=(const FrameLinks&) = delete;
  ~FrameLinks() {
    std::error_code error;
    fs::remove_all(folder_, error);
  }
  const std::string& input() const { return input_; }
  fs::path log_file() const { return folder_ / "ffmpeg.log"; }

 private:
  static std::string link_name(std::size_t index) {
    std::string name = std::to_string(index);
    return std::string(name.size() < 6 ? 6 - name.size() : 0, '0') + name;
  }
  fs::path folder_;
  std::string input_;
};

}  // namespace

void check_video_options(const VideoOptions& options) {
  const std::string file = options.output.string();
  const std::string extension = lower_extension(options.output);
  if (extension != ".mp4" && extension != ".mov" && extension != ".mkv" && extension != ".webm")
    throw InputError(located_message(file, "", "unsupported video container (use .mp4, .mov, .mkv or .webm)"));
  const VideoCodec codec = chosen_codec(options);
  const VideoCodecInfo& info = codec_info(codec);
  if (!container_takes(extension, codec))
    throw InputError(located_message(file, "--codec", std::string(info.name) + " does not go in a " + extension + " file"));
  if (options.crf) {
    if (info.default_crf == 0) throw InputError(located_message("", "--crf", std::string(info.name) + " takes no --crf"));
    if (*options.crf < 0 || *options.crf > info.max_crf)
      throw InputError(located_message("", "--crf", "must be in [0, " + std::to_string(info.max_crf) + "] for " +
                                                        std::string(info.name)));
  }
  if (options.fps && !(*options.fps > 0.0 && *options.fps <= 1000.0))
    throw InputError(located_message("", "--fps", "must be in (0, 1000]"));
  if (!options.overwrite && fs::exists(options.output))
    throw InputError(located_message(file, "", "exists; pass --overwrite to replace it"));
  ffmpeg_program();
}

void check_video_frame_format(const fs::path& frame, const std::string& source) {
  const std::string extension = lower_extension(frame);
  if (extension == ".exr" || extension == ".hdr")
    throw InputError(located_message(source, "", "frames are linear (" + extension +
                                                     "); encode display-referred frames (png, jpg, tif)"));
}

std::vector<fs::path> sequence_frame_files(std::string_view pattern, std::string_view frame_list) {
  const std::vector<int> on_disk = existing_frames(pattern);
  if (on_disk.empty()) throw InputError(located_message(std::string(pattern), "", "no frame files match the pattern"));
  std::vector<int> frames = on_disk;
  if (!frame_list.empty()) frames = parse_frame_list(frame_list, on_disk.back() + 1);
  std::vector<fs::path> files;
  for (const int frame : frames) {
    fs::path file = frame_output_path(pattern, frame);
    if (!std::binary_search(on_disk.begin(), on_disk.end(), frame))
      throw InputError(located_message(std::string(pattern), "--frames", "frame " + std::to_string(frame) + " (" +
                                                                             file.string() + ") does not exist"));
    files.push_back(std::move(file));
  }
  return files;
}

VideoReport encode_video(std::span<const fs::path> frames, const VideoOptions& options, const std::string& source) {
  check_video_options(options);
  if (frames.empty()) throw InputError(located_message(source, "", "no frames to encode"));
  check_video_frame_format(frames.front(), source);
  const std::string frame_extension = lower_extension(frames.front());
  for (const fs::path& frame : frames) require_regular_file(frame, "frame");

  VideoReport report;
  report.frames = static_cast<int>(frames.size());
  report.fps = options.fps ? *options.fps : frames_rate(frames.front(), source);
  report.codec = chosen_codec(options);
  report.crf = options.crf.value_or(codec_info(report.codec).default_crf);
  const LinearImage first = read_linear_image(frames.front());
  report.width = first.width;
  report.height = first.height;

  create_parent_folders(options.output);
  const FrameLinks links(fs::absolute(options.output), frames, frame_extension);
  AtomicFiles video;
  const fs::path temporary = video.add(options.output);
  std::vector<std::string> arguments{"-hide_banner", "-nostdin", "-loglevel", "error", "-xerror", "-y",
                                     "-framerate", rate_text(report.fps), "-start_number", "0", "-i", links.input()};
  const std::vector<std::string> codec = codec_arguments(report.codec, report.crf, lower_extension(options.output), report.width, report.height);
  arguments.insert(arguments.end(), codec.begin(), codec.end());
  arguments.push_back(temporary.string());

  const ProgramResult result = run_program(ffmpeg_program(), arguments, links.log_file());
  if (result.exit_code != 0)
    throw OutputError(located_message(options.output.string(), "ffmpeg",
                                      "failed (exit " + std::to_string(result.exit_code) + ")" +
                                          (result.last_error.empty() ? "" : ": " + result.last_error)));
  video.commit();
  return report;
}

std::string describe(const VideoReport& report, const fs::path& output) {
  std::string text = "encoded " + count_of(report.frames, "frame") + " (" + std::to_string(report.width) + "x" +
                     std::to_string(report.height) + ") at " + format_double(report.fps) + " fps with " +
                     std::string(to_string(report.codec));
  if (codec_info(report.codec).default_crf > 0) text += ", crf " + std::to_string(report.crf);
  return text + ": " + output.string();
}

}  // namespace camanim
