// glTF loader: hand-written files in tests/scene/data (see make_test_files.py there)
// and third-party models from Debian's assimp-testmodels, read where installed.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "camanim/base/errors.hpp"
#include "camanim/scene/gltf_loader.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using camanim::GltfLoadOptions;
using camanim::InputError;
using camanim::load_gltf;
using camanim::Scene;

namespace {

fs::path data_file(const char* name) { return fs::path(CAMANIM_TEST_DATA) / "scene" / "data" / name; }

const fs::path kAssimpModels = "/usr/share/assimp/models/glTF2";

// Catch2 v2 has no SKIP: warn and let the caller return.
bool have_assimp_models() {
  if (fs::is_directory(kAssimpModels)) return true;
  WARN("assimp-testmodels not installed (" << kAssimpModels << "); test skipped");
  return false;
}

// The InputError message of loading `file`, checked to be one line naming the file.
std::string load_error(const fs::path& file, const GltfLoadOptions& options = {}) {
  try {
    load_gltf(file, options);
  } catch (const InputError& e) {
    const std::string message = e.what();
    CHECK(message.find('\n') == std::string::npos);
    CHECK_THAT(message, Contains(file.string()));
    return message;
  }
  FAIL("no InputError for " << file);
  return {};
}

void check_vec(const glm::dvec3& actual, const glm::dvec3& expected, double eps = 1e-6) {
  INFO("actual (" << actual.x << ", " << actual.y << ", " << actual.z << ") expected (" << expected.x << ", "
                  << expected.y << ", " << expected.z << ")");
  CHECK(glm::length(actual - expected) <= eps);
}

glm::dvec3 apply(const glm::dmat4& world_from_object, const glm::dvec3& p) {
  return glm::dvec3(world_from_object * glm::dvec4(p, 1.0));
}

}  // namespace

TEST_CASE("scene: node TRS and matrix compose alike, a shared mesh is stored once", "[unit]") {
  const Scene scene = load_gltf(data_file("hierarchy.gltf"));
  REQUIRE(scene.meshes.size() == 1);
  REQUIRE(scene.instances.size() == 3);
  for (const auto& instance : scene.instances) CHECK(instance.mesh == 0);
  // depth-first order: node 0 (TRS), its child node 2, then node 1 (node 0's transform as a matrix)
  REQUIRE(scene.instances[0].node == 0);
  REQUIRE(scene.instances[1].node == 2);
  REQUIRE(scene.instances[2].node == 1);
  const glm::dmat4& trs = scene.instances[0].world_from_object;
  const glm::dmat4& matrix = scene.instances[2].world_from_object;
  for (int c = 0; c < 4; ++c) check_vec(glm::dvec3(trs[c]), glm::dvec3(matrix[c]), 1e-12);
  check_vec(apply(trs, {1, 0, 0}), {1, 2, 1});  // T(1,2,3) R_y(90 deg) S(2)
  // node 2 is node 0's child: parent * T(0,0,1)
  check_vec(apply(scene.instances[1].world_from_object, {0, 0, 0}), {3, 2, 3});
  CHECK(scene.unique_triangle_count() == 1);
  CHECK(scene.instanced_triangle_count() == 3);
  check_vec(scene.world_bounds.lower, {1, 2, 1});
  check_vec(scene.world_bounds.upper, {3, 4, 3});
  CHECK(scene.warnings.empty());
}

TEST_CASE("scene: triangle strips and fans become lists, other modes are skipped with one warning", "[unit]") {
  const Scene scene = load_gltf(data_file("topology.gltf"));
  REQUIRE(scene.meshes.size() == 1);
  REQUIRE(scene.meshes[0].primitives.size() == 2);
  // glTF spec: strip triangle i = {v_i, v_(i+1+i%2), v_(i+2-i%2)}; fan i = {v_(i+1), v_(i+2), v_0}
  CHECK(scene.meshes[0].primitives[0].indices == std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4});
  CHECK(scene.meshes[0].primitives[1].indices == std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0});
  CHECK(scene.instanced_triangle_count() == 6);
  REQUIRE(scene.warnings.size() == 1);
  CHECK_THAT(scene.warnings[0], Contains("skipped 2 primitive"));
  // strip winding alternates, so every strip triangle faces like the first (-Z
  // for this zig-zag); the fan's vertices go counter-clockwise (+Z)
  for (const glm::vec3& n : scene.meshes[0].primitives[0].normals) check_vec(glm::dvec3(n), {0, 0, -1});
  for (const glm::vec3& n : scene.meshes[0].primitives[1].normals) check_vec(glm::dvec3(n), {0, 0, 1});
}

