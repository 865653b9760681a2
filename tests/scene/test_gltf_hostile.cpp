// Hostile glTF (issue 13): each class that once crashed or rendered silently is
// refused with one line naming the file and the item as the Khronos validator
// names it (/accessors/0/byteOffset). The files are generated here in memory.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "camanim/base/errors.hpp"
#include "camanim/scene/gltf_loader.hpp"
#include "support/temp_folder.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

namespace {

// One triangle: 3 float positions (36 bytes) and 3 ushort indices (6 + 2 padding), base64.
const char* kBuffer = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA=";

// A valid triangle scene; each argument replaces one part of it as written.
std::string triangle(const std::string& scene = "0", const std::string& accessor0 = R"("byteOffset": 0)",
                     const std::string& node = R"("mesh": 0)", const std::string& extra = "",
                     const std::string& views = R"({"buffer": 0, "byteOffset": 0, "byteLength": 36},
                                                    {"buffer": 0, "byteOffset": 36, "byteLength": 6})") {
  return R"({"asset": {"version": "2.0"}, "scene": )" + scene + R"(, "scenes": [{"nodes": [0]}],
    "nodes": [{)" + node + R"(}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "accessors": [{"bufferView": 0, )" + accessor0 + R"(, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    "bufferViews": [)" + views + R"(],
    "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,)" + kBuffer + R"("}])" + extra + "}";
}

Scene load_text(const std::string& text) {
  return load_gltf_from_memory(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()), "hostile.gltf");
}

void require_refused(const std::string& text, const std::string& item, const std::string& problem) {
  try {
    load_text(text);
    FAIL("accepted");
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find('\n') == std::string::npos);
    CHECK_THAT(message, Contains("hostile.gltf: ") && Contains(item) && Contains(problem));
  }
}

// A GLB of the triangle with the given header version and length adjustment.
std::string triangle_glb(std::uint32_t version = 2, int length_delta = 0, std::uint32_t first_chunk = 0x4E4F534A) {
  std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
    "buffers": [{"byteLength": 44}]})";
  json.append((4 - json.size() % 4) % 4, ' ');
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[4] = {0, 1, 2, 0};
  std::string bin(44, '\0');
  std::memcpy(bin.data(), positions, 36);
  std::memcpy(bin.data() + 36, indices, 8);
  std::string out = "glTF";
  const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(version);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size() + length_delta));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(first_chunk);
  out += json;
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942);
  out += bin;
  return out;
}

}  // namespace

TEST_CASE("hostile glTF: the generated triangle and GLB load", "[unit][scene][hostile]") {
  CHECK(load_text(triangle()).instanced_triangle_count() == 1);
  CHECK(load_text(triangle_glb()).instanced_triangle_count() == 1);
}

TEST_CASE("hostile glTF: nesting 100,000 deep is refused before tinygltf parses", "[unit][scene][hostile]") {
  const std::string extras = R"(, "extras": )" + std::string(100000, '[') + std::string(100000, ']');
  require_refused(triangle("0", R"("byteOffset": 0)", R"("mesh": 0)", extras), "", "nested more than 128 levels deep");
  // Moderate nesting in extras is fine.
  CHECK_NOTHROW(load_text(triangle("0", R"("byteOffset": 0)", R"("mesh": 0)",
                                   R"(, "extras": )" + std::string(100, '[') + std::string(100, ']'))));
}

TEST_CASE("hostile glTF: GLB header and chunk rules", "[unit][scene][hostile]") {
  require_refused(triangle_glb(3), "", "invalid GLB: container version 3 is not supported");
  require_refused(triangle_glb(1), "", "container version 1");
  require_refused(triangle_glb(2, 4), "", "the header declares");
  require_refused(triangle_glb(2, -4), "", "the header declares");
  require_refused(triangle_glb(2, 0, 0x004E4942), "", "the first chunk must be the JSON chunk");
  const std::string whole = triangle_glb();
  require_refused(whole.substr(0, 16), "", "truncated");
  std::string truncated = whole.substr(0, whole.size() - 8);
  const auto length = static_cast<std::uint32_t>(truncated.size());
  std::memcpy(truncated.data() + 8, &length, 4);
  require_refused(truncated, "", "past the end of the file");
}

TEST_CASE("hostile glTF: indices and offsets of the wrong JSON type", "[unit][scene][hostile]") {
  require_refused(triangle("0", R"("byteOffset": -4)"), "/accessors/0/byteOffset", "expected a non-negative integer, got -4");
  require_refused(triangle("0", R"("byteOffset": 0.5)"), "/accessors/0/byteOffset", "expected a non-negative integer");
  require_refused(triangle("0", R"("byteOffset": 0, "sparse": 1)"), "/accessors/0/sparse", "expected an object");
  require_refused(triangle("0", R"("byteOffset": 0)", R"("mesh": 0, "children": ["1"])"), "/nodes/0/children/0",
                  "expected a non-negative integer, got a string");
  require_refused(triangle("0", R"("byteOffset": 0)", R"("mesh": 0, "children": [4])"), "/nodes/0/children/0",
                  "index 4 does not exist in /nodes");
  require_refused(triangle("1e30"), "/scene", "expected a non-negative integer, got 1e+30");
  require_refused(triangle("1"), "/scene", "does not exist in /scenes");
  require_refused(triangle("0", R"("byteOffset": 0)", R"("mesh": "0")"), "/nodes/0/mesh", "got a string");
}

