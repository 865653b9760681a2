// Hostile path files (issue 13): numbers far beyond any real shot, targets a
// denormal away from the camera, shots of billions of frames and files that are
// FIFOs or devices are each refused with one line, quickly, never a crash.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <string>

#include "camanim/base/errors.hpp"
#include "camanim/path/path_file.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

namespace {

std::string two_keys(const std::string& first, const std::string& second, const std::string& top = "") {
  return R"({"fps": 24, )" + top + R"( "keyframes": [{)" + first + "}, {" + second + "}]}";
}

void require_refused(const std::string& text, const std::string& item, const std::string& problem) {
  try {
    parse_path_text(text, "hostile.json");
    FAIL("accepted: " << text);
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find('\n') == std::string::npos);
    CHECK_THAT(message, Contains("hostile.json: ") && Contains(item) && Contains(problem));
  }
}

}  // namespace

TEST_CASE("path limits: positions, targets and up vectors beyond 1e15 are refused", "[unit][path][hostile]") {
  require_refused(two_keys(R"("time": 0, "position": [1e30, 0, 0], "look_at": [0, 0, 0])",
                           R"("time": 1, "position": [0, 0, 5], "look_at": [0, 0, 0])"),
                  "keyframes[0].position", "beyond the 1e+15 accepted");
  require_refused(two_keys(R"("time": 0, "position": [-1e308, 0, 0], "rotation": [0, 0, 0, 1])",
                           R"("time": 1, "position": [1e308, 0, 0], "rotation": [0, 0, 0, 1])"),
                  "keyframes[0].position", "beyond");
  require_refused(two_keys(R"("time": 0, "position": [0, 0, 5], "look_at": [0, 2e15, 0])",
                           R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                  "keyframes[0].look_at", "beyond");
  require_refused(two_keys(R"("time": 0, "position": [0, 0, 5], "look_at": [0, 0, 0], "up": [1e300, 1, 0])",
                           R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                  "keyframes[0].up", "beyond");
}

TEST_CASE("path limits: times beyond 1e15 s and shots of more than a million frames", "[unit][path][hostile]") {
  require_refused(two_keys(R"("time": -1e308, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 1e308, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])"),
                  "keyframes[0].time", "beyond the 1e+15 s accepted");
  // 1e9 s at 24 fps is 2.4e10 frames: once an int overflow and a null front().
  require_refused(two_keys(R"("time": 0, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 1e9, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])"),
                  "keyframes", "more than the 1000000 frames accepted");
  // Longer than INT_MAX frames once gave an empty shot and exit 0.
  require_refused(two_keys(R"("time": 0, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 3e6, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])", R"("fps": 1000,)"),
                  "keyframes", "frames accepted");
  require_refused(two_keys(R"("time": 0, "position": [0, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("time": 1, "position": [1, 0, 5], "rotation": [0, 0, 0, 1])",
                           R"("ends": "loop", "period": 1e300,)"),
                  "period", "beyond");
}

TEST_CASE("path limits: a look_at a denormal away from the position has no direction", "[unit][path][hostile]") {
  require_refused(two_keys(R"("time": 0, "position": [0, 0, 0], "look_at": [5e-324, 0, 0])",
                           R"("time": 1, "position": [0, 0, 6], "look_at": [0, 0, 0])"),
                  "keyframes[0].look_at", "too close to give a view direction");
  require_refused(two_keys(R"("time": 0, "position": [1e6, 0, 0], "look_at": [1000000.0000000001, 0, 0])",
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
  require_refused(two_keys(keys[0], keys[1], R"("aperture_radius": 1e308, "focus_distance": 1,)"), "aperture_radius",
                  "must be in");
  require_refused(two_keys(keys[0], keys[1], R"("aperture_radius": 0.01, "focus_distance": 1e-308,)"),
                  "focus_distance", "must be at least");
}

TEST_CASE("path limits: deeply nested and special files are refused without parsing", "[unit][path][hostile]") {
  // 100,000 nested arrays overflowed the stack of a recursive parser.
  const std::string deep = R"({"keyframes": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  require_refused(deep, "", "nested more than 64 levels deep");
  const camanim::testing::TempFolder folder("path_limits");
  REQUIRE(::mkfifo((folder.path / "fifo.json").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(load_path_file(folder.path / "fifo.json"), Contains("fifo.json: cannot read path file: a FIFO"));
  std::filesystem::create_symlink("/dev/zero", folder.path / "zero.json");
  CHECK_THROWS_WITH(load_path_file(folder.path / "zero.json"), Contains("zero.json: cannot read path file: a device"));
}
