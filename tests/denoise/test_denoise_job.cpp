// The denoise sequence pass on small EXR files: reading frames back, the window,
// determinism across thread counts, and the checks before anything is written.
#include <sstream>

#include <catch2/catch.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/denoise/denoise_job.hpp"
#include "camanim/image/linear_image.hpp"
#include "denoise/synthetic_frames.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using Catch::Contains;

namespace {

// A synthetic frame as `render --aov denoise` would write it.
// With `split`, the colour is all diffuse and its halves differ by the frame's own noise.
void write_synthetic_frame(const std::filesystem::path& file, int frame, bool with_albedo = true, bool split = false) {
  const glm::dvec3 position{0.05 * frame, 0.0, 0.0};
  const denoise::FeatureFrame features = testing::synthetic_frame(24, 16, position, true, 0.1f, 100 + static_cast<std::uint64_t>(frame));
  FrameBuffer buffer;
  buffer.width = features.width;
  buffer.height = features.height;
  for (std::size_t p = 0; p < features.pixels(); ++p) {
    const glm::vec3 colour = features.irradiance[p] * features.factor[p];
    buffer.rgba.insert(buffer.rgba.end(), {colour.x, colour.y, colour.z, 1.0f});
    buffer.depth.push_back(features.depth[p]);
    buffer.normal.insert(buffer.normal.end(), {0.0f, 0.0f, 1.0f});
    if (with_albedo) buffer.albedo.insert(buffer.albedo.end(), {features.albedo[p].x, features.albedo[p].y, features.albedo[p].z});
    buffer.variance.push_back(0.01f * denoise::luminance(features.factor[p]) * denoise::luminance(features.factor[p]));
    if (split) {
      const glm::vec3 half = colour * (p % 2 == 0 ? 1.1f : 0.9f);
      buffer.diffuse.insert(buffer.diffuse.end(), {colour.x, colour.y, colour.z});
      buffer.diffuse_half.insert(buffer.diffuse_half.end(), {half.x, half.y, half.z});
      buffer.specular.insert(buffer.specular.end(), {0.0f, 0.0f, 0.0f});
      buffer.specular_half.insert(buffer.specular_half.end(), {0.0f, 0.0f, 0.0f});
    }
  }
  FrameMetadata metadata;
  metadata.frame = frame;
  metadata.position = {position.x, position.y, position.z};
  metadata.vfov_degrees = 50.0;
  metadata.fingerprint = "0123456789abcdef";
  OutputSettings output;
  output.bits = 32;
  output.write_alpha = false;
  write_frame(file, buffer, output, metadata);
}

}  // namespace

TEST_CASE("denoise: a stored EXR frame reads back with its AOVs and pose", "[render][denoise]") {
  testing::TempFolder folder("denoise-read");
  write_synthetic_frame(folder / "in_0002.exr", 2);
  const denoise::StoredFrame stored = denoise::read_stored_frame(folder / "in_0002.exr");
  CHECK(stored.buffer.width == 24);
  CHECK(stored.buffer.depth.size() == 24 * 16);
  CHECK(stored.buffer.variance.size() == 24 * 16);
  CHECK(stored.buffer.albedo.size() == 24 * 16 * 3);
  CHECK(stored.metadata.frame == 2);
  CHECK(stored.metadata.position[0] == 0.1);  // the header's shortest decimal reads back exactly
  CHECK(!stored.transparent);
}

TEST_CASE("denoise: the sequence pass writes every frame, keeps the pose and refuses to overwrite", "[render][denoise]") {
  testing::TempFolder folder("denoise-job");
  for (int frame = 0; frame < 3; ++frame) write_synthetic_frame(folder / ("in_000" + std::to_string(frame) + ".exr"), frame);
  CHECK(find_sequence_frames((folder / "in_####.exr").string()) == std::vector<int>{0, 1, 2});

  DenoiseJob job;
  job.input_pattern = (folder / "in_####.exr").string();
  job.output_pattern = (folder / "out_####.exr").string();
  job.settings.temporal.radius = 1;
  job.output.bits = 32;
  std::ostringstream log;
  const DenoiseReport report = run_denoise_job(job, log, false);
  CHECK(report.written.size() == 3);
  CHECK(report.mean_frames_reused > 1.0);  // the middle frame takes both neighbours nearly everywhere
  CHECK_THAT(log.str(), Contains("denoised 3/3"));
  const auto header = read_frame_metadata(folder / "out_0001.exr");
  CHECK(header.at("camanim:position") == "[0.05, 0, 0]");
  CHECK_THAT(header.at("camanim:settings"), Contains("denoise=atrous"));

  // Same pixels on one thread.
  job.threads = 1;
  job.output_pattern = (folder / "one_####.exr").string();
  run_denoise_job(job, log, false);
  CHECK(read_linear_image(folder / "one_0001.exr").pixels == read_linear_image(folder / "out_0001.exr").pixels);

  job.output_pattern = (folder / "out_####.exr").string();
  CHECK_THROWS_WITH(run_denoise_job(job, log, false), Contains("out_0000.exr: exists"));
  job.overwrite = true;
  job.output_pattern = job.input_pattern;
  CHECK_THROWS_WITH(run_denoise_job(job, log, false), Contains("would overwrite an input frame"));
  job.output_pattern = (folder / "x_####.exr").string();
  job.frames = "0-3";
  CHECK_THROWS_WITH(run_denoise_job(job, log, false), Contains("in_0003.exr: no such frame file"));
  CHECK(!std::filesystem::exists(folder / "x_0000.exr"));
}

TEST_CASE("denoise: a frame without the albedo AOV is refused, naming it", "[render][denoise]") {
  testing::TempFolder folder("denoise-missing");
  write_synthetic_frame(folder / "in_0000.exr", 0, false);
  DenoiseJob job;
  job.input_pattern = (folder / "in_####.exr").string();
  job.output_pattern = (folder / "out_####.png").string();
  std::ostringstream log;
  CHECK_THROWS_AS(run_denoise_job(job, log, false), InputError);
  CHECK_THROWS_WITH(run_denoise_job(job, log, false), Contains("in_0000.exr: albedo: missing"));
}

TEST_CASE("denoise: frames with the diffuse / specular AOVs are filtered with NFOR, others with a-trous", "[render][denoise]") {
  testing::TempFolder folder("denoise-split");
  write_synthetic_frame(folder / "in_0000.exr", 0, true, true);
  write_synthetic_frame(folder / "in_0001.exr", 1, true, false);
  const denoise::StoredFrame stored = denoise::read_stored_frame(folder / "in_0000.exr");
  CHECK(denoise::has_split_aovs(stored.buffer));
  DenoiseJob job;
  job.input_pattern = (folder / "in_####.exr").string();
  job.output_pattern = (folder / "out_####.exr").string();
  std::ostringstream log;
  run_denoise_job(job, log, false);
  CHECK_THAT(log.str(), Contains("nfor on diffuse + specular"));
  CHECK_THAT(log.str(), Contains("atrous on the colour"));
  CHECK_THAT(read_frame_metadata(folder / "out_0000.exr").at("camanim:settings"), Contains("denoise=nfor"));
  CHECK_THAT(read_frame_metadata(folder / "out_0001.exr").at("camanim:settings"), Contains("denoise=atrous"));
}