TEST_CASE("scene: sparse accessors, normalized integer attributes and byteStride", "[unit]") {
  const Scene scene = load_gltf(data_file("attributes.gltf"));
  REQUIRE(scene.meshes.size() == 1);
  const auto& primitive = scene.meshes[0].primitives.at(0);
  REQUIRE(primitive.positions.size() == 3);
  // base (0,0,0) (1,0,0) (0,1,0); sparse replaces elements 2 and 0
  check_vec(glm::dvec3(primitive.positions[0]), {-1, -1, 0});
  check_vec(glm::dvec3(primitive.positions[1]), {1, 0, 0});
  check_vec(glm::dvec3(primitive.positions[2]), {0, 5, 0});
  // normalized ubyte texcoords, stride 4: (0,255) (255,0) (51,102) / 255
  REQUIRE(primitive.texcoords0.size() == 3);
  CHECK(primitive.texcoords0[0] == glm::vec2(0.0f, 1.0f));
  CHECK(primitive.texcoords0[1] == glm::vec2(1.0f, 0.0f));
  CHECK(primitive.texcoords0[2].x == Approx(0.2f));
  CHECK(primitive.texcoords0[2].y == Approx(0.4f));
  // sparse accessor without bufferView: zeros except element 1
  REQUIRE(primitive.texcoords1.size() == 3);
  CHECK(primitive.texcoords1[0] == glm::vec2(0.0f));
  CHECK(primitive.texcoords1[1] == glm::vec2(0.25f, 0.75f));
  // normalized ushort VEC3 colours get alpha 1
  REQUIRE(primitive.colors.size() == 3);
  CHECK(primitive.colors[0] == glm::vec4(1, 0, 0, 1));
  CHECK(primitive.colors[1] == glm::vec4(0, 1, 0, 1));
  CHECK(primitive.colors[2] == glm::vec4(0, 0, 1, 1));
  CHECK(primitive.indices == std::vector<std::uint32_t>{0, 1, 2});
}

TEST_CASE("scene: missing normals are computed area-weighted; negative scale marks the instance mirrored", "[unit]") {
  const Scene scene = load_gltf(data_file("normals.gltf"));
  REQUIRE(scene.meshes.size() == 1);
  const auto& normals = scene.meshes[0].primitives.at(0).normals;
  REQUIRE(normals.size() == 4);
  // shared vertices: normalize(1 * (0,0,1) + 3 * (0,1,0)), see make_test_files.py
  const glm::dvec3 shared = glm::normalize(glm::dvec3(0, 3, 1));
  check_vec(glm::dvec3(normals[0]), shared);
  check_vec(glm::dvec3(normals[1]), shared);
  check_vec(glm::dvec3(normals[2]), {0, 0, 1});
  check_vec(glm::dvec3(normals[3]), {0, 1, 0});
  REQUIRE(scene.instances.size() == 2);
  CHECK_FALSE(scene.instances[0].mirrored);
  CHECK(scene.instances[1].mirrored);
  CHECK(scene.instances[1].mesh == scene.instances[0].mesh);
  check_vec(scene.world_bounds.lower, {-2, 0, 0});
  check_vec(scene.world_bounds.upper, {2, 1, 3});
}

