// `camanim regress` as a library: passing, failing (perturbed path), missing
// references, --update writing exactly what it reports, manifests, pose goldens.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "camanim/base/errors.hpp"
#include "camanim/regress/regress.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = CAMANIM_SOURCE_DIR;


void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Every file under `folder` with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), folder).string()] = read(entry.path());
  return files;
}

// A fast case: the default scene, eyelight, 48x27, 1 spp, three frames, plus a pose golden.
fs::path write_manifest(const fs::path& dir, const fs::path& path_file, const std::string& extra = "") {
  const fs::path manifest = dir / "manifest.json";
  write(manifest, R"({
  "cases": [{
    "name": "small",
    "scene": ")" + (kSource / "scenes/colonnade.glb").string() + R"(",
    "path": ")" + path_file.string() + R"(",
    "frames": "0,100,200",
    "resolution": [48, 27],
    "integrator": "eyelight",
    "spp": 1,
    "reference": "refs",
    "poses": {"golden": "refs/poses.jsonl", "fps": 4}
    )" + extra + R"(
  }]
})");
  return manifest;
}

// The flythrough path with its fourth key moved 10 cm sideways.
fs::path perturbed_path(const fs::path& dir) {
  std::string text = read(kSource / "paths/flythrough.json");
  const std::string key = "\"position\": [-0.4, 1.7, 2.8]";
  REQUIRE(text.find(key) != std::string::npos);
  text.replace(text.find(key), key.size(), "\"position\": [-0.3, 1.7, 2.8]");
  const fs::path file = dir / "perturbed.json";
  write(file, text);
  return file;
}

RegressRun run(const fs::path& manifest, bool update, const fs::path& report = {}) {
  RegressOptions options;
  options.update = update;
  options.report_dir = report;
  std::ostringstream log;
  return run_regress(load_manifest(manifest), options, log);
}

}  // namespace

TEST_CASE("regress: a missing reference fails and nothing is written without --update", "[render][regress]") {
  TempFolder dir("missing");
  const fs::path manifest = write_manifest(dir.path, kSource / "paths/flythrough.json");
  const RegressRun result = run(manifest, false);
  CHECK(result.failures() == 4);  // three frames and the pose golden
  CHECK(result.changed.empty());
  for (const Outcome& o : result.outcomes) {
    CHECK(o.status == OutcomeStatus::missing);
    CHECK_THAT(o.message, Catch::Contains("--update"));
  }
  CHECK_FALSE(fs::exists(dir.path / "refs"));
}

TEST_CASE("regress: --update creates references, then an unchanged case passes", "[render][regress]") {
  TempFolder dir("pass");
  const fs::path manifest = write_manifest(dir.path, kSource / "paths/flythrough.json");
  const RegressRun created = run(manifest, true);
  CHECK(created.failures() == 0);
  REQUIRE(created.changed.size() == 4);
  const auto files = snapshot(dir.path / "refs");
  CHECK(files.size() == 4);
  for (const char* name : {"frame_0000.png", "frame_0100.png", "frame_0200.png", "poses.jsonl"}) {
    CHECK(files.count(name) == 1);
    const fs::path file = dir.path / "refs" / name;
    CHECK(std::count_if(created.changed.begin(), created.changed.end(),
                        [&](const std::string& line) { return line == "created " + file.string() + " (missing)"; }) == 1);
  }
  CHECK(created.bvh_builds == 1);

  const fs::path report = dir.path / "report";
  const RegressRun again = run(manifest, false, report);
  CHECK(again.failures() == 0);
  CHECK(again.changed.empty());
  for (const Outcome& o : again.outcomes) {
    CHECK(o.status == OutcomeStatus::pass);
    if (o.compare) CHECK(o.compare->max_error == 0.0);
  }
  CHECK(snapshot(dir.path / "refs") == files);
  CHECK(fs::exists(report / "small" / "frame_0100.new.png"));
  CHECK(fs::exists(report / "small" / "frame_0100.ref.png"));
  CHECK(fs::exists(report / "small" / "frame_0100.diff.png"));
}

TEST_CASE("regress: a perturbed path fails its frames and poses and leaves references alone", "[render][regress]") {
  TempFolder dir("perturbed");
  const fs::path manifest = write_manifest(dir.path, kSource / "paths/flythrough.json");
  run(manifest, true);
  const auto files = snapshot(dir.path / "refs");

  const fs::path changed = write_manifest(dir.path, perturbed_path(dir.path));
  RegressOptions options;
  options.report_dir = dir.path / "report";
  options.junit_file = dir.path / "junit.xml";
  std::ostringstream log;
  const Manifest loaded = load_manifest(changed);
  const RegressRun result = run_regress(loaded, options, log);
  write_regress_outputs(result, loaded, options);
  std::map<int, OutcomeStatus> status;
  for (const Outcome& o : result.outcomes) status[o.frame] = o.status;
  CHECK(status[-1] == OutcomeStatus::fail);   // poses moved near the key
  CHECK(status[0] == OutcomeStatus::pass);    // the first key did not move
  CHECK(status[100] == OutcomeStatus::fail);  // frame 100 is near the moved key
  CHECK(result.failures() >= 2);
  CHECK(result.changed.empty());
  CHECK(snapshot(dir.path / "refs") == files);

  const std::string junit = read(dir.path / "junit.xml");
  CHECK_THAT(junit, Catch::StartsWith("<?xml"));
  CHECK_THAT(junit, Catch::Contains("<failure"));
  CHECK_THAT(read(dir.path / "report/index.html"), Catch::Contains("small/frame_0100.diff.png"));
}

