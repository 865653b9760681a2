// Path files: a valid file reads back exactly, and every kind of bad input is
// refused with one line naming the file, the item and the problem.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <string>

#include "camanim/base/errors.hpp"
#include "camanim/camera/look_at.hpp"
#include "camanim/path/path_file.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

namespace {

// Two look-at keys, with `extra` spliced into the top level and `key_extra` into key 1.
std::string path_text(const std::string& extra = "", const std::string& key_extra = "",
                      const std::string& keys_extra = "") {
  return R"({"fps": 10, )" + extra + R"( "keyframes": [
    {"time": 0, "position": [0, 1, 5], "look_at": [0, 1, 0]},
    {"time": 2, "position": [4, 1, 5], "look_at": [0, 1, 0])" + key_extra + R"(})" + keys_extra + "]}";
}

// Two keys given as raw JSON members, with `top` spliced into the top level.
std::string two_keys(const std::string& first, const std::string& second, const std::string& top = "") {
  return R"({"fps": 24, )" + top + R"( "keyframes": [{)" + first + "}, {" + second + "}]}";
}

void require_error(const std::string& text, const std::string& item, const std::string& problem) {
  try {
    parse_path_text(text, "bad.json");
    FAIL("no error for: " << text);
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    REQUIRE(message.find('\n') == std::string::npos);
    REQUIRE_THAT(message, Contains("bad.json: "));
    REQUIRE_THAT(message, Contains(item));
    REQUIRE_THAT(message, Contains(problem));
  }
}

}  // namespace

TEST_CASE("path file: a valid file is read with defaults", "[unit][path]") {
  const CameraPath path = parse_path_text(path_text(), "ok.json");
  REQUIRE(path.fps == 10.0);
  REQUIRE(path.width == 1280);
  REQUIRE(path.height == 720);
  REQUIRE(path.track.ends == EndCondition::clamp);
  REQUIRE(path.timing.mode == TimingMode::keys);
  REQUIRE(path.keyframes.size() == 2);
  REQUIRE(path.keyframes[1].key.position == glm::dvec3(4, 1, 5));
  REQUIRE(path.keyframes[0].key.vfov_degrees == 45.0);
  REQUIRE(path.keyframes[0].look_at.has_value());
  REQUIRE(path.warnings.empty());
}

TEST_CASE("path file: all top-level options are read", "[unit][path]") {
  const CameraPath path = parse_path_text(
      path_text(R"("resolution": [640, 360], "ends": "reflect", "timing": {"mode": "constant-speed", "ease_in": 0.5,
                 "ease_out": 0.25}, "vfov": 30, "rotation_tangents": "log-average", "aperture_radius": 0.01,
                 "focus_distance": 4, "description": "test",)",
                R"(, "vfov": 60, "name": "end")"),
      "ok.json");
  REQUIRE(path.width == 640);
  REQUIRE(path.track.ends == EndCondition::reflect);
  REQUIRE(path.track.rotation_tangents == RotationTangents::log_average);
  REQUIRE(path.timing.mode == TimingMode::constant_speed);
  REQUIRE(path.timing.ease_in == 0.5);
  REQUIRE(path.timing.ease_out == 0.25);
  REQUIRE(path.keyframes[0].key.vfov_degrees == 30.0);
  REQUIRE(path.keyframes[1].key.vfov_degrees == 60.0);
  REQUIRE(path.keyframes[1].name == "end");
  REQUIRE(path.aperture_radius == 0.01);
  REQUIRE(path.focus_distance == 4.0);
}

