// The external files of a glTF scene, found without loading it, and the
// fingerprint that hashes them: a changed .bin or texture re-renders a shot's
// frames; moving the scene's folder does not.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "camanim/pipeline/shot_fingerprint.hpp"
#include "camanim/scene/gltf_resources.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using camanim::testing::TempFolder;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

const std::string kJson =
    R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "mesh%20data.bin", "byteLength": 4}, {"uri": "data:application/octet-stream;base64,AAAA", "byteLength": 3}],
        "images": [{"uri": "textures/wood.png"}, {"bufferView": 0, "mimeType": "image/png"}]})";

// A GLB whose JSON chunk is `json` (padded with spaces) and whose BIN chunk is 4 bytes.
std::string glb_with(std::string json) {
  while (json.size() % 4 != 0) json += ' ';
  const auto u32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff), static_cast<char>((v >> 16) & 0xff),
                       static_cast<char>(v >> 24)};
  };
  const std::string bin(4, '\0');
  const auto total = static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size());
  return "glTF" + u32(2) + u32(total) + u32(static_cast<std::uint32_t>(json.size())) + "JSON" + json +
         u32(static_cast<std::uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
}

ShotSpec shot_of(const fs::path& scene) {
  ShotSpec spec;
  spec.scene_file = scene;
  return spec;
}

}  // namespace

TEST_CASE("gltf resources: a .gltf's and a GLB's external buffers and images, decoded and resolved", "[unit]") {
  const TempFolder folder("gltf_resources");
  write(folder.path / "scene.gltf", kJson);
  write(folder.path / "scene.glb", glb_with(kJson));
  const std::vector<fs::path> expected{folder.path / "mesh data.bin", folder.path / "textures/wood.png"};
  CHECK(gltf_external_resources(folder.path / "scene.gltf") == expected);
  CHECK(gltf_external_resources(folder.path / "scene.glb") == expected);
  // What the loader must refuse gives no list here (and no exception).
  write(folder.path / "broken.gltf", "{\"buffers\": [");
  CHECK(gltf_external_resources(folder.path / "broken.gltf").empty());
  CHECK(gltf_external_resources(folder.path / "missing.gltf").empty());
  write(folder.path / "deep.gltf", std::string(100000, '[') + std::string(100000, ']'));
  CHECK(gltf_external_resources(folder.path / "deep.gltf").empty());
}

TEST_CASE("fingerprint: a .gltf's buffers and textures are part of the scene's content hash", "[unit]") {
  const TempFolder folder("gltf_resources_hash");
  const fs::path scene = folder.path / "a" / "scene.gltf";
  write(scene, kJson);
  write(folder.path / "a" / "mesh data.bin", "1234");
  write(folder.path / "a" / "textures" / "wood.png", "png bytes");
  const std::string original = shot_content_hash(shot_of(scene));

  write(folder.path / "a" / "textures" / "wood.png", "other png bytes");  // a repainted texture
  const std::string repainted = shot_content_hash(shot_of(scene));
  CHECK(repainted != original);
  write(folder.path / "a" / "mesh data.bin", "5678");  // re-exported geometry
  CHECK(shot_content_hash(shot_of(scene)) != repainted);
  fs::remove(folder.path / "a" / "mesh data.bin");  // missing: hashed as such (the loader then refuses the scene)
  const std::string missing = shot_content_hash(shot_of(scene));
  CHECK(missing != original);

  // The same files in another folder hash the same: the location is not content.
  write(folder.path / "a" / "mesh data.bin", "1234");
  write(folder.path / "a" / "textures" / "wood.png", "png bytes");
  fs::rename(folder.path / "a", folder.path / "b");
  CHECK(shot_content_hash(shot_of(folder.path / "b" / "scene.gltf")) == original);
}

TEST_CASE("fingerprint: a resource outside the scene's folder is read only with --allow-outside-uris", "[unit]") {
  const TempFolder folder("gltf_resources_outside");
  const fs::path scene = folder.path / "scene" / "scene.gltf";
  write(scene, R"({"asset": {"version": "2.0"}, "buffers": [{"uri": "../outside.bin", "byteLength": 4}]})");
  write(folder.path / "outside.bin", "1234");
  ShotSpec spec = shot_of(scene);
  const std::string confined = shot_content_hash(spec);
  spec.allow_outside_uris = true;
  const std::string allowed = shot_content_hash(spec);
  write(folder.path / "outside.bin", "5678");
  CHECK(shot_content_hash(spec) != allowed);
  spec.allow_outside_uris = false;
  CHECK(shot_content_hash(spec) == confined);  // never read: the loader refuses it
}

