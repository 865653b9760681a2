// The shutter: curve sampling inverts the CDF exactly, the window sits where
// the position says, and a motion no table can follow is evaluated exactly.
#include <catch2/catch.hpp>

#include <cmath>

#include "camanim/camera/camera_motion.hpp"
#include "camanim/camera/look_at.hpp"

using namespace camanim;

TEST_CASE("shutter: curves sample by their inverse CDF", "[unit][camera][motion]") {
  std::string problem;
  const ShutterCurve box = *parse_shutter_curve("box", problem);
  const ShutterCurve triangle = *parse_shutter_curve("triangle", problem);
  const ShutterCurve trapezoid = *parse_shutter_curve("0,1,1,0", problem);
  for (const double u : {0.0, 0.1, 0.5, 0.9, 0.999}) CHECK(box.sample(u) == Approx(u));
  // Triangle: CDF 2x^2 up to the middle, so u = 0.125 lies at x = 0.25.
  CHECK(triangle.sample(0.125) == Approx(0.25));
  CHECK(triangle.sample(0.5) == Approx(0.5));
  CHECK(triangle.sample(0.875) == Approx(0.75));
  // Trapezoid over thirds: ramps hold 1/6 of the mass each (1/4 of the total 2/3).
  CHECK(trapezoid.sample(0.25) == Approx(1.0 / 3.0));
  CHECK(trapezoid.sample(0.5) == Approx(0.5));
  CHECK(triangle.name() == "triangle");
  CHECK(trapezoid.name() == "0,1,1,0");
  CHECK_FALSE(parse_shutter_curve("1", problem));
  CHECK_FALSE(parse_shutter_curve("0,0", problem));
  CHECK_FALSE(parse_shutter_curve("1,x", problem));
  CHECK(problem.find("'x'") != std::string::npos);
}

TEST_CASE("shutter: the window sits at the frame's start, centre or end", "[unit][camera][motion]") {
  ShutterSettings shutter;
  shutter.open = 0.5;
  shutter.rolling = 0.25;
  CHECK(shutter.window() == 0.75);
  shutter.position = ShutterPosition::start;
  CHECK(shutter.window_start() == 0.0);
  shutter.position = ShutterPosition::center;
  CHECK(shutter.window_start() == -0.375);
  shutter.position = ShutterPosition::end;
  CHECK(shutter.window_start() == -0.75);
  // The top row's earliest sample opens the window, the bottom row's last closes it.
  CHECK(shutter.window_fraction(0.0, 0.0) == 0.0);
  CHECK(shutter.window_fraction(1.0, 1.0) == 1.0);
  CHECK(shutter.window_fraction(0.0, 1.0) == Approx(1.0 / 3.0));
  CHECK(describe_shutter({}).empty());
}

TEST_CASE("shutter: a motion no table follows is evaluated exactly for every sample", "[unit][camera][motion]") {
  ShutterSettings shutter;
  shutter.open = 1.0;
  const auto camera_at = [](double angle_degrees) {
    CameraPose pose;
    pose.rotation = glm::angleAxis(glm::radians(angle_degrees), glm::dvec3(0, 1, 0));
    return make_frame_camera(pose, 640, 480);
  };
  // A smooth pan: a table suffices.
  const CameraMotion smooth(shutter, [&](double w) { return camera_at(10.0 * w); });
  CHECK(smooth.table_intervals() > 0);
  CHECK(smooth.measured_error_pixels() <= kMaxMotionErrorPixels);
  // A jump halfway: no table of linear pieces gets within 0.01 px of it.
  const CameraMotion jump(shutter, [&](double w) { return camera_at(w < 0.5 ? 0.0 : 10.0); });
  CHECK(jump.table_intervals() == 0);
  CHECK(jump.camera_at(0.7).forward == camera_at(10.0).forward);
  CHECK(jump.camera_at(0.2).forward == camera_at(0.0).forward);
}