TEST_CASE("scene: materials, samplers, texture transform, lights and cameras", "[unit]") {
  const Scene scene = load_gltf(data_file("features.gltf"));
  INFO(scene.warnings.size() << " warnings");
  CHECK(scene.warnings.empty());
  REQUIRE(scene.materials.size() == 1);
  const camanim::Material& m = scene.materials[0];
  CHECK(m.name == "all");
  CHECK(m.base_color_factor == glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
  CHECK(m.metallic_factor == Approx(0.2f));
  CHECK(m.roughness_factor == Approx(0.7f));
  CHECK(m.emissive_factor == glm::vec3(1.0f, 0.5f, 0.0f));
  CHECK(m.emissive_strength == 4.0f);
  CHECK(m.alpha_mode == camanim::AlphaMode::mask);
  CHECK(m.alpha_cutoff == Approx(0.3f));
  CHECK(m.double_sided);

  REQUIRE(scene.images.size() == 2);  // the bufferView PNG and rgba8.png
  const camanim::TextureRef& base = m.base_color_texture;
  REQUIRE(base.present());
  CHECK(base.texcoord == 1);  // KHR_texture_transform.texCoord overrides 0
  CHECK(base.wrap_s == camanim::WrapMode::clamp_to_edge);
  CHECK(base.wrap_t == camanim::WrapMode::mirrored_repeat);
  CHECK(base.mag_filter == camanim::FilterMode::nearest);
  CHECK(base.min_filter == camanim::FilterMode::nearest);  // NEAREST_MIPMAP_LINEAR
  CHECK(base.mipmap == camanim::MipmapMode::linear);
  REQUIRE(base.transform.has_value());
  CHECK(base.transform->offset == glm::vec2(0.5f, 0.25f));
  CHECK(base.transform->rotation == Approx(0.3f));
  CHECK(base.transform->scale == glm::vec2(2.0f, 3.0f));

  const camanim::TextureRef& mr = m.metallic_roughness_texture;
  REQUIRE(mr.present());
  CHECK(mr.texcoord == 1);
  CHECK(mr.wrap_s == camanim::WrapMode::repeat);
  CHECK(mr.mag_filter == camanim::FilterMode::linear);
  CHECK_FALSE(mr.transform.has_value());
  CHECK(mr.image != base.image);
  CHECK(m.normal_texture.present());
  CHECK(m.normal_texture.scale == 0.5f);
  CHECK(m.occlusion_texture.image == base.image);  // same glTF image, decoded once
  CHECK(m.occlusion_texture.scale == 0.25f);
  CHECK(m.emissive_texture.image == mr.image);

  // rgba8.png, row 0 at the top, alpha unassociated
  const camanim::TextureImage& image = scene.images[std::size_t(base.image)];
  REQUIRE(image.width == 2);
  REQUIRE(image.height == 2);
  CHECK(image.rgba == std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 255, 255, 255, 0});

  REQUIRE(scene.lights.size() == 3);  // depth-first node order: sun, spot, bulb
  const auto& sun = scene.lights[0];
  CHECK(sun.type == camanim::LightType::directional);
  CHECK(sun.color == glm::vec3(1.0f, 0.5f, 0.25f));
  CHECK(sun.intensity == 3.0f);
  check_vec(sun.direction, {0, -1, 0});  // node -Z after R_x(-90 deg)
  const auto& spot = scene.lights[1];
  CHECK(spot.type == camanim::LightType::spot);
  CHECK(spot.range == 20.0f);
  CHECK(spot.inner_cone_angle == Approx(0.1f));
  CHECK(spot.outer_cone_angle == Approx(0.5f));
  check_vec(spot.position, {0, 4, 0});
  check_vec(spot.direction, {0, 0, -1});
  const auto& bulb = scene.lights[2];
  CHECK(bulb.type == camanim::LightType::point);
  check_vec(bulb.position, {0, 1, 4});  // child of the camera node: T(0,1,5) R_y(90) (1,0,0)

  REQUIRE(scene.cameras.size() == 2);
  const auto& persp = scene.cameras[0];
  CHECK(persp.name == "persp");
  CHECK(persp.perspective);
  CHECK(persp.yfov == 0.5);
  CHECK(persp.aspect_ratio == 1.5);
  CHECK(persp.znear == Approx(0.1));
  CHECK(persp.zfar == 0.0);
  check_vec(glm::dvec3(persp.world_from_camera[3]), {0, 1, 5});
  check_vec(glm::dvec3(persp.world_from_camera * glm::dvec4(0, 0, -1, 0)), {-1, 0, 0});  // looks down -X
  const auto& ortho = scene.cameras[1];
  CHECK_FALSE(ortho.perspective);
  CHECK(ortho.xmag == 2.0);
  CHECK(ortho.ymag == 1.0);
  CHECK(ortho.zfar == 10.0);
}

TEST_CASE("scene: a missing texture is an error, or a warning with --lenient", "[unit]") {
  const std::string message = load_error(data_file("missing_texture.gltf"));
  CHECK_THAT(message, Contains("images[0]"));
  CHECK_THAT(message, Contains("does-not-exist.png"));

  GltfLoadOptions lenient;
  lenient.lenient = true;
  const Scene scene = load_gltf(data_file("missing_texture.gltf"), lenient);
  REQUIRE(scene.materials.size() == 1);
  CHECK_FALSE(scene.materials[0].base_color_texture.present());
  CHECK(scene.images.empty());
  REQUIRE(scene.warnings.size() == 1);
  CHECK_THAT(scene.warnings[0], Contains("images[0]") && Contains("texture dropped"));
}

