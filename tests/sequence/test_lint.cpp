// `camanim lint` findings: each check fires on a path built to trigger it and
// stays quiet on a smooth path.
#include <catch2/catch.hpp>

#include "camanim/path/path_file.hpp"
#include "camanim/sequence/lint.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

namespace {

std::vector<LintFinding> lint_text(const std::string& text) { return lint_path(parse_path_text(text, "lint.json")); }

bool has_finding(const std::vector<LintFinding>& findings, const std::string& item, const std::string& words) {
  for (const LintFinding& finding : findings)
    if (finding.item == item && finding.message.find(words) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("lint: a smooth orbit has no findings", "[unit][lint]") {
  const auto findings = lint_text(R"({"ends": "loop", "period": 8, "keyframes": [
      {"time": 0, "position": [5, 1, 0], "look_at": [0, 0, 0]},
      {"time": 2, "position": [0, 1, 5], "look_at": [0, 0, 0]},
      {"time": 4, "position": [-5, 1, 0], "look_at": [0, 0, 0]},
      {"time": 6, "position": [0, 1, -5], "look_at": [0, 0, 0]}]})");
  for (const LintFinding& finding : findings) INFO(finding.item << ": " << finding.message);
  REQUIRE(findings.empty());
}

TEST_CASE("lint: consecutive keys more than 120 degrees apart", "[unit][lint]") {
  const auto findings = lint_text(R"({"keyframes": [
      {"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 2, "position": [1, 0, 0], "rotation": [0, 0.8660254037844386, 0, 0.5]},
      {"time": 4, "position": [2, 0, 0], "rotation": [0, 0.8660254037844386, 0, 0.5]}]})");
  REQUIRE(has_finding(findings, "keyframes[0]->keyframes[1]", "turns 120.0 degrees") == false);
  const auto sharper = lint_text(R"({"keyframes": [
      {"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 2, "position": [1, 0, 0], "rotation": [0, 0.9063077870366499, 0, 0.42261826174069944]}]})");
  REQUIRE(has_finding(sharper, "keyframes[0]->keyframes[1]", "turns 130.0 degrees"));
}

TEST_CASE("lint: look-at up within 5 degrees of the view direction", "[unit][lint]") {
  const auto findings = lint_text(R"({"keyframes": [
      {"time": 0, "position": [0, 10, 0.5], "look_at": [0, 0, 0]},
      {"time": 2, "position": [5, 1, 5], "look_at": [0, 0, 0]}]})");
  REQUIRE(has_finding(findings, "keyframes[0].up", "degrees from the view direction"));
  REQUIRE_FALSE(has_finding(findings, "keyframes[1].up", "degrees"));
}

TEST_CASE("lint: speed spikes name the segment", "[unit][lint]") {
  // Five metres in a tenth of a second between slow segments.
  const auto findings = lint_text(R"({"keyframes": [
      {"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 4, "position": [1, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 4.1, "position": [6, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 8, "position": [7, 0, 0], "rotation": [0, 0, 0, 1]}]})");
  REQUIRE(has_finding(findings, "keyframes[1]->keyframes[2]", "speed spikes"));
}

TEST_CASE("lint: angular speed spikes", "[unit][lint]") {
  const auto findings = lint_text(R"({"keyframes": [
      {"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 4, "position": [1, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 4.2, "position": [1.05, 0, 0], "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476]},
      {"time": 8, "position": [2, 0, 0], "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476]}]})");
  REQUIRE(has_finding(findings, "keyframes[1]->keyframes[2]", "angular speed spikes"));
}

TEST_CASE("lint: overshoot beyond the keys' bounding box", "[unit][lint]") {
  // A slow hairpin: Catmull-Rom swings well past the box around the turn.
  const auto findings = lint_text(R"({"ends": "reflect", "keyframes": [
      {"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 1, "position": [10, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 3, "position": [10, 0, 0.5], "rotation": [0, 0, 0, 1]},
      {"time": 4, "position": [0, 0, 0.5], "rotation": [0, 0, 0, 1]}]})");
  bool overshoot = false;
  for (const LintFinding& finding : findings) overshoot |= finding.message.find("overshoots") != std::string::npos;
  REQUIRE(overshoot);
}