TEST_CASE("regress: --update writes only what it reports", "[render][regress]") {
  TempFolder dir("update");
  const fs::path manifest = write_manifest(dir.path, kSource / "paths/flythrough.json");
  run(manifest, true);
  const auto before = snapshot(dir.path / "refs");

  // One reference goes missing and one is replaced by a wrong image.
  fs::remove(dir.path / "refs/frame_0000.png");
  fs::copy_file(dir.path / "refs/frame_0200.png", dir.path / "refs/frame_0100.png", fs::copy_options::overwrite_existing);
  const auto damaged = snapshot(dir.path / "refs");

  const RegressRun result = run(manifest, true);
  REQUIRE(result.changed.size() == 2);
  CHECK(result.changed[0] == "created " + (dir.path / "refs/frame_0000.png").string() + " (missing)");
  CHECK_THAT(result.changed[1], Catch::StartsWith("updated " + (dir.path / "refs/frame_0100.png").string() + " (failed: "));
  const auto after = snapshot(dir.path / "refs");
  CHECK(after == before);  // deterministic: the rewritten files equal the originals
  for (const auto& [name, bytes] : after)
    if (name != "frame_0000.png" && name != "frame_0100.png") CHECK(damaged.at(name) == bytes);
}

TEST_CASE("regress: a statistical case passes with another seed and catches a brighter scene", "[render][regress]") {
  TempFolder dir("statistical");
  const std::string statistical = R"(, "statistical": {"batches": 4, "reference_seed": 99}, "integrator": "preview", "spp": 8)";
  const fs::path manifest = write_manifest(dir.path, kSource / "paths/flythrough.json", statistical);
  const RegressRun created = run(manifest, true);
  CHECK(created.failures() == 0);
  CHECK(fs::exists(dir.path / "refs/frame_0100.blocks.json"));
  const RegressRun again = run(manifest, false);
  CHECK(again.failures() == 0);
  for (const Outcome& o : again.outcomes)
    if (o.frame >= 0) {
      REQUIRE(o.statistical);
      CHECK(o.compare->max_error > 0.0);  // different seeds: the pixels differ
    }

  const fs::path brighter = write_manifest(dir.path, kSource / "paths/flythrough.json", statistical + R"(, "environment_intensity": 1.3)");
  const RegressRun failed = run(brighter, false);
  CHECK(failed.failures() == 3);
}

TEST_CASE("regress: manifests are validated with located messages", "[render][regress]") {
  TempFolder dir("manifest");
  const fs::path manifest = write_manifest(dir.path, kSource / "paths/flythrough.json", R"(, "integrater": "path")");
  try {
    load_manifest(manifest);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("cases[0]: unknown field 'integrater' (did you mean 'integrator'?)"));
  }
  write(dir.path / "dup.json", R"({"cases": [{"name": "a", "path": "p.json", "poses": {"golden": "g"}},
                                             {"name": "a", "path": "p.json", "poses": {"golden": "g"}}]})");
  CHECK_THROWS_WITH(load_manifest(dir.path / "dup.json"), Catch::Contains("duplicate case name 'a'"));
  write(dir.path / "defaults.json", R"({"defaults": {"spp": 3, "thresholds": {"fail": 0.5}},
      "cases": [{"name": "a", "path": "p.json", "scene": "s.glb", "thresholds": {"fail_percent": 2}}]})");
  const Manifest m = load_manifest(dir.path / "defaults.json");
  REQUIRE(m.cases.size() == 1);
  CHECK(m.cases[0].shot.settings.spp == 3);
  CHECK(m.cases[0].thresholds.fail == 0.5);
  CHECK(m.cases[0].thresholds.fail_percent == 2.0);
  CHECK(m.cases[0].shot.path_file == (dir.path / "p.json").lexically_normal());
  CHECK(m.cases[0].reference == (dir.path / "a").lexically_normal());
  CHECK_THROWS_WITH(run(dir.path / "defaults.json", false), Catch::Contains("no such file"));
}

TEST_CASE("regress: a case's shutter fields reach its shot, with render's defaults", "[unit][regress][motion]") {
  const Manifest manifest = parse_manifest_text(R"({"cases": [
    {"name": "still", "path": "p.json", "poses": {"golden": "g"}},
    {"name": "blur", "path": "p.json", "poses": {"golden": "g"}, "shutter": 0.5, "shutter_position": "end",
     "shutter_curve": "0,1,1,0", "rolling_shutter": 0.25}]})",
                                                "m.json");
  const ShotSpec defaults;
  CHECK(manifest.cases[0].shot.shutter.open == defaults.shutter.open);
  CHECK_FALSE(manifest.cases[0].shot.shutter.active());
  const ShutterSettings& blur = manifest.cases[1].shot.shutter;
  CHECK(blur.open == 0.5);
  CHECK(blur.position == ShutterPosition::end);
  CHECK(blur.curve.name() == "0,1,1,0");
  CHECK(blur.rolling == 0.25);
  CHECK_THROWS_WITH(parse_manifest_text(R"({"cases": [{"name": "a", "path": "p.json", "poses": {"golden": "g"},
                                                       "shutter_curve": "0,0"}]})",
                                        "m.json"),
                    Catch::Contains("m.json: cases[0].shutter_curve: the weights must not all be zero"));
}
