// Animated glTF scenes through the whole pipeline (file -> session -> frame):
// a bar turning at a known rate about +Y is at the predicted angle at two path
// times and under --scene-time-offset; a fast box smears over speed x shutter
// time, and stays sharp for a camera that moves with it (the rays' time is
// the camera sample's); pixels do not depend on the thread count; scenes
// without animation keep their layout. Node evaluation, choices and the time
// steps given to Embree are checked on their own at the end.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/pipeline/shot_session.hpp"
#include "camanim/render/instance_motion.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "pipeline/animated_scenes.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using namespace camanim::testing;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A 2 m x 0.2 m x 0.2 m bar along x turning about +Y at 90 degrees a second
// (LINEAR rotation keys every second, 0 to 360 degrees), seen from 5 m above.
struct TurningBar {
  TempFolder folder{"animated_bar"};
  fs::path scene = folder / "bar.gltf";
  fs::path path = folder / "above.json";
  TurningBar() {
    GltfBuilder builder = glowing_box_gltf({-1.0f, -0.1f, -0.1f}, {1.0f, 0.1f, 0.1f});
    std::vector<float> times, rotations;
    for (int k = 0; k <= 4; ++k) {
      times.push_back(static_cast<float>(k));
      const std::vector<float> q = yaw_quaternion(90.0 * k);
      rotations.insert(rotations.end(), q.begin(), q.end());
    }
    builder.channel({{"node", 0}, {"path", "rotation"}}, times, rotations, "VEC4", 4, "LINEAR");
    builder.write(scene);
    // Looking straight down: image right is +x, image up is -z.
    const double half = -0.25 * kPi;
    write_file_atomically(path, still_path({0.0f, 5.0f, 0.0f}, {static_cast<float>(std::sin(half)), 0.0f, 0.0f, static_cast<float>(std::cos(half))}, 96, 96, 4.0));
  }
  ShotSpec spec() const {
    ShotSpec spec;
    spec.scene_file = scene;
    spec.path_file = path;
    spec.settings = dark_settings(Integrator::eyelight, 4);
    return spec;
  }
};

RenderedFrame render_one(const ShotSpec& spec, int frame, std::string* log_text = nullptr) {
  SceneLibrary library;
  std::ostringstream log;
  const ShotSession session(ShotPlan(spec), library, log);
  RenderedFrame result = session.render(frame);
  if (log_text) *log_text = log.str();
  return result;
}

// The orientation of the bright pixels' principal axis, in degrees in
// (-90, 90], counter-clockwise from image right with image up positive.
double principal_angle(const FrameBuffer& image) {
  double sum = 0, mx = 0, my = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = image.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4];
      sum += w;
      mx += w * (x + 0.5);
      my += w * -(y + 0.5);
    }
  mx /= sum;
  my /= sum;
  double xx = 0, yy = 0, xy = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = image.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4];
      const double dx = x + 0.5 - mx, dy = -(y + 0.5) - my;
      xx += w * dx * dx;
      yy += w * dy * dy;
      xy += w * dx * dy;
    }
  return glm::degrees(0.5 * std::atan2(2.0 * xy, xx - yy));
}

// a - b folded into (-90, 90]: a bar looks the same turned by 180 degrees.
double axis_difference(double a, double b) {
  double d = std::fmod(a - b, 180.0);
  if (d > 90.0) d -= 180.0;
  if (d <= -90.0) d += 180.0;
  return d;
}

}  // namespace

TEST_CASE("animated scene: a bar turning about +Y is at the predicted angle at two times and with an offset", "[render][animation]") {
  const TurningBar bar;
  // A turn by theta about +Y takes +x to (cos theta, 0, -sin theta): seen from
  // above (right +x, up -z) the bar turns counter-clockwise by theta. 90 degrees
  // a second; measured from the image moments, within 0.5 degrees.
  const double tolerance = 0.5;
  for (const auto& [frame, offset] : {std::pair{6, 0.0}, std::pair{12, 0.0}, std::pair{6, 1.0}, std::pair{0, 2.75}}) {
    ShotSpec spec = bar.spec();
    spec.scene_time_offset = offset;
    const double scene_time = frame / 24.0 + offset;
    const double predicted = 90.0 * scene_time;
    const double measured = principal_angle(render_one(spec, frame).image);
    INFO("frame " << frame << ", offset " << offset << " s: predicted " << predicted << " deg, measured " << measured);
    CHECK(std::abs(axis_difference(measured, predicted)) < tolerance);
  }
  SECTION("--animation none renders the rest pose, and an unknown name is refused with the choices") {
    ShotSpec spec = bar.spec();
    spec.animation = "none";
    CHECK(std::abs(axis_difference(principal_angle(render_one(spec, 12).image), 0.0)) < tolerance);
    spec.animation = "move";
    CHECK(std::abs(axis_difference(principal_angle(render_one(spec, 12).image), 45.0)) < tolerance);
    spec.animation = "0";
    CHECK(std::abs(axis_difference(principal_angle(render_one(spec, 12).image), 45.0)) < tolerance);
    spec.animation = "walk";
    CHECK_THROWS_WITH(render_one(spec, 12), Catch::Contains("--animation: no animation 'walk' (the scene has 'move'; or all, none)"));
  }
}

