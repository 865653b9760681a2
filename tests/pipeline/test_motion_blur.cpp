// Motion blur and rolling shutter against their analytic answers: a panning
// camera smears a thin pole over angular speed x exposure, a fast orbit's blur
// follows the arc (not the chord), a rolling shutter leans a vertical pole, the
// table of shutter cameras stays within 0.01 px of the splines, and pixels do
// not depend on the thread count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "camanim/base/files.hpp"
#include "camanim/pipeline/shot_plan.hpp"
#include "camanim/render/renderer.hpp"
#include "pipeline/motion_helpers.hpp"
#include "render/test_scenes.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
using namespace camanim::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Turns about +Y by `degrees` (positive = to the left).
std::string yaw(double degrees) {
  const double half = glm::radians(degrees) * 0.5;
  return "[0, " + std::to_string(std::sin(half)) + ", 0, " + std::to_string(std::cos(half)) + "]";
}

// A camera at the origin panning right at a constant 120 degrees per second
// (five keys 30 degrees apart on one great circle, reflected ends: the quaternion
// spline turns at an even rate), 24 fps, 160 x 120, vfov 40.
std::string pan_path() {
  std::string keys;
  for (int k = 0; k <= 4; ++k)
    keys += std::string(k ? ",\n" : "") + R"(    {"time": )" + std::to_string(0.25 * k) + R"(, "position": [0, 0, 0], "rotation": )" +
            yaw(60.0 - 30.0 * k) + "}";
  return R"({"fps": 24, "resolution": [160, 120], "vfov": 40, "ends": "reflect", "keyframes": [
)" + keys + "]}";
}

ShotPlan plan_for(const TempFolder& folder, const std::string& path_text, const ShutterSettings& shutter) {
  const std::filesystem::path file = folder.path / "path.json";
  write_file_atomically(file, path_text);
  ShotSpec spec;
  spec.scene_file = file;  // not loaded: the tests build their scene in code
  spec.path_file = file;
  spec.shutter = shutter;
  return ShotPlan(spec);
}

FrameBuffer render_plan_frame(const RenderScene& scene, const ShotPlan& plan, const RenderSettings& settings, int frame) {
  const std::optional<CameraMotion> motion = plan.motion(frame);
  return render_frame(scene, plan.camera(frame), settings, frame, nullptr, motion ? &*motion : nullptr);
}

// The pole: 10 cm wide, 5 m ahead, glowing.
Scene pole_scene() { return testing::single_mesh_scene(make_box({-0.05f, -3.0f, -5.01f}, {0.05f, 3.0f, -4.99f}), glowing()); }

}  // namespace

TEST_CASE("motion blur: a pan smears a thin pole over angular speed x shutter time", "[render][motion]") {
  const TempFolder folder("motion_pan");
  const Scene scene = pole_scene();
  const RenderSettings probe = dark_settings(Integrator::eyelight, 1);
  const RenderScene render_scene(scene, probe.lighting);
  ShutterSettings shutter;
  shutter.open = 0.75;  // 270 degrees
  const ShotPlan plan = plan_for(folder, pan_path(), shutter);
  const int frame = 12;  // t = 0.5 s: the pole is straight ahead
  const double omega = glm::length(plan.shot().track().angular_velocity_at(plan.shot().frame_time(frame)));
  REQUIRE(omega == Approx(glm::radians(120.0)).epsilon(1e-3));
  const FrameCamera camera = plan.camera(frame);
  const double focal = 0.5 * camera.height / camera.tan_half_vfov;  // pixels per radian at the centre
  const double predicted = focal * omega * shutter.open / plan.shot().fps();
  const double pole = focal * 0.1 / 5.0;
  INFO("predicted smear " << predicted << " px, pole " << pole << " px");
  REQUIRE(predicted > 10.0);

  for (const Integrator integrator : {Integrator::eyelight, Integrator::path, Integrator::preview}) {
    INFO(to_string(integrator));
    const FrameBuffer image = render_plan_frame(render_scene, plan, dark_settings(integrator, 64), frame);
    const Smear smear = measure_smear(row_of(image, 60));
    CHECK(std::abs(smear.width - predicted) < 1.0);
    // Centred: the frame's own pose lies mid-exposure.
    CHECK(std::abs(smear.centroid - 80.0) < 0.5);
  }

  SECTION("without a shutter the pole stays sharp") {
    const ShotPlan still = plan_for(folder, pan_path(), {});
    CHECK_FALSE(still.motion(frame));
    const Smear smear = measure_smear(row_of(render_plan_frame(render_scene, still, dark_settings(Integrator::eyelight, 64), frame), 60));
    CHECK(std::abs(smear.width - pole) < 1.0);
  }
  SECTION("an exposure that ends at the frame lies behind it, half a smear away") {
    ShutterSettings ending = shutter;
    ending.position = ShutterPosition::end;
    const ShotPlan plan_end = plan_for(folder, pan_path(), ending);
    const Smear smear = measure_smear(row_of(render_plan_frame(render_scene, plan_end, dark_settings(Integrator::eyelight, 64), frame), 60));
    // Panning right moves the pole left: earlier poses saw it further right.
    CHECK(std::abs(smear.centroid - (80.0 + 0.5 * predicted)) < 0.5);
  }
  SECTION("a triangle shutter keeps the extent but weights the middle") {
    ShutterSettings triangle = shutter;
    std::string problem;
    triangle.curve = *parse_shutter_curve("triangle", problem);
    const ShotPlan plan_triangle = plan_for(folder, pan_path(), triangle);
    const std::vector<double> row = row_of(render_plan_frame(render_scene, plan_triangle, dark_settings(Integrator::eyelight, 64), frame), 60);
    const Smear smear = measure_smear(row);
    CHECK(std::abs(smear.centroid - 80.0) < 0.5);
    // The centre column is about twice the box's level pole / smear (less the
    // triangle's slope over the pole's own width).
    CHECK(row[80] / (pole / predicted) == Approx(2.0 * (1.0 - 0.5 * pole / predicted)).epsilon(0.15));
  }
}

