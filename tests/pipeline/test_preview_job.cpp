// `camanim preview` as a library call on the default scene at tiny sizes:
// the files it writes, and bad input (a path outside the view, a path of one
// point, outputs that exist or cannot be written).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "camanim/base/errors.hpp"
#include "camanim/overlay/path_plot.hpp"
#include "camanim/overlay/display_units.hpp"
#include "camanim/pipeline/preview_job.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

PreviewJob small_job(const fs::path& out) {
  PreviewJob job;
  job.shot.scene_file = fs::path(CAMANIM_SOURCE_DIR) / "scenes" / "colonnade.glb";
  job.shot.path_file = fs::path(CAMANIM_SOURCE_DIR) / "paths" / "flythrough.json";
  job.output_dir = out;
  job.width = 96;
  job.height = 54;
  job.shot.settings.spp = 1;
  job.thumbnail_width = 32;
  job.sheet_every = 96;
  return job;
}

fs::path write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

}  // namespace

TEST_CASE("overlay: preview writes the overviews, frame overlays and contact sheet it documents", "[slow][render]") {
  TempFolder dir;
  PreviewJob job = small_job(dir / "out");
  job.frames = "0,100";
  std::ostringstream log;
  const PreviewReport report = run_preview_job(job, log);
  const std::vector<fs::path> expected = {dir / "out" / "overview_top.png", dir / "out" / "overview_side.png",
                                          dir / "out" / "overview_three_quarter.png", dir / "out" / "frame_0000.png",
                                          dir / "out" / "frame_0100.png", dir / "out" / "contact_sheet.png"};
  CHECK(report.files == expected);
  for (const fs::path& file : expected) CHECK(fs::file_size(file) > 0);
  CHECK(report.warnings.empty());

  // Never overwritten unasked: the existing files are an error before any work.
  CHECK_THROWS_WITH(run_preview_job(job, log), Contains("exists; pass --overwrite"));
  job.overwrite = true;
  job.frames.clear();
  job.contact_sheet = false;
  job.views = {OverviewView::top};
  CHECK(run_preview_job(job, log).files.size() == 1);
}

TEST_CASE("overlay: preview warns when the path is entirely outside the view", "[render]") {
  TempFolder dir;
  PreviewJob job = small_job(dir / "out");
  job.contact_sheet = false;
  job.from_look_at = std::pair{glm::dvec3(0.0, 2.0, 30.0), glm::dvec3(0.0, 2.0, 60.0)};  // looking away from the colonnade
  std::ostringstream log;
  const PreviewReport report = run_preview_job(job, log);
  REQUIRE(report.warnings.size() == 1);
  CHECK_THAT(report.warnings[0], Contains("entirely outside the view"));
  CHECK_THAT(log.str(), Contains("camanim: warning: overview_camera"));
  CHECK(fs::exists(dir / "out" / "overview_camera.png"));
}

TEST_CASE("overlay: a path that never moves is drawn as one point, with a warning", "[slow][render]") {
  TempFolder dir;
  const fs::path path_file = write_text(dir / "still.json", R"({"keyframes": [
      {"time": 0, "position": [0, 1.7, 10], "look_at": [0, 1.5, 0]},
      {"time": 2, "position": [0, 1.7, 10], "look_at": [2, 1.5, 0]}]})");
  PreviewJob job = small_job(dir / "out");
  job.shot.path_file = path_file;
  job.frames = std::string(1, '0');  // not = "0": GCC 12 warns (-Wrestrict, a false positive)
  std::ostringstream log;
  const PreviewReport report = run_preview_job(job, log);
  REQUIRE(report.warnings.size() == 1);
  CHECK_THAT(report.warnings[0], Contains("still.json") && Contains("zero length"));
  CHECK(report.files.size() == 5);

  const CameraPath path = load_path_file(path_file);
  const Shot shot(path);
  const PathPlot plot = plot_path(path, shot);
  CHECK(plot.degenerate);
  CHECK(plot.length < 1e-9);
  CHECK(plot.keys.size() == 2);
  CHECK(plot.keys[1].shot_time == Approx(2.0));
}