TEST_CASE("path file: rotation is [x, y, z, w] camera-to-world", "[unit][path]") {
  // 90 degrees about +Y: the camera's -Z view turns to -X.
  const CameraPath path = parse_path_text(R"({"keyframes": [
      {"time": 0, "position": [0, 0, 0], "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476]},
      {"time": 1, "position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]})", "ok.json");
  const glm::dvec3 forward = camera_forward(path.keyframes[0].key.rotation);
  REQUIRE(glm::length(forward - glm::dvec3(-1, 0, 0)) < 1e-12);
}

TEST_CASE("path file: look_at keys look at their target with +Y up and roll", "[unit][path]") {
  const CameraPath path = parse_path_text(path_text("", R"(, "roll": 90)"), "ok.json");
  const Quat r0 = path.keyframes[0].key.rotation;
  REQUIRE(glm::length(camera_forward(r0) - glm::dvec3(0, 0, -1)) < 1e-12);
  REQUIRE(glm::length(camera_up(r0) - glm::dvec3(0, 1, 0)) < 1e-12);
  const Quat r1 = path.keyframes[1].key.rotation;
  const glm::dvec3 view = glm::normalize(glm::dvec3(0, 1, 0) - glm::dvec3(4, 1, 5));
  REQUIRE(glm::length(camera_forward(r1) - view) < 1e-12);
  // Roll 90 about local +Z: the camera's up now points to where its right was (horizontal).
  REQUIRE(std::abs(camera_up(r1).y) < 1e-12);
}

TEST_CASE("path file: non-unit quaternions are normalised with a warning", "[unit][path]") {
  const CameraPath path = parse_path_text(R"({"keyframes": [
      {"time": 0, "position": [0, 0, 0], "rotation": [0, 0, 0, 2]},
      {"time": 1, "position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]})", "w.json");
  REQUIRE(path.warnings.size() == 1);
  REQUIRE_THAT(path.warnings[0], Contains("w.json: keyframes[0].rotation") && Contains("normalised"));
  REQUIRE(path.keyframes[0].key.rotation.w == 1.0);
}

TEST_CASE("path file: invalid JSON names the line and column", "[unit][path][errors]") {
  require_error("{\"fps\": 10,\n \"keyframes\": [}", "", "invalid JSON");
  require_error("{\"fps\": 10,\n \"keyframes\": [}", "", "line 2");
}

TEST_CASE("path file: too few keyframes", "[unit][path][errors]") {
  require_error(R"({"ends": "loop", "period": 2, "keyframes": [{"time": 0, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes", "at least 2 keyframes, got 1");
  require_error(R"({"keyframes": []})", "keyframes", "at least 2 keyframes, got 0");
  require_error(path_text(R"("ends": "phantom",)"), "keyframes", "at least 4 keyframes, got 2");
}

TEST_CASE("path file: one key is a still of one frame", "[unit][path]") {
  for (const double time : {0.0, 3.5, 1e12}) {
    const CameraPath path = parse_path_text(R"({"fps": 1000, "keyframes": [{"time": )" + std::to_string(time) +
                                                R"(, "position": [1,2,3], "look_at": [0,2,0], "vfov": 30}]})",
                                            "still.json");
    const std::vector<CameraKey> keys = track_keys(path);
    REQUIRE(keys.size() == 2);
    CHECK(keys[1].time > keys[0].time);
    CHECK(keys[1].position == keys[0].position);
    CHECK(keys[1].rotation == keys[0].rotation);
  }
}

TEST_CASE("path file: looking straight down without up", "[unit][path]") {
  const CameraPath path = parse_path_text(R"({"keyframes": [{"time": 0, "position": [0,5,0], "look_at": [0,0,0]},
                   {"time": 1, "position": [0,0,1], "look_at": [0,9,1]}]})", "top.json");
  CHECK(glm::length(camera_forward(path.keyframes[0].key.rotation) - glm::dvec3(0, -1, 0)) < 1e-12);
  CHECK(glm::length(camera_up(path.keyframes[0].key.rotation) - glm::dvec3(0, 0, -1)) < 1e-12);
  CHECK(glm::length(camera_forward(path.keyframes[1].key.rotation) - glm::dvec3(0, 1, 0)) < 1e-12);
  CHECK(glm::length(camera_up(path.keyframes[1].key.rotation) - glm::dvec3(0, 0, 1)) < 1e-12);
}

TEST_CASE("path file: times must increase strictly", "[unit][path][errors]") {
  require_error(path_text("", "", R"(, {"time": 2, "position": [0,0,0], "look_at": [0,0,-1]})"), "keyframes[2].time",
                "increase strictly");
  require_error(path_text("", "", R"(, {"time": 1, "position": [0,0,0], "look_at": [0,0,-1]})"), "keyframes[2].time",
                "increase strictly");
}

TEST_CASE("path file: non-finite numbers", "[unit][path][errors]") {
  require_error(path_text("", R"(, "vfov": 1e999)"), "1e999", "finite");
  require_error(R"({"keyframes": [{"time": 0, "position": [0, -1e400, 0], "rotation": [0,0,0,1]},
                   {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "-1e400", "finite");
}

TEST_CASE("path file: zero quaternion", "[unit][path][errors]") {
  require_error(R"({"keyframes": [{"time": 0, "position": [0,0,0], "rotation": [0,0,0,0]},
                   {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes[0].rotation", "zero quaternion");
}

TEST_CASE("path file: look_at equal to position", "[unit][path][errors]") {
  require_error(R"({"keyframes": [{"time": 0, "position": [1,2,3], "look_at": [1,2,3]},
                   {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes[0].look_at", "equals the position");
}

TEST_CASE("path file: up parallel to the view direction", "[unit][path][errors]") {
  require_error(R"({"keyframes": [{"time": 0, "position": [0,5,0], "look_at": [0,0,0], "up": [0,1,0]},
                   {"time": 1, "position": [0,0,1], "rotation": [0,0,0,1]}]})",
                "keyframes[0].up", "parallel");
  require_error(path_text("", R"(, "up": [0, 0, 0])"), "keyframes[1].up", "zero vector");
}

TEST_CASE("path file: vfov outside (0, 180)", "[unit][path][errors]") {
  require_error(path_text("", R"(, "vfov": 180)"), "keyframes[1].vfov", "(0, 180)");
  require_error(path_text("", R"(, "vfov": 0)"), "keyframes[1].vfov", "(0, 180)");
  require_error(path_text("", R"(, "vfov": -20)"), "keyframes[1].vfov", "(0, 180)");
  require_error(path_text(R"("vfov": 200,)"), "vfov", "(0, 180)");
}

TEST_CASE("path file: unknown fields are reported with a suggestion", "[unit][path][errors]") {
  require_error(path_text("", R"(, "positon": [1, 2, 3])"), "keyframes[1]", "unknown field 'positon' (did you mean 'position'?)");
  require_error(path_text(R"("endz": "clamp",)"), "", "unknown field 'endz' (did you mean 'ends'?)");
  require_error(path_text(R"("timing": {"mode": "keys", "easein": 1},)"), "timing", "unknown field 'easein'");
}

TEST_CASE("path file: wrong types", "[unit][path][errors]") {
  require_error(path_text("", R"(, "vfov": "wide")"), "keyframes[1].vfov", "expected a number, got a string");
  require_error(path_text(R"("fps": [24],)"), "fps", "expected a number");
  require_error(R"({"keyframes": {"time": 0}})", "keyframes", "expected an array, got an object");
  require_error(R"({"keyframes": [3, 4]})", "keyframes[0]", "expected an object, got a number");
  require_error(R"({"keyframes": [{"time": 0, "position": [0, 0], "rotation": [0,0,0,1]},
                   {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes[0].position", "expected an array of 3 numbers, got 2 elements");
  require_error(R"({"keyframes": [{"time": 0, "position": [0, "a", 0], "rotation": [0,0,0,1]},
                   {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes[0].position", "element 1 is a string");
  require_error(path_text(R"("ends": 3,)"), "ends", "expected a string");
  require_error("[1, 2]", "", "expected an object, got an array");
}

TEST_CASE("path file: unknown enum values list the accepted ones", "[unit][path][errors]") {
  require_error(path_text(R"("ends": "bounce",)"), "ends", "expected one of: clamp, reflect, phantom, loop");
  require_error(path_text(R"("timing": "fast",)"), "timing", "expected one of: keys, constant-speed");
  require_error(path_text(R"("rotation_tangents": "tcb",)"), "rotation_tangents", "secant, log-average");
}

TEST_CASE("path file: the old rotation_tangents name 'seed' still loads, with a warning", "[unit]") {
  const CameraPath path = parse_path_text(path_text(R"("rotation_tangents": "seed",)"), "old.json");
  CHECK(path.track.rotation_tangents == RotationTangents::secant);
  REQUIRE(path.warnings.size() == 1);
  CHECK(path.warnings[0] == "old.json: rotation_tangents: 'seed' was renamed to 'secant'; the old name still works");
}

TEST_CASE("path file: missing and conflicting fields", "[unit][path][errors]") {
  require_error(R"({"fps": 24})", "keyframes", "missing");
  require_error(R"({"keyframes": [{"position": [0,0,0], "rotation": [0,0,0,1]}, {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes[0].time", "missing");
  require_error(R"({"keyframes": [{"time": 0, "position": [0,0,0]}, {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes[0]", "needs an orientation");
  require_error(path_text("", R"(, "rotation": [0,0,0,1])"), "keyframes[1]", "not both");
  require_error(R"({"keyframes": [{"time": 0, "position": [0,0,0], "rotation": [0,0,0,1], "roll": 5},
                   {"time": 1, "position": [0,0,0], "rotation": [0,0,0,1]}]})",
                "keyframes[0].roll", "only used with look_at");
}

TEST_CASE("path file: loop needs a period longer than the keys", "[unit][path][errors]") {
  require_error(path_text(R"("ends": "loop",)"), "period", "missing");
  require_error(path_text(R"("ends": "loop", "period": 2,)"), "period", "longer than");
  require_error(path_text(R"("period": 5,)"), "period", "only used with ends 'loop'");
  REQUIRE(parse_path_text(path_text(R"("ends": "loop", "period": 5,)"), "ok.json").track.period == 5.0);
}

TEST_CASE("path file: timing options are checked against the shot", "[unit][path][errors]") {
  require_error(path_text(R"("timing": {"mode": "keys", "ease_in": 1.5, "ease_out": 1},)"), "timing", "longer than the shot");
  require_error(path_text(R"("timing": {"mode": "keys", "ease_in": -1},)"), "timing.ease_in", ">= 0");
  require_error(R"({"timing": "constant-speed", "keyframes": [{"time": 0, "position": [1,1,1], "rotation": [0,0,0,1]},
                   {"time": 1, "position": [1,1,1], "rotation": [0,1,0,0]}]})",
                "timing", "non-zero length");
}

TEST_CASE("path file: bad fps, resolution and lens", "[unit][path][errors]") {
  require_error(path_text(R"("fps": 0,)"), "fps", "(0, 1000]");
  require_error(path_text(R"("resolution": [640.5, 360],)"), "resolution", "whole numbers");
  require_error(path_text(R"("resolution": [0, 360],)"), "resolution", "whole numbers");
  require_error(path_text(R"("aperture_radius": 0.1,)"), "focus_distance", "must be > 0");
}

TEST_CASE("path file: unreadable files are named", "[unit][path][errors]") {
  REQUIRE_THROWS_WITH(load_path_file("/nonexistent/dir/p.json"), Contains("/nonexistent/dir/p.json") && Contains("cannot open"));
}

// Hostile path files (issue 13): numbers far beyond any real shot, targets a denormal
// away from the camera, shots of billions of frames, FIFOs and devices.

TEST_CASE("path limits: positions, targets and up vectors beyond 1e15 are refused", "[unit][path][hostile]") {
  require_error(two_keys(R"("time": 0, "position": [1e30, 0, 0], "look_at": [0, 0, 0])",
                           R"("time": 1, "position": [0, 0, 5], "look_at": [0, 0, 0])"),
                  "keyframes[0].position", "beyond the 1e+15 accepted");
  require_error(two_keys(R"("time": 0, "position": [-1e308, 0, 0], "rotation": [0, 0, 0, 1])",
                           R"("time": 1, "position": [1e308, 0, 0], "rotation": [0, 0, 0, 1])"),
                  "keyframes[0].position", "beyond");
  require_error(two_keys(R"("time": 0, "position": [0, 0, 5], "look_at": [0, 2e15, 0])",
                           R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                  "keyframes[0].look_at", "beyond");
  require_error(two_keys(R"("time": 0, "position": [0, 0, 5], "look_at": [0, 0, 0], "up": [1e300, 1, 0])",
                           R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                  "keyframes[0].up", "beyond");
}

TEST_CASE("path limits: times beyond 1e15 s and shots of more than a million frames", "[unit][path][hostile]") {
  require_error(two_keys(R"("time": -1e308, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 1e308, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])"),
                  "keyframes[0].time", "beyond the 1e+15 s accepted");
  // 1e9 s at 24 fps is 2.4e10 frames: once an int overflow and a null front().
  require_error(two_keys(R"("time": 0, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 1e9, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])"),
                  "keyframes", "more than the 1000000 frames accepted");
  // Longer than INT_MAX frames once gave an empty shot and exit 0.
  require_error(two_keys(R"("time": 0, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 3e6, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])", R"("fps": 1000,)"),
                  "keyframes", "frames accepted");
  require_error(two_keys(R"("time": 0, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 1, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("ends": "loop", "period": 1e300,)"),
                  "period", "beyond");
}

TEST_CASE("path limits: a look_at a denormal away from the position has no direction", "[unit][path][hostile]") {
  require_error(two_keys(R"("time": 0, "position": [0, 0, 0], "look_at": [5e-324, 0, 0])",
                           R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                  "keyframes[0].look_at", "too close to give a view direction");
  require_error(two_keys(R"("time": 0, "position": [1e6, 0, 0], "look_at": [1000000.0000000001, 0, 0])",
                           R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                  "keyframes[0].look_at", "too close");
  // Close but meaningful targets still load.
  CHECK_NOTHROW(parse_path_text(two_keys(R"("time": 0, "position": [0, 0, 0], "look_at": [0.001, 0, 0])",
                                         R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                                "ok.json"));
}

TEST_CASE("path limits: a lens of 1e308 focused at 1e-308 is refused", "[unit][path][hostile]") {
  const std::string keys[2] = {R"("time": 0, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                               R"("time": 1, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])"};
  require_error(two_keys(keys[0], keys[1], R"("aperture_radius": 1e308, "focus_distance": 1,)"), "aperture_radius",
                  "must be in");
  require_error(two_keys(keys[0], keys[1], R"("aperture_radius": 0.01, "focus_distance": 1e-308,)"),
                  "focus_distance", "must be at least");
}

TEST_CASE("path limits: deeply nested and special files are refused without parsing", "[unit][path][hostile]") {
  // 100,000 nested arrays overflowed the stack of a recursive parser.
  const std::string deep = R"({"keyframes": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  require_error(deep, "", "nested more than 64 levels deep");
  const camanim::testing::TempFolder folder("path_limits");
  REQUIRE(::mkfifo((folder.path / "fifo.json").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(load_path_file(folder.path / "fifo.json"), Contains("fifo.json: cannot read path file: a FIFO"));
  std::filesystem::create_symlink("/dev/zero", folder.path / "zero.json");
  CHECK_THROWS_WITH(load_path_file(folder.path / "zero.json"), Contains("zero.json: cannot read path file: a device"));
}

TEST_CASE("path file: a rotation written [w, x, y, z] is warned about", "[unit][path]") {
  // Keys 0 and 2 are 10 degrees about Y ([x,y,z,w] = [0, 0.0872, 0, 0.9962]); key 1 is the
  // same rotation written w-first, which reads as a turn of about 170 degrees.
  const CameraPath mixed = parse_path_text(R"({"keyframes": [
      {"time": 0, "position": [0,0,0], "rotation": [0, 0.0871557, 0, 0.9961947]},
      {"time": 1, "position": [1,0,0], "rotation": [0.9961947, 0, 0.0871557, 0]},
      {"time": 2, "position": [2,0,0], "rotation": [0, 0.0871557, 0, 0.9961947]}]})", "wxyz.json");
  REQUIRE(mixed.warnings.size() == 1);
  CHECK_THAT(mixed.warnings[0], Contains("wxyz.json: keyframes[1].rotation: looks written [w, x, y, z]"));

  const CameraPath lone = parse_path_text(R"({"keyframes": [{"time": 0, "position": [0,0,0], "rotation": [1, 0, 0, 0]}]})",
                                          "still.json");
  REQUIRE(lone.warnings.size() == 1);
  CHECK_THAT(lone.warnings[0], Contains("turns the camera 180 degrees"));

  // A real half turn between look-at neighbours that agree with it is not flagged.
  const CameraPath turn = parse_path_text(R"({"keyframes": [
      {"time": 0, "position": [0,0,0], "rotation": [0, 0, 0, 1]},
      {"time": 1, "position": [1,0,0], "rotation": [0, 0.7071068, 0, 0.7071068]},
      {"time": 2, "position": [2,0,0], "rotation": [0, 1, 0, 0]}]})", "turn.json");
  CHECK(turn.warnings.empty());
}