TEST_CASE("animated scene: a fast box smears over speed x shutter time, and a camera moving with it sees it sharp", "[render][animation][motion]") {
  const TempFolder folder("animated_smear");
  // A 10 cm pole 5 m ahead crossing at 24 m/s (x from -12 to 12 m over the first second).
  const fs::path scene = folder / "pole.gltf";
  GltfBuilder builder = glowing_box_gltf({-0.05f, -3.0f, -0.01f}, {0.05f, 3.0f, 0.01f});
  builder.channel({{"node", 0}, {"path", "translation"}}, {0.0f, 1.0f}, {-12.0f, 0.0f, 0.0f, 12.0f, 0.0f, 0.0f}, "VEC3", 3, "LINEAR");
  builder.write(scene);
  const fs::path path = folder / "still.json";
  write_file_atomically(path, still_path({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 160, 120));
  ShotSpec spec;
  spec.scene_file = scene;
  spec.path_file = path;
  spec.settings = dark_settings(Integrator::eyelight, 64);
  spec.shutter.open = 0.5;
  const int frame = 12;  // t = 0.5 s: the pole is straight ahead
  const double focal = 60.0 / std::tan(glm::radians(20.0));  // pixels per unit of tan at the centre
  const double predicted = focal * 24.0 * 0.5 / 24.0 / 5.0;   // 0.5 m of travel, 5 m away
  const double pole = focal * 0.1 / 5.0;
  INFO("predicted smear " << predicted << " px, pole " << pole << " px");
  REQUIRE(predicted > 10.0);

  SECTION("in every integrator") {
    for (const Integrator integrator : {Integrator::eyelight, Integrator::path, Integrator::preview}) {
      INFO(to_string(integrator));
      spec.settings = dark_settings(integrator, 64);
      const Smear smear = measure_smear(row_of(render_one(spec, frame).image, 60));
      CHECK(std::abs(smear.width - predicted) < 1.0);
      CHECK(std::abs(smear.centroid - 80.0) < 0.5);
    }
  }
  SECTION("a camera travelling with the pole (its rays share the shutter time) sees it sharp") {
    // Keys every quarter second along x at the pole's speed; reflected ends keep the speed even.
    nlohmann::json keys = nlohmann::json::array();
    for (int k = 0; k <= 4; ++k)
      keys.push_back({{"time", 0.25 * k}, {"position", {-12.0 + 6.0 * k, 0.0, 5.0}}, {"rotation", {0, 0, 0, 1}}});
    const fs::path tracking = folder / "tracking.json";
    write_file_atomically(tracking, nlohmann::json{{"fps", 24}, {"resolution", {160, 120}}, {"vfov", 40}, {"ends", "reflect"}, {"keyframes", keys}}.dump(1));
    ShotSpec with_camera = spec;
    with_camera.path_file = tracking;
    with_camera.settings = dark_settings(Integrator::eyelight, 64);
    const Smear smear = measure_smear(row_of(render_one(with_camera, frame).image, 60));
    CHECK(std::abs(smear.width - pole) < 1.0);
    CHECK(std::abs(smear.centroid - 80.0) < 0.5);
  }
  SECTION("the same pixels on one thread and on all") {
    spec.settings = dark_settings(Integrator::path, 16);
    spec.threads = 1;
    const FrameBuffer one = render_one(spec, frame).image;
    spec.threads = 0;
    CHECK(render_one(spec, frame).image.rgba == one.rgba);
  }
}

TEST_CASE("animated scene: nodes follow their parents, rest poses match the loader, clips are chosen by name or index", "[render][animation]") {
  const TempFolder folder("animated_nodes");
  GltfBuilder builder = glowing_box_gltf({-0.1f, -0.1f, -0.1f}, {0.1f, 0.1f, 0.1f}, {1.0f, 0.0f, 0.0f});
  // Node 1, the parent of node 0, moves up 2 m over 1 s; node 0 keeps its 1 m offset.
  builder.root["nodes"][0].erase("translation");
  builder.root["nodes"][0]["translation"] = {1, 0, 0};
  builder.root["scenes"][0]["nodes"] = {1};
  builder.root["nodes"].push_back({{"children", {0}}});
  builder.channel({{"node", 1}, {"path", "translation"}}, {0.0f, 1.0f}, {0, 0, 0, 0, 2, 0}, "VEC3", 3, "LINEAR");
  builder.write(folder / "nested.gltf");
  const Scene scene = load_gltf(folder / "nested.gltf");
  REQUIRE(scene.animation.clips.size() == 1);
  const SceneAnimator animator(scene, choose_clips(scene, "all", "--animation"));
  REQUIRE(animator.animated_instances() == std::vector<int>{0});
  const glm::dvec3 at_half(animator.world_from_object(0, 0.5)[3]);
  CHECK(at_half.x == Approx(1.0));
  CHECK(at_half.y == Approx(1.0));
  // At rest (before the first key) the evaluation gives the loader's own transform.
  const glm::dmat4 rest = animator.world_from_object(0, 0.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) CHECK(rest[c][r] == Approx(scene.instances[0].world_from_object[c][r]).margin(1e-12));
  CHECK(choose_clips(scene, "none", "--animation").empty());
  CHECK_THROWS_AS(choose_clips(scene, "1", "--animation"), InputError);
  // No warning about "ignored" animations any more: node animation plays.
  for (const std::string& warning : scene.warnings) CHECK(warning.find("ignored") == std::string::npos);
}

TEST_CASE("instance motion: decomposition round-trips, and time steps follow a turn exactly and an orbit closely", "[unit][animation]") {
  // Shear, non-uniform scale and a mirror survive T * R * S.
  glm::dmat4 m(1.0);
  m[0] = {0.0, 2.0, 0.0, 0.0};
  m[1] = {-1.0, 0.5, 0.0, 0.0};
  m[2] = {0.0, 0.0, -3.0, 0.0};
  m[3] = {4.0, 5.0, 6.0, 1.0};
  const glm::mat4 back = render::compose_transform(render::decompose_transform(m));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) CHECK(back[c][r] == Approx(m[c][r]).margin(1e-5));

  const glm::vec3 lower(-1.0f), upper(1.0f);
  // A turn of 120 degrees about +Y over the window: slerp is exact, two steps do.
  const auto turn = [](double w) { return glm::dmat4(glm::mat4_cast(glm::angleAxis(glm::radians(120.0) * w, glm::dvec3(0, 1, 0)))); };
  const std::vector<render::TransformStep> turning = render::instance_time_steps(turn, false, lower, upper);
  CHECK(turning.size() == 2);
  const glm::mat4 mid = render::compose_transform(render::interpolate_steps(turning, 0.25f));
  CHECK(glm::length(glm::vec3(mid * glm::vec4(1, 0, 0, 1)) - glm::vec3(std::cos(glm::radians(30.0)), 0, -std::sin(glm::radians(30.0)))) < 1e-5f);
  // An orbit 10 m around the origin through a quarter turn: translation is not
  // linear, so steps are added until the error is within the bound.
  const auto orbit = [](double w) {
    const glm::dmat4 r(glm::mat4_cast(glm::angleAxis(glm::radians(90.0) * w, glm::dvec3(0, 1, 0))));
    return r * glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0));
  };
  const std::vector<render::TransformStep> orbiting = render::instance_time_steps(orbit, false, lower, upper);
  CHECK(orbiting.size() > 2);
  CHECK(orbiting.size() <= static_cast<std::size_t>(render::kMaxInstanceTimeSteps));
  double error = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const double w = i / 100.0;
    const glm::dvec3 exact(orbit(w) * glm::dvec4(1, 1, 1, 1));
    const glm::dvec3 approximated(glm::dmat4(render::compose_transform(render::interpolate_steps(orbiting, static_cast<float>(w)))) * glm::dvec4(1, 1, 1, 1));
    error = std::max(error, glm::length(exact - approximated));
  }
  INFO(orbiting.size() << " steps, error " << error << " m");
  CHECK(error < 2.0 * render::kMaxInstanceMotionError * std::sqrt(12.0) + 1e-5);
  // Without a shutter: one step at the instant.
  CHECK(render::instance_time_steps(orbit, true, lower, upper).size() == 1);
}
