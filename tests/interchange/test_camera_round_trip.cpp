// path export then path import: the stored path comes back as it was, and the
// sampled animation (--resample) gives the same pose at every frame to float
// precision (position 1e-6 of the scene size, rotation 1e-6 rad).
#include <catch2/catch.hpp>

#include <fstream>

#include "camanim/anim/quat_math.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/interchange/camera_export.hpp"
#include "camanim/interchange/camera_import.hpp"
#include "camanim/interchange/gltf_file.hpp"
#include "camanim/sequence/shot.hpp"
#include "support/temp_folder.hpp"

#include <nlohmann/json.hpp>

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

const fs::path kSource = CAMANIM_SOURCE_DIR;

struct PoseError {
  double position = 0.0;  // relative to the keys' extent
  double rotation = 0.0;  // radians
  double vfov = 0.0;      // degrees
};

PoseError compare_shots(const CameraPath& a, const CameraPath& b) {
  const Shot shot_a(a), shot_b(b);
  REQUIRE(shot_a.frame_count() == shot_b.frame_count());
  glm::dvec3 low(1e300), high(-1e300);
  for (const PathKeyframe& key : a.keyframes) {
    low = glm::min(low, key.key.position);
    high = glm::max(high, key.key.position);
  }
  const double size = std::max(glm::length(high - low), 1.0);
  PoseError error;
  for (int f = 0; f < shot_a.frame_count(); ++f) {
    const CameraPose pa = shot_a.sample(f).pose, pb = shot_b.sample(f).pose;
    error.position = std::max(error.position, glm::length(pa.position - pb.position) / size);
    error.rotation = std::max(error.rotation, angle_between(pa.rotation, pb.rotation));
    error.vfov = std::max(error.vfov, std::abs(pa.vfov_degrees - pb.vfov_degrees));
  }
  return error;
}

}  // namespace

TEST_CASE("camera round trip: export then import gives the path back, and the animation its poses", "[unit][interchange]") {
  const TempFolder folder("camera_round_trip");
  const fs::path path_file = kSource / "tests/cli/data/example.json";  // look-at and rotation keys, a vfov change
  const std::string text = read_input_file(path_file, "path file");
  const CameraPath original = parse_path_text(text, path_file.string());
  for (const char* name : {"camera.gltf", "camera.glb"}) {
    INFO(name);
    CameraExportOptions options;
    options.output = folder.path / name;
    write_gltf_camera(path_file, options);
    CHECK_THROWS_WITH(write_gltf_camera(path_file, options), Catch::Contains("exists; pass --overwrite"));

    const GltfFile exported(options.output);
    const Json& root = exported.json();
    CHECK(root["cameras"][0]["perspective"]["aspectRatio"].get<double>() == Approx(1280.0 / 720.0));
    CHECK(root["extensionsUsed"][0] == "KHR_animation_pointer");  // the vfov changes
    REQUIRE(root["animations"][0]["channels"].size() == 3);
    CHECK(root["animations"][0]["channels"][2]["target"]["path"] == "pointer");

    const CameraImport stored = import_gltf_camera(options.output, {});
    CHECK(Json::parse(stored.path_text) == Json::parse(text));

    CameraImportOptions resample;
    resample.resample = true;
    resample.fps = original.fps;
    const CameraPath sampled = parse_path_text(import_gltf_camera(options.output, resample).path_text, "sampled");
    const PoseError error = compare_shots(original, sampled);
    INFO("position " << error.position << " of the size, rotation " << error.rotation << " rad, vfov " << error.vfov);
    CHECK(error.position < 1e-6);
    CHECK(error.rotation < 1e-6);
    CHECK(error.vfov < 1e-5);  // float32 radians
  }
}

TEST_CASE("camera round trip: --scene writes a copy of the scene with the camera added", "[render][interchange]") {
  const TempFolder folder("camera_scene_copy");
  const fs::path scene = kSource / "scenes/colonnade.glb";
  CameraExportOptions options;
  options.scene = scene;
  for (const char* name : {"with_camera.glb", "with_camera.gltf"}) {
    INFO(name);
    options.output = folder.path / name;
    write_gltf_camera(kSource / "paths/flythrough.json", options);
    const GltfFile original(scene), copy(options.output);
    CHECK(copy.json()["meshes"].size() == original.json()["meshes"].size());
    CHECK(copy.json()["nodes"].size() == original.json()["nodes"].size() + 1);
    CHECK(copy.json()["cameras"].size() == original.json()["cameras"].size() + 1);
    // The scene's own camera is still there, and the new one imports by name.
    CHECK_NOTHROW(GltfCameraRig(copy, {"entrance_camera", ""}));
    CameraImportOptions import_options;
    import_options.choice.camera = kExportedCameraName;
    import_options.resample = true;
    const CameraPath sampled = parse_path_text(import_gltf_camera(options.output, import_options).path_text, "sampled");
    const PoseError error = compare_shots(load_path_file(kSource / "paths/flythrough.json"), sampled);
    CHECK(error.position < 1e-6);
    CHECK(error.rotation < 1e-6);
  }
}