TEST_CASE("motion blur: a rolling shutter leans a vertical pole by the readout time", "[render][motion]") {
  const TempFolder folder("motion_rolling");
  const Scene scene = pole_scene();
  const RenderScene render_scene(scene, dark_settings(Integrator::eyelight, 1).lighting);
  ShutterSettings shutter;
  shutter.rolling = 0.5;  // rows open over half the frame interval, the top first
  const ShotPlan plan = plan_for(folder, pan_path(), shutter);
  const int frame = 12;
  const FrameCamera camera = plan.camera(frame);
  const double focal = 0.5 * camera.height / camera.tan_half_vfov;
  const double omega = glm::length(plan.shot().track().angular_velocity_at(plan.shot().frame_time(frame)));
  const FrameBuffer image = render_plan_frame(render_scene, plan, dark_settings(Integrator::eyelight, 16), frame);
  // Row y opens (y + 0.5) / height * rolling frame intervals after the top row:
  // the pole's image there is its projection through the path's pose at that time.
  const auto predicted_x = [&](int y) {
    const double offset = shutter.window_start() + shutter.rolling * (y + 0.5) / camera.height;  // frame intervals
    const PathSample sample = plan.shot().sample_in_exposure(plan.shot().frame_time(frame) + offset / plan.shot().fps());
    return project_point(shot_camera(plan.path(), sample, camera.width, camera.height), {0.0, 0.0, -5.0})->pixel.x;
  };
  for (const int y : {2, 30, 60, 90, 117}) {
    INFO("row " << y);
    CHECK(std::abs(measure_smear(row_of(image, y)).centroid - predicted_x(y)) < 0.5);
  }
  // The analytic lean: focal x angular speed x the readout time between the rows.
  const double lean = measure_smear(row_of(image, 2)).centroid - measure_smear(row_of(image, 117)).centroid;
  const double readout = shutter.rolling * (117 - 2) / camera.height / plan.shot().fps();
  CHECK(lean == Approx(focal * omega * readout).margin(1.0));
  CHECK(lean > 6.0);
}

