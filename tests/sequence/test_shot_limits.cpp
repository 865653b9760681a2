// Hostile shots (issue 13): frame rates and lengths that would overflow a frame
// count, arc lengths that overflow to infinity, and lint on very long paths.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "camanim/anim/timing.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/lint.hpp"
#include "camanim/sequence/shot.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

namespace {

// A gentle helix of `count` look-at keys, one second apart.
std::string helix_path(int count, const std::string& top = "") {
  std::string text = R"({"fps": 24, )" + top + R"( "keyframes": [)";
  for (int i = 0; i < count; ++i) {
    const double angle = 0.05 * i;
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "," + string.
    if (i > 0) text += ",";
    text += R"({"time": )" + std::to_string(i);
    text += R"(, "position": [)" + std::to_string(10 * std::cos(angle)) + ", " + std::to_string(0.01 * i) + ", ";
    text += std::to_string(10 * std::sin(angle)) + R"(], "look_at": [0, )" + std::to_string(0.01 * i) + ", 0]}";
  }
  return text + "]}";
}

}  // namespace

TEST_CASE("shot limits: an fps override beyond 1000 is refused before counting frames", "[unit][hostile]") {
  const CameraPath path = parse_path_text(helix_path(3), "helix.json");
  CHECK_THROWS_WITH(Shot(path, 1e9), Contains("helix.json") && Contains("frames accepted"));
  CHECK_THROWS_AS(Shot(path, 1001.0), InputError);
  CHECK(Shot(path, 1000.0).frame_count() == 2001);
}

TEST_CASE("shot limits: arc length of an overflowing spline ends instead of recursing on NaN", "[unit][hostile]") {
  // Keys at -1e308 and 1e308 (refused by the path reader) once took 86 s here.
  const std::vector<CameraKey> keys{{0.0, {-1e308, 0, 0}, Quat(1, 0, 0, 0), 45.0},
                                    {1.0, {1e308, 0, 0}, Quat(1, 0, 0, 0), 45.0}};
  const CameraTrack track(keys, TrackOptions{});
  const ArcLengthTable table(track.position_segments());
  CHECK_FALSE(std::isfinite(table.total_length()));
}

TEST_CASE("shot limits: lint on 10,000 keys keeps a bounded number of samples", "[unit][hostile][lint]") {
  const CameraPath path = parse_path_text(helix_path(10000), "long.json");
  const auto findings = lint_path(path);
  for (const LintFinding& finding : findings) INFO(finding.item << ": " << finding.message);
  CHECK(findings.empty());
  const CameraPath constant = parse_path_text(helix_path(2000, R"("timing": "constant-speed",)"), "long.json");
  CHECK(lint_path(constant).empty());
}

TEST_CASE("shot: a one-key path is a still of exactly one frame at the key's pose", "[unit][frames]") {
  const CameraPath path = parse_path_text(helix_path(1), "still.json");
  for (const double fps : {1.0, 24.0, 1000.0}) {
    const Shot shot(path, fps);
    REQUIRE(shot.frame_count() == 1);
    const PathSample sample = shot.sample(0);
    CHECK(sample.pose.position == path.keyframes[0].key.position);
    CHECK(std::abs(glm::dot(sample.pose.rotation, path.keyframes[0].key.rotation)) == Approx(1.0).margin(1e-15));
    CHECK(sample.speed == 0.0);
  }
  CHECK(lint_path(path).empty());
}

TEST_CASE("shot: a still with constant-speed timing is one frame at the key, not an internal error", "[unit]") {
  // Found by fuzz_path: the path format accepts constant speed on one key, but the
  // shot's clock threw std::invalid_argument for the zero-length path.
  const CameraPath path = parse_path_text(R"({"fps": 4, "timing": "constant-speed",
      "keyframes": [{"time": 0, "position": [560, 300, 560], "look_at": [0, -40, 0]}]})",
                                          "still.json");
  const Shot shot(path);
  REQUIRE(shot.frame_count() == 1);
  CHECK(shot.sample(0).pose.position == glm::dvec3(560, 300, 560));
}
