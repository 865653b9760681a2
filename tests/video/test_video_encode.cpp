// Video encoding through ffmpeg, checked with ffprobe (frame count, rate, size,
// codec, pixel format, colour tags) and by decoding the video again: h264 at
// CRF 18 within PSNR 40 dB of each PNG, ffv1 exact. Frames are small synthetic
// images written by write_frame, so these tests render nothing.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "camanim/base/errors.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/image/linear_image.hpp"
#include "camanim/image/srgb.hpp"
#include "camanim/sequence/frame_list.hpp"
#include "camanim/video/program.hpp"
#include "camanim/video/video_encode.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
using camanim::testing::entries_in;
namespace fs = std::filesystem;

namespace {

bool have_ffmpeg() {
  if (find_program("ffmpeg") && find_program("ffprobe")) return true;
  if (std::getenv("CI")) FAIL("ffmpeg/ffprobe missing under CI (scripts/install-deps.sh installs them)");
  return false;
}

// A smooth colour field with a soft-edged moving disc: like a rendered frame
// (anti-aliased edges), not like noise.
FrameBuffer synthetic_frame(int width, int height, int frame) {
  FrameBuffer buffer;
  buffer.width = width;
  buffer.height = height;
  buffer.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double u = (x + 0.5) / width, v = (y + 0.5) / height;
      const double dx = (u - 0.3 - 0.08 * frame) * width, dy = (v - 0.5) * height;
      const double radius = 0.25 * height;
      const double disc = std::clamp((radius - std::sqrt(dx * dx + dy * dy)) / 3.0 + 0.5, 0.0, 1.0);  // 3 px edge
      float* pixel = &buffer.rgba[(static_cast<std::size_t>(y) * width + x) * 4];
      const double background[3] = {0.05 + 0.5 * u, 0.05 + 0.4 * v, 0.3 * (1.0 - u)};
      const double foreground[3] = {0.6, 0.25, 0.1};
      for (int c = 0; c < 3; ++c) pixel[c] = static_cast<float>(background[c] + disc * (foreground[c] - background[c]));
      pixel[3] = 1.0f;
    }
  return buffer;
}

std::string write_sequence(const fs::path& folder, int frames, int width, int height, double fps) {
  const std::string pattern = (folder / "frame_####.png").string();
  OutputSettings output;
  output.tone_map = ToneMap::none;
  output.write_alpha = false;
  for (int frame = 0; frame < frames; ++frame) {
    FrameMetadata metadata;
    metadata.frame = frame;
    metadata.fps = fps;
    write_frame(frame_output_path(pattern, frame), synthetic_frame(width, height, frame), output, metadata);
  }
  return pattern;
}

// ffprobe's key=value lines for the first video stream, frames counted by decoding.
std::map<std::string, std::string> probe(const fs::path& video, const fs::path& scratch) {
  const ProgramResult result =
      run_program(*find_program("ffprobe"),
                  {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                   "stream=codec_name,width,height,r_frame_rate,nb_read_frames,pix_fmt,color_space,color_transfer,"
                   "color_primaries",
                   "-of", "default=noprint_wrappers=1", video.string()},
                  scratch / "ffprobe.log", true);
  REQUIRE(result.exit_code == 0);
  std::map<std::string, std::string> values;
  std::istringstream lines(result.output);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t equals = line.find('=');
    if (equals != std::string::npos) values[line.substr(0, equals)] = line.substr(equals + 1);
  }
  return values;
}

// Decodes every frame back to 8-bit sRGB PNGs, cropped to the frames' size
// and converted with the BT.709 matrix the encoder tagged.
std::string decode(const fs::path& video, const fs::path& folder, int width, int height, bool yuv) {
  fs::create_directories(folder);
  const std::string pattern = (folder / "decoded_%04d.png").string();
  std::string filter = "crop=" + std::to_string(width) + ":" + std::to_string(height) + ":0:0";
  if (yuv) filter = "scale=in_color_matrix=bt709:in_range=tv:flags=accurate_rnd+full_chroma_int," + filter;
  const ProgramResult result =
      run_program(*find_program("ffmpeg"),
                  {"-v", "error", "-nostdin", "-i", video.string(), "-vf", filter + ",format=rgb24", "-start_number",
                   "0", pattern},
                  folder / "decode.log");
  REQUIRE(result.exit_code == 0);
  return pattern;
}

// PSNR over the colour channels of two display-encoded images, in [0, 1] code values.
double display_psnr(const LinearImage& a, const LinearImage& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  double squared = 0.0;
  std::size_t count = 0;
  for (int i = 0; i < a.width * a.height; ++i)
    for (int c = 0; c < 3; ++c) {
      const double difference = srgb_oetf(a.pixels[i * a.channels + c]) - srgb_oetf(b.pixels[i * b.channels + c]);
      squared += difference * difference;
      ++count;
    }
  if (squared == 0.0) return INFINITY;
  return 20.0 * std::log10(1.0 / std::sqrt(squared / static_cast<double>(count)));
}

}  // namespace

