// Look-at tracking between keys: exact aim at the interpolated target, the
// quaternion spline, and the automatic choice between them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "camanim/base/errors.hpp"
#include "camanim/camera/look_at.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/shot.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

namespace {

// Four keys on an uneven orbit (radius and height vary), all looking at `target`.
std::string orbit_path(const std::string& track, const std::string& target = "[0, 1, 0]",
                       const std::string& last_target = "[0, 1, 0]") {
  return R"({"fps": 24, )" + track + R"( "keyframes": [
    {"time": 0, "position": [10, 2, 0], "look_at": )" + target + R"(},
    {"time": 1, "position": [0, 4, 6], "look_at": )" + target + R"(},
    {"time": 2, "position": [-12, 1, 0], "look_at": )" + target + R"(},
    {"time": 3, "position": [0, 3, -8], "look_at": )" + last_target + "}]}";
}

// The largest angle over the shot between the view direction and the direction to `target`.
double worst_aim_error_degrees(const Shot& shot, const glm::dvec3& target) {
  double worst = 0.0;
  for (int f = 0; f < shot.frame_count(); ++f) {
    const CameraPose pose = shot.sample(f).pose;
    const glm::dvec3 want = glm::normalize(target - pose.position);
    const double cosine = std::clamp(glm::dot(camera_forward(pose.rotation), want), -1.0, 1.0);
    worst = std::max(worst, glm::degrees(std::acos(cosine)));
  }
  return worst;
}

}  // namespace

TEST_CASE("aim: an orbit about one target aims at it exactly by default; the spline drifts", "[unit][aim]") {
  const glm::dvec3 target(0, 1, 0);
  const CameraPath automatic = parse_path_text(orbit_path(""), "orbit.json");
  const CameraPath spline = parse_path_text(orbit_path(R"("track": "spline",)"), "orbit.json");
  CHECK(aims_exactly(automatic));
  CHECK_FALSE(aims_exactly(spline));
  CHECK(worst_aim_error_degrees(Shot(automatic), target) < 1e-5);  // acos resolves ~1e-6 degrees
  CHECK(worst_aim_error_degrees(Shot(spline), target) > 0.1);
}

TEST_CASE("aim: exact passes through the key rotations and stays in the spline's hemisphere", "[unit][aim]") {
  const CameraPath path = parse_path_text(orbit_path(R"("track": "exact",)", "[0, 1, 0]", "[1, 0, 2]"), "moving.json");
  REQUIRE(aims_exactly(path));
  const CameraPath spline = parse_path_text(orbit_path(R"("track": "spline",)", "[0, 1, 0]", "[1, 0, 2]"), "moving.json");
  const Shot shot(path), spline_shot(spline);
  for (int key = 0; key < 4; ++key) {
    const CameraPose pose = shot.sample(24 * key).pose;
    CHECK(std::abs(glm::dot(pose.rotation, path.keyframes[key].key.rotation)) == Approx(1.0).margin(1e-12));
  }
  for (int f = 0; f < shot.frame_count(); ++f)
    CHECK(glm::dot(shot.sample(f).pose.rotation, spline_shot.sample(f).pose.rotation) > 0.0);
}

TEST_CASE("aim: moving targets keep the spline unless exact is asked for", "[unit][aim]") {
  CHECK_FALSE(aims_exactly(parse_path_text(orbit_path("", "[0, 1, 0]", "[1, 0, 2]"), "moving.json")));
  CHECK_THROWS_WITH(parse_path_text(R"({"track": "exact", "keyframes": [
                      {"time": 0, "position": [0,0,0], "look_at": [0,0,-1]},
                      {"time": 1, "position": [1,0,0], "rotation": [0,0,0,1]}]})", "mixed.json"),
                    "mixed.json: track: 'exact' aims at look_at targets, but keyframes[1] has a rotation");
  CHECK_THROWS_WITH(parse_path_text(orbit_path(R"("track": "smooth",)"), "bad.json"),
                    Contains("bad.json: track: unknown value 'smooth'"));
}