TEST_CASE("scene: invalid input throws InputError naming the file, the item and the problem", "[unit]") {
  CHECK_THAT(load_error(data_file("index_out_of_range.gltf")),
             Contains("meshes[0].primitives[0].indices") && Contains("index 7") && Contains("3 vertices"));
  CHECK_THAT(load_error(data_file("accessor_overrun.gltf")), Contains("/accessors/0") && Contains("/bufferViews/0"));
  CHECK_THAT(load_error(data_file("bad_node_index.gltf")), Contains("/scenes/0/nodes/0") && Contains("index 3"));
  CHECK_THAT(load_error(data_file("nan_position.gltf")),
             Contains("meshes[0].primitives[0].attributes.POSITION") && Contains("not finite"));
  CHECK_THAT(load_error(data_file("lines_only.gltf")), Contains("scenes[0]") && Contains("no triangle"));
  GltfLoadOptions scene5;
  scene5.scene_index = 5;
  CHECK_THAT(load_error(data_file("hierarchy.gltf"), scene5), Contains("scenes[5]") && Contains("no such scene"));
  CHECK_THAT(load_error(data_file("no-such-file.gltf")), Contains("cannot open scene: No such file"));
  CHECK_THAT(load_error(data_file("")), Contains("cannot read scene: a directory"));
  CHECK_THAT(load_error(data_file("rgba8.png")), Contains("invalid JSON"));
}

