// `camanim status` as a library call, and the fingerprint of meaning end to
// end: a reformatted path file, a new description or a trailing newline keep
// every frame done; moving one key makes exactly the moved frames stale, and
// --skip-existing then re-renders those and no others.
#include <catch2/catch.hpp>

#include <chrono>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "camanim/base/files.hpp"
#include "camanim/pipeline/render_job.hpp"
#include "camanim/pipeline/shot_fingerprint.hpp"
#include "camanim/pipeline/shot_session.hpp"
#include "camanim/pipeline/shot_status.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = CAMANIM_SOURCE_DIR;

nlohmann::json read_json(const fs::path& file) { return nlohmann::json::parse(read_input_file(file, "test file")); }

// The fly-through timed by its keys (constant speed would re-time every frame
// when one key moves), every 12th frame at 32x18 with the eyelight integrator.
RenderJob small_job(const fs::path& path_file, const fs::path& out) {
  RenderJob job;
  job.shot.scene_file = kSource / "scenes" / "colonnade.glb";
  job.shot.path_file = path_file;
  job.shot.frames = "0-288:12";
  job.shot.width = 32;
  job.shot.height = 18;
  job.shot.settings.integrator = Integrator::eyelight;
  job.output.pattern = (out / "frame_####.png").string();
  return job;
}

ShotStatus status_of(const RenderJob& job, double timeout = 60.0) {
  return shot_status(ShotPlan(job.shot), job.output, timeout);
}

RenderReport run(const RenderJob& job) {
  std::ostringstream log, out;
  return run_render_job(job, log, false, out);
}

}  // namespace

TEST_CASE("status: done, missing, stale, claimed and abandoned frames", "[render][farm]") {
  const TempFolder folder("status_states");
  nlohmann::json path = read_json(kSource / "paths" / "flythrough.json");
  write_file_atomically(folder / "path.json", path.dump(2));
  RenderJob job = small_job(folder / "path.json", folder / "out");
  job.shot.frames = "0-4";
  CHECK(status_of(job).count(FrameState::missing) == 5);
  CHECK_FALSE(status_of(job).complete());
  REQUIRE(run(job).frames_rendered == 5);
  ShotStatus status = status_of(job);
  CHECK(status.complete());
  CHECK(status.count(FrameState::done) == 5);
  CHECK(status.not_done().empty());

  fs::remove(folder / "out" / "frame_0001.png");
  std::ofstream(folder / "out" / "frame_0002.png.claim")
      << "camanim frame claim\nhost elsewhere\npid 7\nprocess_start 1\nsince 1700000000\n";
  std::ofstream(folder / "out" / "frame_0001.png.claim")
      << "camanim frame claim\nhost elsewhere\npid 8\nprocess_start 1\nsince 1700000000\n";
  fs::last_write_time(folder / "out" / "frame_0001.png.claim", fs::file_time_type::clock::now() - std::chrono::hours(1));
  status = status_of(job);
  CHECK(status.frames[1].state == FrameState::abandoned);
  CHECK(status.frames[2].state == FrameState::done);  // a claim beside a finished frame changes nothing
  REQUIRE(status.frames[1].claim);
  CHECK(status.frames[1].claim->owner.name() == "elsewhere:8");
  fs::remove(folder / "out" / "frame_0002.png");
  status = status_of(job);
  CHECK(status.frames[2].state == FrameState::claimed);
  CHECK(format_frame_list(status.not_done()) == "1-2");

  job.shot.settings.spp = 3;  // other settings: every frame on disk is stale
  status = status_of(job);
  CHECK(status.count(FrameState::stale) == 3);
  CHECK(status.count(FrameState::claimed) + status.count(FrameState::abandoned) == 2);
}

TEST_CASE("status: the light fingerprint equals the loaded session's", "[render][farm]") {
  RenderJob job = small_job(kSource / "paths" / "flythrough.json", "unused");
  job.output.overlay_path = true;
  const ShotPlan plan(job.shot);
  const ShotFingerprints light(plan, "overlay=path");
  SceneLibrary library;
  std::ostringstream log;
  const ShotSession session(ShotPlan(job.shot), library, log);
  for (const int frame : {0, 100, 288}) CHECK(light.of(frame) == session.fingerprint(frame, "overlay=path"));
  CHECK(light.of(0) != session.fingerprint(0));
}

