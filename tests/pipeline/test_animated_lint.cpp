// Scene-aware lint on an animated scene: a slab that stands across the path at
// rest but slides out of it in the first second is no collision when the
// animation plays (the default), is one with --animation none, and is one again
// when --scene-time-offset makes the camera meet it before it has moved.
#include <catch2/catch.hpp>

#include <sstream>

#include "camanim/pipeline/scene_lint.hpp"
#include "pipeline/animated_scenes.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using namespace camanim::testing;
namespace fs = std::filesystem;

namespace {

// A 4 m x 4 m x 0.2 m slab at z = 0 across the camera's line (x = 0, z from 5 to
// -5 over 3 s, crossing z = 0 at about 1.5 s), sliding to x = -20 over 0-1 s.
struct SlidingSlab {
  TempFolder folder{"animated_lint"};
  fs::path scene = folder / "slab.gltf";
  CameraPath path = parse_path_text(R"({"fps": 24, "resolution": [160, 90], "keyframes": [
      {"time": 0, "position": [0, 0, 5], "look_at": [0, 0, -10]},
      {"time": 3, "position": [0, 0, -5], "look_at": [0, 0, -10]}]})", "through_slab.json");
  SlidingSlab() {
    GltfBuilder builder = glowing_box_gltf({-2.0f, -2.0f, -0.1f}, {2.0f, 2.0f, 0.1f});
    builder.channel({{"node", 0}, {"path", "translation"}}, {0.0f, 1.0f}, {0.0f, 0.0f, 0.0f, -20.0f, 0.0f, 0.0f}, "VEC3", 3,
                    "LINEAR");
    builder.write(scene);
  }
  SceneLintReport lint(const std::string& animation, double scene_time_offset = 0.0) const {
    SceneLintJob job;
    job.scene_file = scene;
    job.animation = animation;
    job.scene_time_offset = scene_time_offset;
    std::ostringstream log;
    return lint_scene_file(path, job, log);
  }
};

bool has_check(const SceneLintReport& report, const std::string& check) {
  for (const SceneFinding& finding : report.findings)
    if (finding.check == check) return true;
  return false;
}

}  // namespace

TEST_CASE("scene lint: an animated scene is checked as it stands when the camera meets it", "[render][lint][animation]") {
  const SlidingSlab slab;
  SECTION("the slab has slid away by the crossing: no collision") {
    const SceneLintReport report = slab.lint("all");
    CHECK(report.colliding.empty());
    CHECK_FALSE(has_check(report, kCheckCollision));
  }
  SECTION("at rest the slab stands across the path: a collision at the crossing") {
    const SceneLintReport report = slab.lint("none");
    REQUIRE(has_check(report, kCheckCollision));
    REQUIRE(!report.colliding.empty());
    // The crossing is near t = 1.5 s, frame 36 at 24 fps.
    CHECK(report.colliding.front().first <= 37);
    CHECK(report.colliding.back().last >= 35);
  }
  SECTION("the scene 1.45 s behind the path: the slab is still in the way (at x = -1) at the crossing") {
    const SceneLintReport report = slab.lint("all", -1.45);
    CHECK(has_check(report, kCheckCollision));
  }
  SECTION("an unknown animation is refused as render refuses it") {
    CHECK_THROWS_WITH(slab.lint("walk"), Catch::Contains("--animation: no animation 'walk'"));
  }
}