// Expected values computed independently of tinygltf and camanim by
// tests/scene/data/engine_stats.py (python3, json/struct only) on the installed
// 2CylinderEngine.glb: unique triangles = index counts / 3 summed over all 29
// meshes (every one is used), instanced = the same over the 67 mesh nodes
// reachable from scenes[0], bounds = float positions through node matrices
// composed in double.
TEST_CASE("scene: 2CylinderEngine.glb triangle count and bounds", "[unit]") {
  if (!have_assimp_models()) return;
  const Scene scene = load_gltf(kAssimpModels / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  CHECK(scene.meshes.size() == 29);
  CHECK(scene.instances.size() == 67);
  CHECK(scene.unique_triangle_count() == 75730);
  CHECK(scene.instanced_triangle_count() == 121496);
  check_vec(scene.world_bounds.lower, {-371.692263, -180.971558, -139.999993}, 1e-4);
  check_vec(scene.world_bounds.upper, {371.692169, 92.0415617, 127.999996}, 1e-4);
  REQUIRE(scene.cameras.size() == 1);
  CHECK(scene.cameras[0].yfov == Approx(0.3143463730812073));
}

// Texels of CesiumLogoFlat.png (211 x 211, 8-bit palette) read independently of
// OIIO by tests/scene/data/png_texel.py (python3, zlib/struct only).
TEST_CASE("scene: BoxTextured in its .gltf, embedded and .glb forms", "[unit]") {
  if (!have_assimp_models()) return;
  for (const char* file : {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Embedded/BoxTextured.gltf",
                           "BoxTextured-glTF-Binary/BoxTextured.glb"}) {
    INFO(file);
    const Scene scene = load_gltf(kAssimpModels / file);
    CHECK(scene.instanced_triangle_count() == 12);
    REQUIRE(scene.materials.size() == 1);
    const camanim::TextureRef& base = scene.materials[0].base_color_texture;
    REQUIRE(base.present());
    const bool separate = std::string(file) == "BoxTextured-glTF/BoxTextured.gltf";
    // only the .gltf variant's sampler sets wrap modes (33648 and 33071); the others repeat
    CHECK(base.wrap_s == (separate ? camanim::WrapMode::mirrored_repeat : camanim::WrapMode::repeat));
    CHECK(base.wrap_t == (separate ? camanim::WrapMode::clamp_to_edge : camanim::WrapMode::repeat));
    CHECK(base.mag_filter == camanim::FilterMode::linear);
    CHECK(base.min_filter == camanim::FilterMode::nearest);  // 9986 NEAREST_MIPMAP_LINEAR
    CHECK(base.mipmap == camanim::MipmapMode::linear);
    const camanim::TextureImage& image = scene.images.at(std::size_t(base.image));
    REQUIRE(image.width == 211);
    REQUIRE(image.height == 211);
    auto texel = [&](int x, int y) {
      const std::size_t at = (std::size_t(y) * 211 + std::size_t(x)) * 4;
      return std::vector<int>(image.rgba.begin() + std::ptrdiff_t(at), image.rgba.begin() + std::ptrdiff_t(at + 4));
    };
    CHECK(texel(0, 0) == std::vector<int>{220, 220, 220, 255});
    CHECK(texel(50, 150) == std::vector<int>{92, 135, 39, 255});
    CHECK(texel(150, 60) == std::vector<int>{108, 173, 223, 255});
    check_vec(scene.world_bounds.lower, {-0.5, -0.5, -0.5});
    check_vec(scene.world_bounds.upper, {0.5, 0.5, 0.5});
  }
}

TEST_CASE("scene: assimp cameras and textureTransform models", "[unit]") {
  if (!have_assimp_models()) return;
  const Scene cameras = load_gltf(kAssimpModels / "cameras/Cameras.gltf");
  REQUIRE(cameras.cameras.size() == 2);
  CHECK(cameras.cameras[0].perspective);
  CHECK(cameras.cameras[0].yfov == Approx(0.7));
  CHECK_FALSE(cameras.cameras[1].perspective);
  check_vec(glm::dvec3(cameras.cameras[0].world_from_camera[3]), {0.5, 0.5, 3.0});

  const Scene transforms = load_gltf(kAssimpModels / "textureTransform/TextureTransformTest.gltf");
  REQUIRE(transforms.materials.size() == 9);
  const auto& offset_u = transforms.materials[0].base_color_texture;  // "Offset U"
  REQUIRE(offset_u.transform.has_value());
  CHECK(offset_u.transform->offset == glm::vec2(0.5f, 0.0f));
  const auto& rotation = transforms.materials[3].base_color_texture;  // "Rotation"
  REQUIRE(rotation.transform.has_value());
  CHECK(rotation.transform->rotation == Approx(0.39269908169872414));
  CHECK(rotation.transform->scale == glm::vec2(1.0f));
}

TEST_CASE("scene: broken assimp models are refused with one-line errors", "[unit]") {
  if (!have_assimp_models()) return;
  CHECK_THAT(load_error(kAssimpModels / "RecursiveNodes/RecursiveNodes.gltf"), Contains("cycle"));
  CHECK_THAT(load_error(kAssimpModels / "IndexOutOfRange/IndexOutOfRange.gltf"), Contains("out of range"));
  CHECK_THAT(load_error(kAssimpModels / "IndexOutOfRange/AllIndicesOutOfRange.gltf"), Contains("out of range"));
  CHECK_THAT(load_error(kAssimpModels / "MissingBin/BoxTextured.gltf"), Contains("BoxTextured0.bin"));
  CHECK_THAT(load_error(kAssimpModels / "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"),
             Contains("POSITION") && Contains("not finite"));
  CHECK_THAT(load_error(kAssimpModels / "TestNoRootNode/NoScene.gltf"), Contains("scene"));
  CHECK_THAT(load_error(kAssimpModels / "TestNoRootNode/SceneWithoutNodes.gltf"), Contains("no triangle"));
  for (const auto& entry : fs::directory_iterator(kAssimpModels / "wrongTypes")) {
    if (entry.path().extension() != ".gltf") continue;
    INFO(entry.path());
    try {
      load_gltf(entry.path());
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("scene: skins and morph targets that camanim does not play are each named in one warning and listed", "[unit]") {
  const fs::path morph_cube = kAssimpModels / "glTF-Sample-Models" / "AnimatedMorphCube-glTF" / "AnimatedMorphCube.gltf";
  const fs::path skin = kAssimpModels / "simple_skin" / "simple_skin.gltf";
  if (!fs::exists(morph_cube) || !fs::exists(skin)) {
    if (std::getenv("CI")) FAIL("assimp-testmodels are missing under CI: " << morph_cube);
    WARN("assimp-testmodels not installed; test skipped");
    return;
  }
  const auto warnings_about = [](const Scene& scene, const char* text) {
    std::size_t count = 0;
    for (const std::string& warning : scene.warnings) count += warning.find(text) != std::string::npos ? 1 : 0;
    return count;
  };
  const Scene morphing = load_gltf(morph_cube);
  // The cube's one animation drives morph-target weights only: listed, warned once, not played.
  CHECK(warnings_about(morphing, "morph-target weight channel") == 1);
  CHECK(warnings_about(morphing, "morph targets are ignored") == 1);
  REQUIRE(morphing.animation.unsupported.size() == 1);
  CHECK_FALSE(morphing.animation.moves_nodes());
  const Scene skinned = load_gltf(skin);
  CHECK(warnings_about(skinned, "skinning is not supported") == 1);
  CHECK(skinned.animation.unsupported.size() >= 1);
  // Its joints' node animation plays (it moves no drawn instance: the skinned mesh stays in its bind pose).
  CHECK(skinned.animation.moves_nodes());
  for (const std::string& warning : skinned.warnings) CHECK(warning.find('\n') == std::string::npos);
}
