// The stretches of a path that scene-aware lint flags are drawn red over an
// overview: red where the flagged frames project, nothing elsewhere.
#include <catch2/catch.hpp>

#include <vector>

#include "camanim/overlay/flagged_path.hpp"
#include "camanim/overlay/overview.hpp"
#include "camanim/path/path_file.hpp"

using namespace camanim;

TEST_CASE("overlay: flagged frames are drawn red where they project, and only there", "[unit]") {
  const CameraPath path = parse_path_text(R"({"fps": 24, "keyframes": [
      {"time": 0, "position": [-4, 0, 0], "rotation": [0, 0, 0, 1]},
      {"time": 4, "position": [4, 0, 0], "rotation": [0, 0, 0, 1]}]})", "flagged.json");
  const Shot shot(path);
  const std::vector<glm::dvec3> framed = {{-5, 0, -1}, {5, 0, 1}};
  const FrameCamera view = frame_overview(OverviewView::top, framed, 200, 120);
  Canvas canvas(view.width, view.height);
  const std::vector<FrameSpan> spans = {{40, 56}, {90, 90}};
  draw_flagged_frames(canvas, view, shot, spans, 3.0);

  auto colour_at = [&](int frame) {
    const auto projected = project_point(view, shot.sample(frame).pose.position);
    REQUIRE(projected);
    return canvas.at(static_cast<int>(projected->pixel.x), static_cast<int>(projected->pixel.y));
  };
  for (const int frame : {40, 48, 56, 90}) {
    INFO("frame " << frame);
    const glm::vec4 pixel = colour_at(frame);
    CHECK(pixel.r > 0.8f);
    CHECK(pixel.g < 0.2f);
  }
  for (const int frame : {10, 30, 70}) {
    INFO("frame " << frame);
    CHECK(colour_at(frame).a == 0.0f);
  }
}
