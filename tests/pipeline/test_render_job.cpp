// The render pipeline end to end: files written atomically, existing frames kept
// unless asked, stale frames re-rendered, bad input refused before any output.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <cstdlib>

#include "camanim/base/errors.hpp"
#include "camanim/image/frame_output.hpp"
#include "camanim/pipeline/render_job.hpp"
#include "camanim/video/program.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
using camanim::testing::entries_in;
namespace fs = std::filesystem;

namespace {

RenderJob small_job(const fs::path& out) {
  RenderJob job;
  job.shot.scene_file = std::string(CAMANIM_SOURCE_DIR) + "/scenes/colonnade.glb";
  job.shot.path_file = std::string(CAMANIM_SOURCE_DIR) + "/paths/flythrough.json";
  job.output.pattern = (out / "frame_####.png").string();
  job.shot.frames = "0,10";
  job.shot.width = 48;
  job.shot.height = 27;
  job.shot.settings.integrator = Integrator::eyelight;
  return job;
}

RenderReport run(const RenderJob& job) {
  std::ostringstream log, out;
  return run_render_job(job, log, false, out);
}


}  // namespace

TEST_CASE("render job: writes the frames with pose and fingerprint in the header", "[render][render-job]") {
  const TempFolder folder("job_write");
  const fs::path out = folder.path;
  const RenderReport report = run(small_job(out));
  REQUIRE(report.frames_rendered == 2);
  REQUIRE(fs::exists(out / "frame_0000.png"));
  REQUIRE(fs::exists(out / "frame_0010.png"));
  REQUIRE(entries_in(out) == 2);  // no temporaries left behind
  const auto metadata = read_frame_metadata(out / "frame_0010.png");
  REQUIRE(metadata.at("camanim:frame") == "10");
  REQUIRE(metadata.count("camanim:fingerprint") == 1);
  REQUIRE(metadata.at("camanim:settings").find("integrator=eyelight") != std::string::npos);
}

TEST_CASE("render job: existing frames are never replaced unasked", "[render][render-job]") {
  const TempFolder folder("job_existing");
  const fs::path out = folder.path;
  { std::ofstream(out / "frame_0010.png") << "the user's file"; }
  REQUIRE_THROWS_AS(run(small_job(out)), InputError);
  REQUIRE_FALSE(fs::exists(out / "frame_0000.png"));  // refused before rendering anything
  std::ifstream kept(out / "frame_0010.png");
  std::string text;
  std::getline(kept, text);
  REQUIRE(text == "the user's file");
  RenderJob job = small_job(out);
  job.output.overwrite = true;
  REQUIRE(run(job).frames_rendered == 2);
}

TEST_CASE("render job: --skip-existing keeps up-to-date frames and re-renders stale ones", "[render][render-job]") {
  const TempFolder folder("job_skip");
  const fs::path out = folder.path;
  RenderJob job = small_job(out);
  run(job);
  job.output.skip_existing = true;
  RenderReport again = run(job);
  REQUIRE(again.frames_skipped == 2);
  REQUIRE(again.frames_rendered == 0);
  job.shot.settings.spp = 2;  // a different setting makes every frame stale
  again = run(job);
  REQUIRE(again.frames_rendered == 2);
  job.shot.frames = "0,10,20";
  again = run(job);
  REQUIRE(again.frames_skipped == 2);
  REQUIRE(again.frames_rendered == 1);
}

TEST_CASE("render job: bad input is refused before any output", "[render][render-job]") {
  const TempFolder folder("job_bad");
  const fs::path out = folder.path;
  RenderJob job = small_job(out / "sub");
  job.shot.frames = "0-5000";
  REQUIRE_THROWS_AS(run(job), InputError);
  job = small_job(out / "sub");
  job.shot.scene_file = std::string(CAMANIM_SOURCE_DIR) + "/tests/cli/data/typo.json";
  REQUIRE_THROWS_AS(run(job), InputError);
  job = small_job(out / "sub");
  job.shot.width = 0;
  REQUIRE_THROWS_AS(run(job), InputError);
  job = small_job(out / "sub");
  job.output.pattern = (out / "sub" / "frame.png").string();
  REQUIRE_THROWS_AS(run(job), InputError);
  job = small_job(out / "sub");
  job.output.pattern = (out / "sub" / "frame_####.bmpx").string();
  REQUIRE_THROWS_AS(run(job), InputError);
  REQUIRE_FALSE(fs::exists(out / "sub"));
}

TEST_CASE("render job: an output directory that cannot be created is an output error", "[render][render-job]") {
  const TempFolder folder("job_unwritable");
  const fs::path out = folder.path;
  { std::ofstream(out / "file") << "x"; }
  RenderJob job = small_job(out / "file" / "frames");
  REQUIRE_THROWS_AS(run(job), OutputError);
}

TEST_CASE("render job: --video encodes every frame of the list once all are on disk", "[render][render-job][video]") {
  if (!find_program("ffmpeg")) {
    if (std::getenv("CI")) FAIL("ffmpeg missing under CI");
    return;
  }
  const TempFolder folder("job_video");
  const fs::path out = folder.path;
  RenderJob job = small_job(out / "frames");
  job.shot.frames = "0-2";
  job.video = VideoOptions{};
  job.video->output = out / "shot.mp4";
  const RenderReport report = run(job);
  CHECK(report.frames_rendered == 3);
  REQUIRE(fs::exists(out / "shot.mp4"));
  CHECK(entries_in(out) == 2);  // frames/ and the video, no temporaries
  CHECK(read_frame_metadata(out / "frames/frame_0000.png").at("camanim:fps") == "24");

  // The video is checked before the scene loads: an existing one is refused.
  job.output.skip_existing = true;
  CHECK_THROWS_WITH(run(job), Catch::Contains("shot.mp4: exists; pass --overwrite"));
  job.video->output = out / "frames.exr.mp4";
  job.output.pattern = (out / "linear/frame_####.exr").string();
  CHECK_THROWS_WITH(run(job), Catch::Contains("frames are linear"));
  CHECK_FALSE(fs::exists(out / "linear"));
}