TEST_CASE("overlay: preview reports outputs it cannot write and bad options", "[render]") {
  TempFolder dir;
  std::ostringstream log;
  SECTION("an output directory below a regular file is an OutputError, before rendering") {
    write_text(dir / "blocker", "not a directory");
    PreviewJob job = small_job(dir / "blocker" / "out");
    CHECK_THROWS_AS(run_preview_job(job, log), OutputError);
  }
  SECTION("a scene camera that does not exist") {
    PreviewJob job = small_job(dir / "out");
    job.scene_camera = 99;
    CHECK_THROWS_WITH(run_preview_job(job, log), Contains("--camera") && Contains("does not exist"));
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  SECTION("a frame list beyond the shot") {
    PreviewJob job = small_job(dir / "out");
    job.frames = "100000";
    CHECK_THROWS_AS(run_preview_job(job, log), InputError);
  }
  SECTION("--from equal to --look-at") {
    PreviewJob job = small_job(dir / "out");
    job.from_look_at = std::pair{glm::dvec3(1.0), glm::dvec3(1.0)};
    CHECK_THROWS_WITH(run_preview_job(job, log), Contains("--look-at"));
  }
}

TEST_CASE("overlay: keys are placed at the shot time the camera passes them", "[render]") {
  // Constant-speed timing moves key passes away from the keys' own times.
  const CameraPath path = load_path_file(fs::path(CAMANIM_SOURCE_DIR) / "paths" / "flythrough.json");
  const Shot shot(path);
  const PathPlot plot = plot_path(path, shot);
  REQUIRE(plot.keys.size() == path.keyframes.size());
  for (const KeyPass& key : plot.keys) {
    const PathSample sample = shot.sample_at_time(shot.track().begin_time() + key.shot_time);
    CHECK(glm::length(sample.pose.position - key.position) < 1e-6);
  }
  CHECK(plot.keys.front().shot_time == Approx(0.0));
  CHECK(plot.keys.back().shot_time == Approx(plot.duration));
}

TEST_CASE("overlay: every overview of a dolly past the engine shows the engine, clear of the caption", "[render][slow]") {
  const fs::path engine = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  if (!fs::exists(engine)) {
    if (std::getenv("CI")) FAIL("assimp-testmodels missing under CI");
    return;
  }
  TempFolder dir;
  PreviewJob job = small_job(dir / "out");
  job.shot.scene_file = engine;
  job.shot.path_file = fs::path(CAMANIM_TEST_DATA) / "overlay" / "data" / "engine_dolly.json";
  job.width = 320;
  job.height = 180;
  job.contact_sheet = false;
  job.units = parse_length_unit("mm");
  std::ostringstream log;
  const PreviewReport report = run_preview_job(job, log);
  CHECK(report.warnings.empty());  // --units given: no hint about millimetres
  REQUIRE(report.cameras.size() == 3);
  REQUIRE_FALSE(report.subject.empty());
  // The engine's bounds (371 x 181 x 140 mm half extents) are the subject.
  CHECK(report.subject.upper.x - report.subject.lower.x > 700.0);
  for (std::size_t v = 0; v < report.cameras.size(); ++v) {
    const FrameCamera& camera = report.cameras[v];
    const OverlayLayout& layout = report.layouts[v];
    INFO("view " << v);
    // The caption is the obstacle at the top left; the subject lies below it and inside the image.
    double caption_bottom = 0.0;
    for (const TextBox& box : layout.obstacles)
      if (box.corner0.y < 0.2 * camera.height) caption_bottom = std::max(caption_bottom, box.corner1.y);
    CHECK(caption_bottom > 0.0);
    for (const glm::dvec3& corner : box_corners(report.subject)) {
      const auto p = project_point(camera, corner);
      REQUIRE(p);
      CHECK(p->pixel.x >= 0.0);
      CHECK(p->pixel.x <= camera.width);
      CHECK(p->pixel.y >= caption_bottom - 0.5);
      CHECK(p->pixel.y <= camera.height);
    }
    for (std::size_t i = 0; i < layout.labels.size(); ++i)
      for (std::size_t j = i + 1; j < layout.labels.size(); ++j) CHECK_FALSE(overlaps(layout.labels[i].box, layout.labels[j].box));
  }

  // Without --units the speeds would read as metres per second: a one-line hint says how to fix it.
  job.units.reset();
  job.overwrite = true;
  job.views = {OverviewView::top};
  const PreviewReport hinted = run_preview_job(job, log);
  REQUIRE(hinted.warnings.size() == 1);
  CHECK_THAT(hinted.warnings[0], Contains("2CylinderEngine.glb") && Contains("--units mm"));
}
