// Scenes loaded once per run and their RenderScenes built once per lighting,
// shared by every shot that uses them (a regression run renders many cases
// over one scene), with the content hashes that frame fingerprints use.
#pragma once

#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "camanim/pipeline/shot_spec.hpp"
#include "camanim/render/renderer.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim {

struct LoadedScene {
  const Scene* scene = nullptr;
  // Shared by the sessions of a run; a session poses its animated instances
  // before each frame (RenderScene::pose), so sessions render one at a time.
  RenderScene* render_scene = nullptr;
  // Hash of everything outside the settings that changes pixels: the scene
  // file's contents and the environment map's.
  std::string content_hash;
  double load_seconds = 0.0;   // reading the scene and the environment map (0 when shared)
  double build_seconds = 0.0;  // BVH, lights, environment (0 when shared)
};

class SceneLibrary {
 public:
  SceneLibrary() = default;
  // `log_is_terminal`: while a scene loads and its BVH builds, a line on the
  // terminal says so (rewritten, then cleared: a load error stays one line).
  explicit SceneLibrary(bool log_is_terminal) : log_is_terminal_(log_is_terminal) {}
  SceneLibrary(const SceneLibrary&) = delete;
  SceneLibrary& operator=(const SceneLibrary&) = delete;

  // The scene of `spec` (file, scene index, leniency) built for its lighting;
  // loads and builds only what no earlier call did. Warnings go to `log`.
  // Throws InputError for unreadable scenes or environment maps.
  LoadedScene get(const ShotSpec& spec, std::ostream& log);

  // The content hash of `spec`'s inputs when the caller has computed it already
  // (render hashes before loading, to set up-to-date frames aside): get() then
  // does not read the scene's files a second time to hash them.
  void know_content_hash(const ShotSpec& spec, std::string content_hash);

  int scenes_loaded() const { return static_cast<int>(scenes_.size()); }
  int builds() const { return static_cast<int>(render_scenes_.size()); }

 private:
  struct SceneEntry {
    std::unique_ptr<Scene> scene;
  };
  struct RenderEntry {
    std::unique_ptr<RenderScene> render_scene;
    std::string content_hash;
  };
  bool log_is_terminal_ = false;
  std::map<std::string, std::string> known_hashes_;  // by content_key()
  std::map<std::string, SceneEntry> scenes_;
  // Declared after scenes_, so destroyed first: each RenderScene points into its Scene.
  std::map<std::string, RenderEntry> render_scenes_;
};

}  // namespace camanim
