// KHR_materials_clearcoat in the loader: the Khronos ClearCoatTest model (from
// Debian's assimp-testmodels, where installed) and hand-written bad values.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "camanim/base/errors.hpp"
#include "camanim/scene/gltf_loader.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using camanim::InputError;
using camanim::load_gltf;
using camanim::Scene;

namespace {

fs::path data_file(const char* name) { return fs::path(CAMANIM_TEST_DATA) / "scene" / "data" / name; }

const fs::path kClearCoatTest = "/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf";

std::size_t warnings_containing(const Scene& scene, const std::string& text) {
  return static_cast<std::size_t>(std::count_if(scene.warnings.begin(), scene.warnings.end(),
                                                [&](const std::string& w) { return w.find(text) != std::string::npos; }));
}

}  // namespace

TEST_CASE("scene: KHR_materials_clearcoat factors and textures of ClearCoatTest", "[unit]") {
  if (!fs::exists(kClearCoatTest)) {
    if (std::getenv("CI")) FAIL("assimp-testmodels are missing under CI: " << kClearCoatTest);
    WARN("ClearCoatTest not installed (" << kClearCoatTest << "); test skipped");
    return;
  }
  const Scene scene = load_gltf(kClearCoatTest);
  REQUIRE(scene.materials.size() == 19);
  // Simple_Base has no coat; Simple_Coated has factor 1 and roughness 0.03, no textures.
  CHECK(scene.materials[0].clearcoat_factor == 0.0f);
  CHECK(scene.materials[1].clearcoat_factor == 1.0f);
  CHECK(scene.materials[1].clearcoat_roughness_factor == Approx(0.03f));
  CHECK_FALSE(scene.materials[1].clearcoat_texture.present());
  CHECK_FALSE(scene.materials[1].clearcoat_roughness_texture.present());
  // Partial_Coated: clearcoatTexture (textures[0]); RoughVariations_Coated: clearcoatRoughnessTexture.
  CHECK(scene.materials[4].clearcoat_texture.present());
  CHECK_FALSE(scene.materials[4].clearcoat_roughness_texture.present());
  CHECK(scene.materials[7].clearcoat_roughness_factor == 1.0f);
  CHECK(scene.materials[7].clearcoat_roughness_texture.present());
  CHECK_FALSE(scene.materials[7].clearcoat_texture.present());
  // CoatNorm_Coated and SharedNorm_Coated have a coat normal map, BaseNorm_Coated only a base one.
  CHECK(scene.materials[13].clearcoat_normal_texture.present());
  CHECK(scene.materials[13].clearcoat_normal_texture.scale == 1.0f);
  CHECK_FALSE(scene.materials[13].normal_texture.present());
  CHECK(scene.materials[16].clearcoat_normal_texture.present());
  CHECK_FALSE(scene.materials[10].clearcoat_normal_texture.present());
  CHECK(scene.materials[10].normal_texture.present());
  CHECK(warnings_containing(scene, "KHR_materials_clearcoat") == 0);
}

TEST_CASE("scene: bad KHR_materials_clearcoat values are clamped with a warning or refused in one line", "[unit]") {
  const Scene clamped = load_gltf(data_file("clearcoat_clamped.gltf"));
  REQUIRE(clamped.materials.size() == 1);
  CHECK(clamped.materials[0].clearcoat_factor == 1.0f);
  CHECK(clamped.materials[0].clearcoat_roughness_factor == 0.25f);
  REQUIRE(warnings_containing(clamped, "clearcoatFactor") == 1);
  CHECK(warnings_containing(clamped, "outside [0, 1]") == 1);

  const auto error_of = [](const char* name) {
    try {
      load_gltf(data_file(name));
    } catch (const InputError& e) {
      const std::string message = e.what();
      CHECK(message.find('\n') == std::string::npos);
      CHECK_THAT(message, Contains(name));
      return message;
    }
    FAIL("no InputError for " << name);
    return std::string();
  };
  CHECK_THAT(error_of("clearcoat_not_number.gltf"),
             Contains("materials[0].extensions.KHR_materials_clearcoat.clearcoatRoughnessFactor") &&
                 Contains("not a finite number"));
  CHECK_THAT(error_of("clearcoat_bad_texture.gltf"),
             Contains("KHR_materials_clearcoat.clearcoatTexture.index") && Contains("texture 3 does not exist"));
}
