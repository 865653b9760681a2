// The one shot pipeline: `render` and `regress` give bit-identical pixels with
// their defaults (pinhole and thin lens), preview review frames are render's
// overlay frames (defocus included), and fingerprints follow meaning, not bytes.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "camanim/base/files.hpp"
#include "camanim/image/linear_image.hpp"
#include "camanim/pipeline/preview_job.hpp"
#include "camanim/pipeline/render_job.hpp"
#include "camanim/pipeline/shot_session.hpp"
#include "camanim/regress/regress.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = CAMANIM_SOURCE_DIR;
const fs::path kScene = kSource / "scenes" / "colonnade.glb";
const fs::path kFlythrough = kSource / "paths" / "flythrough.json";

nlohmann::json read_json(const fs::path& file) { return nlohmann::json::parse(read_input_file(file, "test file")); }

// The fly-through at 160x90, with a thin lens focused at 6 m (a 5 cm aperture
// radius) or with the pinhole.
fs::path small_path(const fs::path& folder, bool thin_lens) {
  nlohmann::json path = read_json(kFlythrough);
  path["resolution"] = {160, 90};
  if (thin_lens) {
    path["aperture_radius"] = 0.05;
    path["focus_distance"] = 6.0;
  }
  const fs::path file = folder / (thin_lens ? "thin_lens.json" : "pinhole.json");
  write_file_atomically(file, path.dump(2));
  return file;
}

// The user's view of the drift: frames rendered by `render` with its defaults
// and used as regress references of a case with the same fields must pass
// with a threshold of 0 (every pixel equal).
RegressRun render_then_regress(const TempFolder& folder, const fs::path& path_file) {
  RenderJob job;
  job.shot.scene_file = kScene;
  job.shot.path_file = path_file;
  job.shot.frames = "60,130,220";
  job.shot.width = 160;
  job.shot.height = 90;
  job.shot.settings.spp = 8;
  job.output.pattern = (folder / "references" / "frame_####.png").string();
  std::ostringstream log, out;
  REQUIRE(run_render_job(job, log, false, out).frames_rendered == 3);

  nlohmann::json manifest = {
      {"cases",
       {{{"name", "same"},
         {"scene", kScene.string()},
         {"path", path_file.string()},
         {"frames", "60,130,220"},
         {"resolution", {160, 90}},
         {"spp", 8},
         {"reference", (folder / "references").string()},
         {"thresholds", {{"fail", 0}, {"fail_percent", 0}, {"warn", 0}}}}}}};
  write_file_atomically(folder / "manifest.json", manifest.dump(2));
  RegressOptions options;
  return run_regress(load_manifest(folder / "manifest.json"), options, log);
}

void check_identical(const RegressRun& run) {
  REQUIRE(run.outcomes.size() == 3);
  for (const Outcome& outcome : run.outcomes) {
    INFO("frame " << outcome.frame << ": " << outcome.message);
    CHECK(outcome.status == OutcomeStatus::pass);
    REQUIRE(outcome.compare);
    CHECK(outcome.compare->max_error == 0.0);
  }
}

LinearImage read_image(const fs::path& file) { return read_linear_image(file); }

double mean_abs_difference(const LinearImage& a, const LinearImage& b) {
  REQUIRE(a.pixels.size() == b.pixels.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
  return sum / static_cast<double>(a.pixels.size());
}

ShotSpec small_spec(const fs::path& path_file) {
  ShotSpec spec;
  spec.scene_file = kScene;
  spec.path_file = path_file;
  spec.width = 32;
  spec.height = 18;
  spec.settings.integrator = Integrator::preview;
  return spec;
}

}  // namespace

TEST_CASE("pipeline: render and regress give bit-identical pixels with their defaults (pinhole)", "[render][slow]") {
  const TempFolder folder("pinhole");
  check_identical(render_then_regress(folder, kFlythrough));
}

TEST_CASE("pipeline: render and regress give bit-identical pixels with their defaults (thin lens)", "[render][slow]") {
  const TempFolder folder("thin_lens");
  check_identical(render_then_regress(folder, small_path(folder.path, true)));
}