TEST_CASE("video: h264 at CRF 18 has the frames' count, rate and padded size, and PSNR >= 40 dB",
          "[render][video]") {
  if (!have_ffmpeg()) return;
  const TempFolder folder("video_h264");
  const std::string pattern = write_sequence(folder.path / "frames", 5, 65, 47, 12.0);
  VideoOptions options;
  options.output = folder.path / "shot.mp4";
  const VideoReport report = encode_video(sequence_frame_files(pattern, ""), options, pattern);
  CHECK(report.fps == 12.0);  // from the frames' camanim:fps
  CHECK(report.crf == 18);
  CHECK(entries_in(folder.path) == 2);  // frames/ and shot.mp4: no links or temporaries left

  const auto stream = probe(options.output, folder.path);
  CHECK(stream.at("codec_name") == "h264");
  CHECK(stream.at("nb_read_frames") == "5");
  CHECK(stream.at("r_frame_rate") == "12/1");
  CHECK(stream.at("width") == "66");  // odd sizes padded to even for 4:2:0
  CHECK(stream.at("height") == "48");
  CHECK(stream.at("pix_fmt") == "yuv420p");
  CHECK(stream.at("color_space") == "bt709");
  CHECK(stream.at("color_primaries") == "bt709");
  CHECK(stream.at("color_transfer") == "iec61966-2-1");

  const std::string decoded = decode(options.output, folder.path / "decoded", 65, 47, true);
  for (int frame = 0; frame < 5; ++frame) {
    const double psnr = display_psnr(read_linear_image(frame_output_path(pattern, frame)),
                                     read_linear_image(frame_output_path(decoded, frame)));
    INFO("frame " << frame << " PSNR " << psnr << " dB");
    CHECK(psnr >= 40.0);
  }
}

TEST_CASE("video: ffv1 is lossless, frame lists pick frames, --fps overrides the metadata", "[render][video]") {
  if (!have_ffmpeg()) return;
  const TempFolder folder("video_ffv1");
  const std::string pattern = write_sequence(folder.path, 6, 33, 21, 24.0);
  VideoOptions options;
  options.output = folder.path / "shot.mkv";
  options.codec = VideoCodec::ffv1;
  options.fps = 30.0;
  const std::vector<fs::path> frames = sequence_frame_files(pattern, "1-5:2");
  REQUIRE(frames.size() == 3);
  encode_video(frames, options, pattern);

  const auto stream = probe(options.output, folder.path);
  CHECK(stream.at("codec_name") == "ffv1");
  CHECK(stream.at("nb_read_frames") == "3");
  CHECK(stream.at("r_frame_rate") == "30/1");
  CHECK(stream.at("width") == "33");  // lossless RGB: no padding
  const std::string decoded = decode(options.output, folder.path / "decoded", 33, 21, false);
  for (int i = 0; i < 3; ++i)
    CHECK(display_psnr(read_linear_image(frames[i]), read_linear_image(frame_output_path(decoded, i))) == INFINITY);
}

TEST_CASE("video: bad options and missing frames are refused before ffmpeg runs", "[unit][video]") {
  const TempFolder folder("video_options");
  VideoOptions options;
  options.output = folder.path / "shot.avi";
  CHECK_THROWS_WITH(check_video_options(options), Catch::Contains("unsupported video container"));
  options.output = folder.path / "shot.mp4";
  options.codec = VideoCodec::ffv1;
  CHECK_THROWS_WITH(check_video_options(options), Catch::Contains("ffv1 does not go in a .mp4 file"));
  options.codec = VideoCodec::h264;
  options.crf = 52;
  CHECK_THROWS_WITH(check_video_options(options), Catch::Contains("--crf: must be in [0, 51]"));
  options.crf.reset();
  { std::ofstream(options.output) << "the user's video"; }
  CHECK_THROWS_WITH(check_video_options(options), Catch::Contains("exists; pass --overwrite"));

  const std::string pattern = (folder.path / "frame_####.png").string();
  CHECK_THROWS_WITH(sequence_frame_files(pattern, ""), Catch::Contains("no frame files match"));
  { std::ofstream(frame_output_path(pattern, 2)) << "x"; }
  CHECK_THROWS_WITH(sequence_frame_files(pattern, "1-2"), Catch::Contains("frame 1"));
  CHECK(sequence_frame_files(pattern, "").size() == 1);
  CHECK_THROWS_WITH(check_video_frame_format(folder.path / "frame_0001.exr", pattern), Catch::Contains("linear"));
}

TEST_CASE("video: missing or failing ffmpeg is one error and leaves no video", "[render][video]") {
  if (!have_ffmpeg()) return;
  const TempFolder folder("video_failure");
  const std::string pattern = write_sequence(folder.path / "frames", 2, 16, 16, 24.0);
  VideoOptions options;
  options.output = folder.path / "shot.mp4";

  {
    const std::string saved_path = std::getenv("PATH");
    setenv("PATH", (folder.path / "no-such-folder").c_str(), 1);
    CHECK_THROWS_WITH(encode_video(sequence_frame_files(pattern, ""), options, pattern),
                      Catch::Contains("ffmpeg: not found on PATH"));
    setenv("PATH", saved_path.c_str(), 1);
  }
  // A frame that is not a PNG: ffmpeg itself fails.
  { std::ofstream(frame_output_path(pattern, 1), std::ios::trunc) << "not a png"; }
  options.fps = 24.0;  // the broken frame has no metadata, the first one has; either way ffmpeg must fail
  CHECK_THROWS_AS(encode_video(sequence_frame_files(pattern, ""), options, pattern), OutputError);
  CHECK(entries_in(folder.path) == 1);  // only frames/: no partial video, no links
}