TEST_CASE("hostile glTF: every bufferView and accessor lies in bounds, used or not", "[unit][scene][hostile]") {
  require_refused(triangle("0", R"("byteOffset": 0)", R"("mesh": 0)", "",
                           R"({"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6},
                              {"buffer": 0, "byteOffset": 40, "byteLength": 100})"),
                  "/bufferViews/2", "runs past the end of /buffers/0 (44 bytes)");
  require_refused(triangle("0", R"("byteOffset": 4)"), "/accessors/0", "need 40 bytes of /bufferViews/0, which has 36");
  // A LINES primitive is skipped, but its accessor still has to fit.
  std::string lines = triangle();
  lines.replace(lines.find(R"("indices": 1})"), 13, R"("indices": 1}, {"attributes": {"POSITION": 2}, "mode": 1})");
  lines.replace(lines.find(R"("type": "SCALAR"})"), 17,
                R"("type": "SCALAR"}, {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"})");
  require_refused(lines, "/accessors/2", "which has 6");
}

TEST_CASE("hostile glTF: a scene of degenerate triangles has nothing to render", "[unit][scene][hostile]") {
  require_refused(triangle("0", R"("byteOffset": 0)", R"("mesh": 0, "scale": [0, 0, 0])"), "scenes[0]",
                  "every reachable triangle is degenerate");
}

TEST_CASE("hostile glTF: special files are refused without blocking", "[unit][scene][hostile]") {
  const camanim::testing::TempFolder folder("gltf_hostile");
  REQUIRE(::mkfifo((folder.path / "fifo.gltf").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(load_gltf(folder.path / "fifo.gltf"), Contains("fifo.gltf: cannot read scene: a FIFO"));
  std::filesystem::create_symlink("/dev/zero", folder.path / "zero.glb");
  CHECK_THROWS_WITH(load_gltf(folder.path / "zero.glb"), Contains("zero.glb: cannot read scene: a device"));
  // An external buffer that is a FIFO: tinygltf's read goes through the same reader.
  REQUIRE(::mkfifo((folder.path / "buffer.bin").c_str(), 0600) == 0);
  std::string text = triangle();
  const std::size_t uri = text.find("data:application");
  text.replace(uri, text.find('"', uri) - uri, "buffer.bin");
  std::ofstream(folder.path / "external.gltf") << text;
  CHECK_THROWS_WITH(load_gltf(folder.path / "external.gltf"), Contains("external.gltf") && Contains("FIFO"));
}

TEST_CASE("hostile glTF: resources stay inside the scene's folder unless allowed", "[unit][scene][hostile]") {
  const camanim::testing::TempFolder folder("gltf_confined");
  std::filesystem::create_directories(folder.path / "scene");
  std::string text = triangle();
  const std::size_t uri = text.find("data:application");
  const std::size_t uri_end = text.find('"', uri);
  // The buffer bytes, outside the scene's folder.
  const unsigned char bytes[44] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0,
                                   0, 0, 0, 0, 0, 0, 0, 0, 0x80, 0x3f, 0, 0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 0};
  std::ofstream(folder.path / "outside.bin", std::ios::binary).write(reinterpret_cast<const char*>(bytes), 44);
  std::ofstream(folder.path / "scene" / "up.gltf") << std::string(text).replace(uri, uri_end - uri, "../outside.bin");
  CHECK_THROWS_WITH(load_gltf(folder.path / "scene" / "up.gltf"),
                    Contains("up.gltf") && Contains("outside the scene's folder") && Contains("--allow-outside-uris"));
  GltfLoadOptions allowed;
  allowed.allow_outside_uris = true;
  CHECK(load_gltf(folder.path / "scene" / "up.gltf", allowed).instanced_triangle_count() == 1);
  // A symlink inside the folder that points out is refused the same way.
  std::filesystem::create_symlink(folder.path / "outside.bin", folder.path / "scene" / "link.bin");
  std::ofstream(folder.path / "scene" / "link.gltf") << std::string(text).replace(uri, uri_end - uri, "link.bin");
  CHECK_THROWS_WITH(load_gltf(folder.path / "scene" / "link.gltf"), Contains("outside the scene's folder"));
  // Inside is fine.
  std::filesystem::copy_file(folder.path / "outside.bin", folder.path / "scene" / "inside.bin");
  std::ofstream(folder.path / "scene" / "in.gltf") << std::string(text).replace(uri, uri_end - uri, "inside.bin");
  CHECK(load_gltf(folder.path / "scene" / "in.gltf").instanced_triangle_count() == 1);
}