TEST_CASE("fingerprints: reformatting the path keeps every frame; moving a key re-renders only moved frames",
          "[render][farm]") {
  const TempFolder folder("status_meaning");
  nlohmann::json path = read_json(kSource / "paths" / "flythrough.json");
  path["timing"] = "keys";
  write_file_atomically(folder / "path.json", path.dump(2));
  RenderJob job = small_job(folder / "path.json", folder / "out");
  job.output.skip_existing = true;
  REQUIRE(run(job).frames_rendered == 25);

  // The same values, other bytes: one line, a description, a trailing newline.
  nlohmann::json described = path;
  described["description"] = "the fly-through, described at last";
  write_file_atomically(folder / "path.json", described.dump() + "\n\n");
  CHECK(status_of(job).complete());
  CHECK(run(job).frames_rendered == 0);

  // One key 10 cm to the side, near the end: the early frames keep their cameras.
  described["keyframes"][8]["position"][0] = -0.3;
  write_file_atomically(folder / "path.json", described.dump(4));
  const ShotStatus moved = status_of(job);
  const int stale = moved.count(FrameState::stale);
  CHECK(stale > 0);
  CHECK(moved.count(FrameState::done) > 12);
  CHECK(moved.frames.front().state == FrameState::done);
  CHECK(moved.count(FrameState::done) + stale == 25);
  const RenderReport again = run(job);
  CHECK(again.frames_rendered == stale);
  CHECK(again.frames_skipped == 25 - stale);
  CHECK(status_of(job).complete());
}

TEST_CASE("fingerprints: a retimed still camera re-renders frames of an animated scene, not of a scene at rest",
          "[unit][farm]") {
  const TempFolder folder("status_retimed");
  const auto still = [&](double start, const char* name) {
    nlohmann::json path = {{"fps", 24}, {"resolution", {32, 18}}, {"vfov", 45},
                           {"keyframes", {{{"time", start}, {"position", {0, 1, 5}}, {"look_at", {0, 0, 0}}},
                                          {{"time", start + 1}, {"position", {0, 1, 5}}, {"look_at", {0, 0, 0}}}}}};
    write_file_atomically(folder / name, path.dump());
    return folder / name;
  };
  const auto fingerprint = [](const fs::path& path_file, const char* animation) {
    ShotSpec spec;
    spec.scene_file = kSource / "scenes" / "colonnade.glb";
    spec.path_file = path_file;
    spec.animation = animation;
    const ShotPlan plan(spec);
    return ShotFingerprints(plan, "", "content").of(0);
  };
  const fs::path early = still(0.0, "early.json"), late = still(5.0, "late.json");
  // Frame 0 has the same camera in both; an animated scene is 5 s further on.
  CHECK(fingerprint(early, "all") != fingerprint(late, "all"));
  CHECK(fingerprint(early, "none") == fingerprint(late, "none"));
}

TEST_CASE("render --claim: frames claimed by a live worker are left to it, abandoned ones taken over", "[render][farm]") {
  const TempFolder folder("claim_render");
  RenderJob job = small_job(kSource / "paths" / "flythrough.json", folder / "out");
  job.shot.frames = "0-3";
  job.claim = true;
  job.claim_timeout_seconds = 60.0;
  fs::create_directories(folder / "out");
  const auto plant = [&](const std::string& name, std::chrono::seconds age) {
    std::ofstream(folder / "out" / name) << "camanim frame claim\nhost elsewhere\npid 9\nprocess_start 1\nsince 1700000000\n";
    fs::last_write_time(folder / "out" / name, fs::file_time_type::clock::now() - age);
  };
  plant("frame_0001.png.claim", std::chrono::seconds(2));     // a worker busy with frame 1
  plant("frame_0002.png.claim", std::chrono::seconds(3600));  // a worker that died on frame 2
  std::ostringstream log, out;
  const RenderReport report = run_render_job(job, log, false, out);
  INFO(log.str());
  CHECK(report.frames_rendered == 3);
  CHECK(report.frames_claimed_elsewhere == 1);
  CHECK(report.claims_taken_over == 1);
  CHECK(log.str().find("frame 0001: claimed by elsewhere:9") != std::string::npos);
  CHECK(log.str().find("frame 0002: taking over from elsewhere:9") != std::string::npos);
  CHECK_FALSE(fs::exists(folder / "out" / "frame_0001.png"));
  CHECK(fs::exists(folder / "out" / "frame_0002.png"));
  CHECK_FALSE(fs::exists(folder / "out" / "frame_0002.png.claim"));
  CHECK_FALSE(fs::exists(folder / "out" / "frame_0002.png.claim.1"));
  CHECK(fs::exists(folder / "out" / "frame_0001.png.claim"));  // the live claim stays
  const ShotStatus status = status_of(job);
  CHECK(status.count(FrameState::done) == 3);
  CHECK(status.count(FrameState::claimed) == 1);
}
