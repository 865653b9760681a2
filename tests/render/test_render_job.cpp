// The render pipeline end to end: files written atomically, existing frames kept
// unless asked, stale frames re-rendered, bad input refused before any output.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "camanim/base/errors.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/sequence/render_job.hpp"

using namespace camanim;
namespace fs = std::filesystem;

namespace {

fs::path fresh_directory(const std::string& name) {
  const fs::path directory = fs::temp_directory_path() / ("camanim_test_" + name);
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

RenderJob small_job(const fs::path& out) {
  RenderJob job;
  job.scene_file = std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb";
  job.path_file = std::string(CAMANIM_SOURCE_DIR) + "/paths/flythrough.json";
  job.output_pattern = (out / "frame_####.png").string();
  job.frames = "0,10";
  job.width = 48;
  job.height = 27;
  job.settings.integrator = Integrator::eyelight;
  job.output.write_alpha = false;
  return job;
}

std::size_t file_count(const fs::path& directory) {
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(directory)) ++count;
  return count;
}

}  // namespace

TEST_CASE("render job: writes the frames with pose and fingerprint in the header", "[render-job]") {
  const fs::path out = fresh_directory("job_write");
  std::ostringstream log;
  const RenderReport report = run_render_job(small_job(out), log, false);
  REQUIRE(report.frames_rendered == 2);
  REQUIRE(fs::exists(out / "frame_0000.png"));
  REQUIRE(fs::exists(out / "frame_0010.png"));
  REQUIRE(file_count(out) == 2);  // no temporaries left behind
  const auto metadata = read_frame_metadata(out / "frame_0010.png");
  REQUIRE(metadata.at("camanim:frame") == "10");
  REQUIRE(metadata.count("camanim:fingerprint") == 1);
  REQUIRE(metadata.at("camanim:settings").find("integrator=eyelight") != std::string::npos);
}

TEST_CASE("render job: existing frames are never replaced unasked", "[render-job]") {
  const fs::path out = fresh_directory("job_existing");
  { std::ofstream(out / "frame_0010.png") << "the user's file"; }
  std::ostringstream log;
  REQUIRE_THROWS_AS(run_render_job(small_job(out), log, false), InputError);
  REQUIRE_FALSE(fs::exists(out / "frame_0000.png"));  // refused before rendering anything
  std::ifstream kept(out / "frame_0010.png");
  std::string text;
  std::getline(kept, text);
  REQUIRE(text == "the user's file");
  RenderJob job = small_job(out);
  job.overwrite = true;
  REQUIRE(run_render_job(job, log, false).frames_rendered == 2);
}

TEST_CASE("render job: --skip-existing keeps up-to-date frames and re-renders stale ones", "[render-job]") {
  const fs::path out = fresh_directory("job_skip");
  std::ostringstream log;
  RenderJob job = small_job(out);
  run_render_job(job, log, false);
  job.skip_existing = true;
  RenderReport again = run_render_job(job, log, false);
  REQUIRE(again.frames_skipped == 2);
  REQUIRE(again.frames_rendered == 0);
  job.settings.spp = 2;  // a different setting makes every frame stale
  again = run_render_job(job, log, false);
  REQUIRE(again.frames_rendered == 2);
  job.frames = "0,10,20";
  again = run_render_job(job, log, false);
  REQUIRE(again.frames_skipped == 2);
  REQUIRE(again.frames_rendered == 1);
}

TEST_CASE("render job: bad input is refused before any output", "[render-job]") {
  const fs::path out = fresh_directory("job_bad");
  std::ostringstream log;
  RenderJob job = small_job(out / "sub");
  job.frames = "0-5000";
  REQUIRE_THROWS_AS(run_render_job(job, log, false), InputError);
  job = small_job(out / "sub");
  job.scene_file = std::string(CAMANIM_SOURCE_DIR) + "/tests/cli/data/typo.json";
  REQUIRE_THROWS_AS(run_render_job(job, log, false), InputError);
  job = small_job(out / "sub");
  job.width = 0;
  REQUIRE_THROWS_AS(run_render_job(job, log, false), InputError);
  job = small_job(out / "sub");
  job.output_pattern = (out / "sub" / "frame.png").string();
  REQUIRE_THROWS_AS(run_render_job(job, log, false), InputError);
  job = small_job(out / "sub");
  job.output_pattern = (out / "sub" / "frame_####.bmpx").string();
  REQUIRE_THROWS_AS(run_render_job(job, log, false), InputError);
  REQUIRE_FALSE(fs::exists(out / "sub"));
}

TEST_CASE("render job: an output directory that cannot be created is an output error", "[render-job]") {
  const fs::path out = fresh_directory("job_unwritable");
  { std::ofstream(out / "file") << "x"; }
  RenderJob job = small_job(out / "file" / "frames");
  std::ostringstream log;
  REQUIRE_THROWS_AS(run_render_job(job, log, false), OutputError);
}