TEST_CASE("pipeline: preview review frames of a thin-lens path have render's defocus", "[render]") {
  const TempFolder folder("preview_lens");
  const fs::path lens = small_path(folder.path, true);
  PreviewJob preview;
  preview.shot.scene_file = kScene;
  preview.shot.path_file = lens;
  preview.shot.settings.spp = 2;
  preview.output_dir = folder / "preview";
  preview.views = {OverviewView::top};
  preview.width = 32;
  preview.height = 18;
  preview.contact_sheet = false;
  preview.frames = "130";
  std::ostringstream log, out;
  run_preview_job(preview, log);

  // The same frame from `render --integrator preview --overlay path`, with and without the lens.
  const auto render = [&](const fs::path& path_file, const std::string& name) {
    RenderJob job;
    job.shot.scene_file = kScene;
    job.shot.path_file = path_file;
    job.shot.frames = "130";
    job.shot.settings.integrator = Integrator::preview;
    job.shot.settings.spp = 2;
    job.output.pattern = (folder / name / "frame_####.png").string();
    job.output.overlay_path = true;
    run_render_job(job, log, false, out);
    return read_image(folder / name / "frame_0130.png");
  };
  const LinearImage reviewed = read_image(folder / "preview" / "frame_0130.png");
  const LinearImage rendered = render(lens, "lens");
  const LinearImage pinhole = render(small_path(folder.path, false), "pinhole");
  CHECK(reviewed.width == 160);
  CHECK(mean_abs_difference(reviewed, rendered) == 0.0);
  CHECK(mean_abs_difference(reviewed, pinhole) > 1e-3);  // the lens blurs what the pinhole keeps sharp
}

TEST_CASE("pipeline: a reformatted path or a new description keeps every fingerprint", "[render]") {
  const TempFolder folder("fingerprint_format");
  nlohmann::json path = read_json(kFlythrough);
  path["description"] = "the same shot, described";
  write_file_atomically(folder / "reformatted.json", path.dump(-1) + "\n\n");
  SceneLibrary library;
  std::ostringstream log;
  const ShotSession original(ShotPlan(small_spec(kFlythrough)), library, log);
  const ShotSession reformatted(ShotPlan(small_spec(folder / "reformatted.json")), library, log);
  for (int frame = 0; frame < original.plan().shot().frame_count(); frame += 7)
    CHECK(original.fingerprint(frame) == reformatted.fingerprint(frame));
}

TEST_CASE("pipeline: moving one key changes the fingerprints of the frames whose camera moved, only", "[render]") {
  const TempFolder folder("fingerprint_key");
  nlohmann::json path = read_json(kFlythrough);
  path["timing"] = "keys";  // constant speed would re-time every frame
  write_file_atomically(folder / "keys.json", path.dump(2));
  path["keyframes"][8]["position"][0] = -0.3;  // 10 cm, near the end of the shot
  write_file_atomically(folder / "moved.json", path.dump(2));
  SceneLibrary library;
  std::ostringstream log;
  const ShotSession before(ShotPlan(small_spec(folder / "keys.json")), library, log);
  const ShotSession after(ShotPlan(small_spec(folder / "moved.json")), library, log);
  int changed = 0, kept = 0;
  for (int frame = 0; frame < before.plan().shot().frame_count(); ++frame)
    (before.fingerprint(frame) == after.fingerprint(frame) ? kept : changed) += 1;
  CHECK(changed > 24);
  CHECK(kept > 120);  // the first keys' frames are untouched
  CHECK(before.fingerprint(0) == after.fingerprint(0));
}

TEST_CASE("pipeline: a fingerprint ignores settings its integrator never reads", "[render]") {
  SceneLibrary library;
  std::ostringstream log;
  ShotSpec spec = small_spec(kFlythrough);
  const ShotSession preview(ShotPlan(spec), library, log);
  spec.settings.max_bounces = 9;
  spec.settings.clamp_indirect = 0.0f;
  const ShotSession preview_bounces(ShotPlan(spec), library, log);
  CHECK(preview.fingerprint(3) == preview_bounces.fingerprint(3));
  spec.settings.integrator = Integrator::path;
  const ShotSession path(ShotPlan(spec), library, log);
  spec.settings.max_bounces = 4;
  const ShotSession path_bounces(ShotPlan(spec), library, log);
  CHECK(path.fingerprint(3) != path_bounces.fingerprint(3));
  CHECK(path.fingerprint(3) != preview.fingerprint(3));
  CHECK(library.scenes_loaded() == 1);
  CHECK(library.builds() == 1);
}

TEST_CASE("pipeline: the session's camera carries the path's thin lens", "[render]") {
  const TempFolder folder("lens_camera");
  const ShotPlan plan(small_spec(small_path(folder.path, true)));
  const FrameCamera camera = plan.camera(10);
  CHECK(camera.aperture_radius == 0.05);
  CHECK(camera.focus_distance == 6.0);
  CHECK(camera.width == 32);
}