TEST_CASE("motion blur: a fast orbit's blur follows the arc, not the chord", "[render][motion]") {
  const TempFolder folder("motion_orbit");
  // The camera circles 2 m round the Z axis facing -Z, a quarter turn per frame
  // interval; a small glowing ball 4 m ahead traces the circle's image (an arc
  // of 43 px radius), where linear steps between poses would trace its chord.
  const std::string orbit = R"({"fps": 1, "resolution": [160, 120], "vfov": 70, "ends": "loop", "period": 4, "keyframes": [
    {"time": 0, "position": [2, 0, 0], "rotation": [0, 0, 0, 1]},
    {"time": 1, "position": [0, 2, 0], "rotation": [0, 0, 0, 1]},
    {"time": 2, "position": [-2, 0, 0], "rotation": [0, 0, 0, 1]},
    {"time": 3, "position": [0, -2, 0], "rotation": [0, 0, 0, 1]}]})";
  ShutterSettings shutter;
  shutter.open = 1.0;
  const ShotPlan plan = plan_for(folder, orbit, shutter);
  const glm::dvec3 ball(0.0, 0.0, -4.0);
  MeshPrimitive sphere = testing::make_sphere(0.03f, 12, 24);
  for (glm::vec3& p : sphere.positions) p += glm::vec3(ball);
  const Scene scene = testing::single_mesh_scene(sphere, glowing());
  const RenderScene render_scene(scene, dark_settings(Integrator::eyelight, 1).lighting);
  const int frame = 1;
  const std::optional<CameraMotion> motion = plan.motion(frame);
  REQUIRE(motion);
  const FrameCamera first = motion->camera_at(0.0), last = motion->camera_at(1.0);
  // Mid-exposure the camera is on the path's curve, well off the chord.
  CHECK(glm::length(motion->camera_at(0.5).origin - 0.5 * (first.origin + last.origin)) > 0.3);

  std::vector<glm::dvec2> arc, chord;
  for (int k = 0; k <= 64; ++k) {
    const double w = k / 64.0;
    arc.push_back(project_point(motion->camera_at(w), ball)->pixel);
    FrameCamera straight = motion->camera_at(w);
    straight.origin = first.origin + (last.origin - first.origin) * w;
    chord.push_back(project_point(straight, ball)->pixel);
  }
  const auto distance_to = [](const std::vector<glm::dvec2>& curve, glm::dvec2 p) {
    double best = 1e30;
    for (std::size_t i = 1; i < curve.size(); ++i) {
      const glm::dvec2 a = curve[i - 1], b = curve[i];
      const double u = std::clamp(glm::dot(p - a, b - a) / std::max(glm::dot(b - a, b - a), 1e-12), 0.0, 1.0);
      best = std::min(best, glm::length(p - (a + u * (b - a))));
    }
    return best;
  };
  double apart = 0.0;
  for (const glm::dvec2& p : arc) apart = std::max(apart, distance_to(chord, p));
  INFO("the arc's image strays " << apart << " px from the chord's");
  REQUIRE(apart > 6.0);
  for (const glm::dvec2& p : arc) REQUIRE((p.x > 2 && p.x < 158 && p.y > 2 && p.y < 118));

  const FrameBuffer image = render_plan_frame(render_scene, plan, dark_settings(Integrator::eyelight, 64), frame);
  double peak = 0.0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) peak = std::max(peak, static_cast<double>(image.rgba[i]));
  int lit = 0, on_arc = 0, on_chord = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (image.rgba[(static_cast<std::size_t>(y) * 160 + static_cast<std::size_t>(x)) * 4] < 0.25 * peak) continue;
      ++lit;
      const glm::dvec2 centre(x + 0.5, y + 0.5);
      on_arc += distance_to(arc, centre) < 1.5 ? 1 : 0;
      on_chord += distance_to(chord, centre) < 1.5 ? 1 : 0;
    }
  INFO(lit << " lit pixels, " << on_arc << " near the arc, " << on_chord << " near the chord");
  REQUIRE(lit > 20);
  CHECK(on_arc == lit);
  CHECK(on_chord < lit / 2);
}

TEST_CASE("motion blur: the shutter table stays within 0.01 px of the exact cameras", "[unit][motion]") {
  const TempFolder folder("motion_table");
  ShutterSettings shutter;
  shutter.open = 1.0;
  shutter.rolling = 0.5;
  const ShotPlan plan = plan_for(folder, pan_path(), shutter);
  for (const int frame : {0, 5, 12, 24}) {
    const std::optional<CameraMotion> motion = plan.motion(frame);
    REQUIRE(motion);
    INFO("frame " << frame << ": " << motion->table_intervals() << " intervals, measured " << motion->measured_error_pixels());
    CHECK(motion->table_intervals() > 0);
    CHECK(motion->measured_error_pixels() <= kMaxMotionErrorPixels);
    // Independent check at times the table never probed.
    const double interval = 1.0 / plan.shot().fps();
    for (int k = 0; k < 97; ++k) {
      const double w = (k + 0.3183) / 97.0;
      PathSample sample = plan.shot().sample_in_exposure(plan.shot().frame_time(frame) +
                                                         (shutter.window_start() + w * shutter.window()) * interval);
      const FrameCamera exact = shot_camera(plan.path(), sample, plan.width(), plan.height());
      CHECK(camera_difference_pixels(motion->camera_at(w), exact) < kMaxMotionErrorPixels);
    }
  }
}

TEST_CASE("motion blur: pixels do not depend on the thread count", "[render][motion]") {
  const TempFolder folder("motion_threads");
  const Scene scene = pole_scene();
  ShutterSettings shutter;
  shutter.open = 0.5;
  shutter.rolling = 0.25;
  const ShotPlan plan = plan_for(folder, pan_path(), shutter);
  for (const Integrator integrator : {Integrator::path, Integrator::preview, Integrator::ao, Integrator::eyelight}) {
    INFO(to_string(integrator));
    const RenderSettings settings = dark_settings(integrator, 8);
    const RenderScene render_scene(scene, settings.lighting);
    FrameBuffer one, two;
    {
      const ThreadLimit limit(1);
      one = render_plan_frame(render_scene, plan, settings, 12);
    }
    {
      const ThreadLimit limit(2);
      two = render_plan_frame(render_scene, plan, settings, 12);
    }
    CHECK(one.rgba == two.rgba);
    const ShotPlan still = plan_for(folder, pan_path(), {});
    CHECK(render_plan_frame(render_scene, still, settings, 12).rgba != one.rgba);
  }
}
