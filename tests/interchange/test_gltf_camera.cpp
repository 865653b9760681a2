// glTF camera import: the sampler interpolations against closed forms, a
// generated scene whose camera moves by CUBICSPLINE under a LINEAR-rotating
// parent with a STEP yfov pointer animation, and assimp's Cameras.gltf.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "camanim/base/errors.hpp"
#include "camanim/interchange/camera_import.hpp"
#include "camanim/interchange/gltf_camera.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/shot.hpp"
#include "interchange/gltf_writer.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::GltfBuilder;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Parent "rig" at (0, 1, 0) turning 90 degrees about +Y over 2 s (LINEAR slerp);
// child camera moving along its parent's +X as x(t) = t^3 (CUBICSPLINE, exact
// for a cubic); yfov 0.5 rad, then 0.8 rad from t = 1 (STEP, KHR_animation_pointer).
fs::path write_rig_scene(const fs::path& folder) {
  GltfBuilder gltf;
  gltf.root["cameras"] = {{{"type", "perspective"}, {"name", "lens"}, {"perspective", {{"yfov", 0.5}, {"aspectRatio", 1.5}, {"znear", 0.1}}}}};
  gltf.root["extensionsUsed"] = {"KHR_animation_pointer"};
  const int rig = gltf.node({{"name", "rig"}, {"translation", {0.0, 1.0, 0.0}}}, true);
  const int camera = gltf.node({{"name", "eye"}, {"camera", 0}}, false);
  gltf.root["nodes"][rig]["children"] = {camera};
  const float s = static_cast<float>(std::sqrt(0.5));
  gltf.channel({{"node", rig}, {"path", "rotation"}}, {0.0f, 2.0f}, {0, 0, 0, 1, 0, s, 0, s}, "VEC4", 4, "LINEAR");
  // CUBICSPLINE: per key in-tangent, value, out-tangent; x(t) = t^3 has x'(0) = 0, x'(2) = 12.
  gltf.channel({{"node", camera}, {"path", "translation"}}, {0.0f, 2.0f},
               {0, 0, 0, 0, 0, 0, 0, 0, 0, 12, 0, 0, 8, 0, 0, 12, 0, 0}, "VEC3", 3, "CUBICSPLINE");
  gltf.channel({{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", "/cameras/0/perspective/yfov"}}}}}},
               {0.0f, 1.0f}, {0.5f, 0.8f}, "SCALAR", 1, "STEP");
  const fs::path file = folder / "rig.gltf";
  gltf.write(file);
  return file;
}

struct ExpectedPose {
  glm::dvec3 position, forward;
  double vfov_degrees;
};

ExpectedPose rig_pose(double t) {
  const double angle = kPi / 4.0 * t;
  const double x = t * t * t;
  const double yfov = t < 1.0 ? 0.5 : 0.8;
  return {{std::cos(angle) * x, 1.0, -std::sin(angle) * x}, {-std::sin(angle), 0.0, -std::cos(angle)},
          static_cast<float>(yfov) * 180.0 / kPi};
}

glm::dvec3 forward_of(const Quat& rotation) { return rotation * glm::dvec3(0.0, 0.0, -1.0); }

}  // namespace

TEST_CASE("gltf camera: samplers follow STEP, LINEAR and CUBICSPLINE with tangents scaled by the interval", "[unit][interchange]") {
  GltfSampler sampler;
  sampler.times = {0.0, 2.0};
  sampler.components = 1;
  sampler.interpolation = GltfInterpolation::cubic_spline;
  sampler.values = {0.0, 0.0, 0.0, 12.0, 8.0, 12.0};  // x(t) = t^3
  for (const double t : {0.25, 1.0, 1.5}) CHECK(evaluate_sampler(sampler, t, false)[0] == Approx(t * t * t).margin(1e-12));
  CHECK(evaluate_sampler(sampler, -1.0, false)[0] == 0.0);  // held before the first key
  CHECK(evaluate_sampler(sampler, 5.0, false)[0] == 8.0);   // and after the last

  sampler.interpolation = GltfInterpolation::linear;
  sampler.values = {1.0, 3.0};
  CHECK(evaluate_sampler(sampler, 0.5, false)[0] == Approx(1.5));
  sampler.interpolation = GltfInterpolation::step;
  CHECK(evaluate_sampler(sampler, 1.999, false)[0] == 1.0);
  CHECK(evaluate_sampler(sampler, 2.0, false)[0] == 3.0);

  // LINEAR rotations slerp the short arc even when the keys are on opposite hemispheres.
  GltfSampler rotation;
  rotation.times = {0.0, 1.0};
  rotation.components = 4;
  const double s = std::sqrt(0.5);
  rotation.values = {0, 0, 0, 1, 0, -s, 0, -s};  // identity, then 90 degrees about +Y stored as -q
  const std::vector<double> half = evaluate_sampler(rotation, 0.5, true);
  const double angle = 2.0 * std::atan2(std::abs(half[1]), std::abs(half[3]));
  CHECK(angle == Approx(kPi / 4.0).margin(1e-12));
}

TEST_CASE("gltf camera: a camera under an animated parent imports with every frame exact", "[unit][interchange]") {
  const TempFolder folder("gltf_rig");
  const fs::path scene = write_rig_scene(folder.path);
  const GltfFile file(scene);
  const GltfCameraRig rig(file, {});
  REQUIRE(rig.node_name() == "eye");
  REQUIRE(rig.animated());
  CHECK(rig.vfov_animated());
  CHECK_FALSE(rig.interpolation().has_value());  // mixed
  // Direct evaluation between keys against the closed form.
  for (const double t : {0.0, 0.37, 1.0, 1.61, 2.0}) {
    const CameraPose pose = rig.pose_at(t);
    const ExpectedPose expected = rig_pose(t);
    INFO("t = " << t);
    CHECK(glm::length(pose.position - expected.position) < 1e-6);
    CHECK(glm::length(forward_of(pose.rotation) - expected.forward) < 1e-6);
    CHECK(pose.vfov_degrees == Approx(expected.vfov_degrees).epsilon(1e-12));
  }

  CameraImportOptions options;
  options.fps = 10.0;
  const CameraImport imported = import_gltf_camera(scene, options);
  const CameraPath path = parse_path_text(imported.path_text, "imported");
  CHECK(path.fps == 10.0);
  CHECK(path.width == 1080);  // aspectRatio 1.5 at the default height 720
  CHECK(path.height == 720);
  CHECK(path.keyframes.size() == 21);  // every frame of 0..2 s at 10 fps
  const Shot shot(path);
  REQUIRE(shot.frame_count() == 21);
  double worst_position = 0.0, worst_forward = 0.0;
  for (int f = 0; f < shot.frame_count(); ++f) {
    const PathSample sample = shot.sample(f);
    const ExpectedPose expected = rig_pose(f / 10.0);
    worst_position = std::max(worst_position, glm::length(sample.pose.position - expected.position));
    worst_forward = std::max(worst_forward, glm::length(forward_of(sample.pose.rotation) - expected.forward));
    CHECK(sample.pose.vfov_degrees == Approx(expected.vfov_degrees).epsilon(1e-9));
  }
  CHECK(worst_position < 2e-6);  // float32 key data of values up to 8
  CHECK(worst_forward < 1e-6);
}

TEST_CASE("gltf camera: choices and errors name the file and the item", "[unit][interchange]") {
  const TempFolder folder("gltf_errors");
  const fs::path scene = write_rig_scene(folder.path);
  CHECK_NOTHROW(GltfCameraRig(GltfFile(scene), {"lens", "move"}));  // camera name, animation name
  CHECK_NOTHROW(GltfCameraRig(GltfFile(scene), {"0", "0"}));         // indices
  CHECK_THROWS_WITH(GltfCameraRig(GltfFile(scene), {"nobody", ""}), Catch::Contains("--camera: no camera node 'nobody' (cameras: 'eye')"));
  CHECK_THROWS_WITH(GltfCameraRig(GltfFile(scene), {"", "7"}), Catch::Contains("--animation: no animation '7'"));

  GltfBuilder empty;
  empty.write(folder.path / "empty.gltf");
  CHECK_THROWS_WITH(GltfCameraRig(GltfFile(folder.path / "empty.gltf"), {}), Catch::Contains("empty.gltf: nodes: no node has a camera"));

  GltfBuilder backwards;
  backwards.root["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
  const int node = backwards.node({{"camera", 0}}, true);
  backwards.channel({{"node", node}, {"path", "translation"}}, {1.0f, 0.5f}, {0, 0, 0, 1, 1, 1}, "VEC3", 3, "LINEAR");
  backwards.write(folder.path / "backwards.gltf");
  CHECK_THROWS_WITH(GltfCameraRig(GltfFile(folder.path / "backwards.gltf"), {}),
                    Catch::Contains("backwards.gltf: animations[0].samplers[0].input: key times must increase strictly"));

  { std::ofstream(folder.path / "broken.gltf") << "{\"asset\": "; }
  CHECK_THROWS_WITH(GltfFile(folder.path / "broken.gltf"), Catch::Contains("broken.gltf: invalid JSON"));
}

TEST_CASE("gltf camera: assimp's Cameras.gltf gives a still shot and refuses its orthographic camera", "[unit][interchange]") {
  const fs::path scene = "/usr/share/assimp/models/glTF2/cameras/Cameras.gltf";
  if (!fs::exists(scene)) {
    if (std::getenv("CI")) FAIL("assimp-testmodels missing under CI");
    return;
  }
  const CameraImport imported = import_gltf_camera(scene, {});
  const CameraPath path = parse_path_text(imported.path_text, "imported");
  REQUIRE(path.keyframes.size() == 2);
  CHECK(path.width == 720);  // aspectRatio 1
  CHECK(glm::length(path.keyframes[0].key.position - glm::dvec3(0.5, 0.5, 3.0)) < 1e-12);
  CHECK(path.keyframes[0].key.vfov_degrees == Approx(0.7 * 180.0 / kPi).epsilon(1e-12));
  CHECK(path.keyframes[1].key.time == 1.0);
  CameraImportOptions orthographic;
  orthographic.choice.camera = "1";
  CHECK_THROWS_WITH(import_gltf_camera(scene, orthographic), Catch::Contains("cameras[1]: is orthographic"));
}
