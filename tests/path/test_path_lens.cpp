// Lens keys in path files: focus_distance, aperture_radius and f_stop per key
// on monotone splines, focus "look_at" and "auto", and one-line errors that
// name the file and the item.
#include <catch2/catch.hpp>

#include <cmath>

#include "camanim/base/errors.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/lint.hpp"
#include "camanim/sequence/shot.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

namespace {

// Three look-at keys along +X, 4 m from their targets, with `top` in the top
// level and `key1` in the middle key.
std::string lens_path(const std::string& top, const std::string& key0 = "", const std::string& key1 = "",
                      const std::string& key2 = "") {
  return R"({"fps": 10, )" + top + R"( "keyframes": [
    {"time": 0, "position": [0, 1, 4], "look_at": [0, 1, 0])" + key0 + R"(},
    {"time": 1, "position": [2, 1, 4], "look_at": [2, 1, 0])" + key1 + R"(},
    {"time": 2, "position": [4, 1, 4], "look_at": [4, 1, 0])" + key2 + R"(}]})";
}

void require_lens_error(const std::string& text, const std::string& item, const std::string& problem) {
  try {
    parse_path_text(text, "lens.json");
    FAIL("no error for: " << text);
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find('\n') == std::string::npos);
    CHECK_THAT(message, Contains("lens.json: " + item + ": "));
    CHECK_THAT(message, Contains(problem));
  }
}

}  // namespace

TEST_CASE("lens keys: bad lens fields are refused with one line naming the file and the item", "[unit][path][lens]") {
  require_lens_error(lens_path(R"("aperture_radius": 0.1,)", "", R"(, "focus_distance": -1)"), "keyframes[1].focus_distance",
                     "at least 1e-06 metres");
  require_lens_error(lens_path(R"("focus_distance": 3,)", "", R"(, "aperture_radius": -0.01)"), "keyframes[1].aperture_radius",
                     ">= 0 metres");
  require_lens_error(lens_path(R"("focus_distance": 3,)", "", R"(, "f_stop": 0)"), "keyframes[1].f_stop", "must be in [0.5");
  require_lens_error(lens_path(R"("focus_distance": 3, "aperture_radius": 0.01,)", "", R"(, "f_stop": 2.8)"),
                     "keyframes[1].f_stop", "not both");
  require_lens_error(lens_path("", R"(, "aperture_radius": 0.01)"), "focus_distance", "must be > 0");
  require_lens_error(lens_path(R"("focus": "look_at", "aperture_radius": 0.01,)", "", R"(, "focus_distance": 2)"),
                     "keyframes[1].focus_distance", "not used with focus 'look_at'");
  require_lens_error(lens_path(R"("focus": "sharp",)"), "focus", "unknown value 'sharp'");
  require_lens_error(lens_path(R"("focus_distance": 3,)", "", R"(, "focus_distanse": 2)"), "keyframes[1]", "focus_distance");
  require_lens_error(R"({"focus": "look_at", "aperture_radius": 0.01, "keyframes": [
    {"time": 0, "position": [0, 1, 4], "look_at": [0, 1, 0]},
    {"time": 1, "position": [2, 1, 4], "rotation": [0, 0, 0, 1]}]})",
                     "keyframes[1]", "needs look_at");
}

TEST_CASE("lens keys: focus and aperture follow monotone splines through the keys that give them", "[unit][path][lens]") {
  const CameraPath path = parse_path_text(
      lens_path(R"("aperture_radius": 0.02,)", R"(, "focus_distance": 2)", R"(, "focus_distance": 8, "aperture_radius": 0.05)",
                R"(, "focus_distance": 8.5)"),
      "lens.json");
  const Shot shot(path);
  // Keys are interpolated; the other key's aperture is the path's.
  CHECK(shot.sample(0).lens.focus_distance == Approx(2.0));
  CHECK(shot.sample(10).lens.focus_distance == Approx(8.0));
  CHECK(shot.sample(20).lens.focus_distance == Approx(8.5));
  CHECK(shot.sample(0).lens.aperture_radius == Approx(0.05));  // the only key's value holds throughout
  // A pull from 2 to 8 m settles on 8 without passing it, and never dips below 2.
  double previous = 0.0;
  for (int frame = 0; frame <= 20; ++frame) {
    const double focus = shot.sample(frame).lens.focus_distance;
    CHECK(focus >= previous - 1e-12);
    CHECK(focus <= 8.5 + 1e-12);
    previous = focus;
  }
  // Catmull-Rom would overshoot here: 2 -> 8 -> 8.5 has a velocity at key 1 well past the second secant's.
  for (double t = 1.0; t <= 2.0; t += 0.05) CHECK(shot.sample_at_time(t).lens.focus_distance <= 8.5 + 1e-12);
}

TEST_CASE("lens keys: f_stop gives the aperture from the focal length of a 24 mm high sensor", "[unit][path][lens]") {
  const CameraPath path = parse_path_text(lens_path(R"("focus_distance": 4, "vfov": 40,)", R"(, "f_stop": 2)", "", R"(, "f_stop": 8)"),
                                          "lens.json");
  const Shot shot(path);
  const double focal = 0.012 / std::tan(glm::radians(20.0));  // 33 mm
  CHECK(shot.sample(0).lens.aperture_radius == Approx(focal / 4.0));
  CHECK(shot.sample(20).lens.aperture_radius == Approx(focal / 16.0));
}

TEST_CASE("lens keys: focus look_at tracks the target's depth, and lint warns when it is behind the camera", "[unit][path][lens]") {
  const CameraPath path = parse_path_text(lens_path(R"("focus": "look_at", "aperture_radius": 0.01,)"), "lens.json");
  const Shot shot(path);
  for (const int frame : {0, 5, 10, 15, 20}) CHECK(shot.sample(frame).lens.focus_distance == Approx(4.0).epsilon(1e-6));
  for (const LintFinding& finding : lint_path(path)) CHECK(finding.item != "focus");

  // Every key looks down -Z, but the targets' spline overshoots the middle key
  // (0 -> 3.8 -> -10 m in z) and passes the camera at z = 3.9 just before it.
  const CameraPath behind = parse_path_text(R"({"fps": 20, "focus": "look_at", "aperture_radius": 0.01, "track": "spline", "keyframes": [
    {"time": 0, "position": [0, 1, 4], "look_at": [0, 1, 0]},
    {"time": 1, "position": [0, 1, 3.9], "look_at": [0, 1, 3.8]},
    {"time": 2, "position": [0, 1, 3.8], "look_at": [0, 1, -10]}]})",
                                            "behind.json");
  bool warned = false;
  for (const LintFinding& finding : lint_path(behind))
    if (finding.item == "focus") {
      warned = true;
      CHECK_THAT(finding.message, Contains("behind the camera"));
      CHECK_THAT(finding.message, Contains("frames "));
    }
  CHECK(warned);
}

TEST_CASE("lens keys: a path without lens keys keeps its lens bit for bit", "[unit][path][lens]") {
  const CameraPath path = parse_path_text(lens_path(R"("aperture_radius": 0.05, "focus_distance": 6,)"), "lens.json");
  const Shot shot(path);
  CHECK(shot.sample(7).lens.aperture_radius == 0.05);
  CHECK(shot.sample(7).lens.focus_distance == 6.0);
  const CameraPath pinhole = parse_path_text(lens_path(""), "lens.json");
  CHECK(Shot(pinhole).sample(3).lens.aperture_radius == 0.0);
  CHECK(Shot(pinhole).sample(3).lens.focus_distance == 0.0);
}
