// The module layers of docs/architecture.md hold in src/, and the check would
// notice if they did not: a planted wrong-way include, a third-party header in
// the wrong module and a cycle in the table are each reported by file and line.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "layer_check.hpp"

using namespace camanim::testing;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = CAMANIM_SOURCE_DIR;

std::string all_of(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& problem : problems) text += problem + "\n";
  return text;
}

// A copy of src/ to plant violations in.
struct SourceCopy {
  fs::path root = fs::temp_directory_path() / ("camanim-test-layers-" + std::to_string(::getpid()));
  SourceCopy() {
    fs::remove_all(root);
    fs::copy(kSource / "src", root, fs::copy_options::recursive);
  }
  ~SourceCopy() {
    std::error_code ignored;
    fs::remove_all(root, ignored);
  }
  void plant(const std::string& file, const std::string& text) const { std::ofstream(root / file) << text; }
};

}  // namespace

TEST_CASE("architecture: includes point one way", "[unit][architecture]") {
  const auto table = read_module_table(kSource / "docs" / "architecture.md");
  CHECK(table.count("base") == 1);
  CHECK(table.at("base").may_include.empty());
  CHECK(table.at("image").third_party.count("OpenImageIO") == 1);
  const std::vector<std::string> problems = check_layers(kSource / "src", table);
  INFO(all_of(problems));
  CHECK(problems.empty());
}

TEST_CASE("architecture: a planted wrong-way include is reported with its file and line", "[unit][architecture]") {
  const auto table = read_module_table(kSource / "docs" / "architecture.md");
  const SourceCopy copy;
  copy.plant("camanim/image/planted.cpp", "// planted\n#include \"camanim/render/renderer.hpp\"\n");
  const std::string problems = all_of(check_layers(copy.root, table));
  CHECK_THAT(problems, Contains("camanim/image/planted.cpp:2: includes camanim/render/renderer.hpp, but image may include only: base"));
}

TEST_CASE("architecture: third-party headers stay in their modules", "[unit][architecture]") {
  const auto table = read_module_table(kSource / "docs" / "architecture.md");
  const SourceCopy copy;
  copy.plant("camanim/overlay/planted.cpp", "#include <embree3/rtcore.h>\n");
  copy.plant("camanim/render/planted.cpp", "#include \"camanim/scene/gltf_context.hpp\"\n");
  const std::string problems = all_of(check_layers(copy.root, table));
  CHECK_THAT(problems, Contains("camanim/overlay/planted.cpp:1: includes <embree3/rtcore.h> (Embree), but overlay may use only: nothing"));
  CHECK_THAT(problems, Contains("camanim/render/planted.cpp:1: includes camanim/scene/gltf_context.hpp, which brings tinygltf out of its module scene"));
}

TEST_CASE("architecture: a cycle in the table and an undocumented module are reported", "[unit][architecture]") {
  auto table = read_module_table(kSource / "docs" / "architecture.md");
  table["base"].may_include.insert("anim");
  CHECK_THAT(all_of(check_layers(kSource / "src", table)), Contains("the module table has a cycle: anim -> base -> anim"));
  table = read_module_table(kSource / "docs" / "architecture.md");
  const SourceCopy copy;
  fs::create_directories(copy.root / "camanim" / "newmodule");
  copy.plant("camanim/newmodule/x.cpp", "#include \"camanim/base/errors.hpp\"\n");
  CHECK_THAT(all_of(check_layers(copy.root, table)), Contains("newmodule: a module folder missing from the table"));
}
