// `camanim lint PATH [--scene SCENE]`: reports suspicious moves in a camera path,
// and with a scene, where the camera meets the scene's geometry.
#include <cstdio>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/cli_common.hpp"
#include "app/commands.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/sequence/lint.hpp"
#if CAMANIM_RENDERING
#include "camanim/pipeline/scene_lint.hpp"
#endif

namespace camanim::app {

namespace {

struct LintOptions {
  std::string path_file;
  bool json = false;
#if CAMANIM_RENDERING
  SceneLintJob scene;
#endif
};

// One finding as text or JSON: the path checks give no frames.
struct Reported {
  std::string check;  // "path" for the path checks
  std::string item;
  std::string message;
  std::optional<FrameSpan> frames;
  double begin_time = 0.0, end_time = 0.0;
  int nearest_key = -1;
};

#if CAMANIM_RENDERING
std::string fixed_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", seconds);
  return text;
}
#endif

nlohmann::json lint_json(const CameraPath& path, const std::string& scene, const std::vector<Reported>& findings) {
  nlohmann::json list = nlohmann::json::array();
  for (const Reported& finding : findings) {
    nlohmann::json entry = {{"check", finding.check}, {"item", finding.item}, {"message", finding.message}};
    if (finding.frames) {
      entry["frames"] = {finding.frames->first, finding.frames->last};
      entry["time"] = {finding.begin_time, finding.end_time};
      entry["nearest_key"] = finding.nearest_key >= 0 ? nlohmann::json(finding.nearest_key) : nlohmann::json(nullptr);
    }
    list.push_back(std::move(entry));
  }
  return {{"path", path.source},
          {"scene", scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(scene)},
          {"keyframes", path.keyframes.size()},
          {"ok", findings.empty()},
          {"findings", std::move(list)}};
}

int run_lint(const LintOptions& options) {
  const CameraPath path = load_path_file(options.path_file);
  print_warnings(path.warnings);
  std::vector<Reported> findings;
  for (const LintFinding& finding : lint_path(path)) {
    Reported& reported = findings.emplace_back();
    reported.check = "path";
    reported.item = finding.item;
    reported.message = finding.message;
  }
  std::string scene;
#if CAMANIM_RENDERING
  if (!options.scene.scene_file.empty()) {
    scene = options.scene.scene_file.string();
    const SceneLintReport report = lint_scene_file(path, options.scene, std::cerr);
    std::cerr << "camanim: lint: " << scene << ": " << report.rays << " rays in " << fixed_seconds(report.seconds)
              << " (scene load and BVH " << fixed_seconds(report.load_seconds) << ")\n";
    for (const SceneFinding& finding : report.findings)
      findings.push_back({.check = finding.check,
                          .item = finding.item,
                          .message = finding.message,
                          .frames = finding.frames,
                          .begin_time = finding.begin_time,
                          .end_time = finding.end_time,
                          .nearest_key = finding.nearest_key});
  }
#endif
  if (options.json) {
    std::cout << lint_json(path, scene, findings).dump(2) << '\n';
  } else {
    for (const Reported& finding : findings) std::cout << path.source << ": " << finding.item << ": " << finding.message << '\n';
    if (findings.empty()) {
      std::cout << path.source << ": ok (" << path.keyframes.size() << " keyframes";
      if (!scene.empty()) std::cout << ", in " << scene;
      std::cout << ")\n";
    } else {
      std::cout << path.source << ": " << findings.size() << " finding" << (findings.size() == 1 ? "" : "s") << '\n';
    }
  }
  return static_cast<int>(findings.empty() ? ExitCode::ok : ExitCode::check_failed);
}

}  // namespace

void add_lint_command(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<LintOptions>();
  CLI::App* command = app.add_subcommand("lint", "Check a camera path for sharp turns, spikes and overshoot, and against a scene");
  command->add_option("PATH", options->path_file, "Camera path file (JSON)")->required();
  command->add_flag("--json", options->json, "Print one JSON object: the findings with their check, frames, times and nearest key");
  std::string scene_footer;
#if CAMANIM_RENDERING
  SceneLintJob& scene = options->scene;
  command->add_option("--scene", scene.scene_file, "glTF 2.0 scene the path is shot in: also check the path against it");
  command->add_option("--camera-radius", scene.limits.camera_radius, "The camera as a sphere of this radius, for collisions (world units)")
      ->capture_default_str();
  command->add_option("--near-clearance", scene.limits.near_clearance, "Report geometry in view closer than this (world units)")
      ->capture_default_str();
  command->add_option("--min-coverage", scene.limits.min_coverage, "Report views where geometry covers less than this fraction")
      ->capture_default_str();
  command->add_option("--gltf-scene", scene.scene_index, "glTF scene index (default: the file's default scene)");
  command->add_flag("--lenient", scene.lenient, "Load the scene with missing textures (warn instead of failing)");
  command->add_flag("--allow-outside-uris", scene.allow_outside_uris, "Let the scene's buffers and images lie outside its folder");
  command->add_option("--animation", scene.animation,
                      "The scene's node animation the checks see, as render's --animation: all (the default), none "
                      "(the rest pose), or one animation's name or index")
      ->capture_default_str();
  command->add_option("--scene-time-offset", scene.scene_time_offset,
                      "Seconds added to the path's time to get the scene animation's time, as render's")
      ->check(CLI::Range(-1e9, 1e9));
  scene_footer =
      "\nWith --scene, Embree rays also report (merged into frame ranges, with times and the nearest key): frames "
      "with the camera inside closed geometry; moves between frames whose swept sphere (--camera-radius) touches "
      "geometry; keys inside closed geometry; geometry in view closer than --near-clearance; views where geometry "
      "covers less than --min-coverage. An animated scene is checked as it stands at each frame's time (a move, as at its "
      "first frame) and each key's. See docs/lint.md.";
#endif
  command->footer(
      "Checks: consecutive keys more than 120 degrees apart; look-at up vectors within 5 degrees of the "
      "view direction; speed or angular-speed spikes (over 3x the median); samples leaving the keys' "
      "bounding box by more than 10% of its size; vfov leaving (0, 180)." + scene_footer +
      "\nExit codes: 0 clean, 1 findings, 2 bad input.");
  command->callback([options, &action] {
    action = [options] { return run_lint(*options); };
  });
}

}  // namespace camanim::app
