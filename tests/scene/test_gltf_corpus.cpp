// Robustness: every file of the shared glTF corpus (Khronos glTF-Validator test
// assets, tinygltf's bounds-checking models) either loads or is refused with a
// one-line InputError; no other exception, no crash, no hang.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "camanim/base/errors.hpp"
#include "camanim/scene/gltf_loader.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> gltf_files_under(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const fs::path& path = entry.path();
    if (entry.is_regular_file() && (path.extension() == ".gltf" || path.extension() == ".glb")) {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct Tally {
  int loaded = 0;
  int refused = 0;
};

Tally load_all(const fs::path& root, bool lenient) {
  Tally tally;
  for (const fs::path& file : gltf_files_under(root)) {
    INFO(file.string());
    camanim::GltfLoadOptions options;
    options.lenient = lenient;
    try {
      const camanim::Scene scene = camanim::load_gltf(file, options);
      CHECK(scene.instanced_triangle_count() > 0);
      ++tally.loaded;
    } catch (const camanim::InputError& e) {
      const std::string message = e.what();
      CHECK(message.find('\n') == std::string::npos);
      CHECK(message.rfind(file.string(), 0) == 0);  // starts with the file
      CHECK(message.size() > file.string().size() + 2);
      ++tally.refused;
    } catch (const std::exception& e) {
      FAIL_CHECK("unexpected exception type: " << e.what());
    }
  }
  return tally;
}

// The corpus folder `name`, or nullopt when it is missing outside CI. Under CI
// (the CI environment variable set, as .ci/run does) a missing corpus fails:
// a robustness check that silently skips is worse than none.
std::optional<fs::path> corpus_folder(const std::string& name) {
  const fs::path root = fs::path(CAMANIM_CORPUS_DIR) / name;
  if (fs::is_directory(root)) return root;
  if (std::getenv("CI") != nullptr) FAIL("corpus not found at " << root << " (configure with -DCAMANIM_CORPUS_DIR=...)");
  WARN("corpus not found at " << root << "; test skipped (it fails under CI)");
  return std::nullopt;
}

}  // namespace

TEST_CASE("scene: every Khronos glTF-Validator corpus file loads or throws a one-line InputError", "[render][slow]") {
  const auto found = corpus_folder("khronos-gltf-validator");
  if (!found) return;
  const fs::path& root = *found;
  const auto start = std::chrono::steady_clock::now();
  const Tally strict = load_all(root, false);
  const Tally lenient = load_all(root, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO("loaded " << strict.loaded << ", refused " << strict.refused << " in " << seconds << " s");
  CHECK(strict.loaded + strict.refused >= 150);  // the README lists 165 assets
  // The corpus README: none holds a mesh reachable from a scene.
  CHECK(strict.loaded == 0);
  CHECK(lenient.loaded == 0);
  CHECK(seconds < 20.0);
}

TEST_CASE("scene: tinygltf bounds-checking models are refused cleanly, its regression GLB loads", "[render]") {
  const auto found = corpus_folder("tinygltf");
  if (!found) return;
  const fs::path& root = *found;
  const Tally tally = load_all(root, false);
  // four BoundsChecking files are broken; regression/zero-sized-bin-chunk-issue-440.glb is valid
  CHECK(tally.refused == 4);
  CHECK(tally.loaded == 1);
}
