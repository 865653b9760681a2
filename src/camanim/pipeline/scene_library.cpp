#include "camanim/pipeline/scene_library.hpp"

#include <chrono>

#include "camanim/image/float_image.hpp"
#include "camanim/pipeline/shot_fingerprint.hpp"
#include "camanim/scene/gltf_loader.hpp"

namespace camanim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A line on a terminal while something slow runs (large scenes take seconds to
// load), blanked when it ends, also by an exception: the error that follows
// stays the only line.
class StatusLine {
 public:
  StatusLine(std::ostream& log, bool terminal, const std::string& text) : log_(log), length_(terminal ? text.size() + 12 : 0) {
    if (terminal) log_ << "\rcamanim: " << text << " ..." << std::flush;
  }
  ~StatusLine() {
    if (length_ > 0) log_ << '\r' << std::string(length_, ' ') << '\r' << std::flush;
  }
  StatusLine(const StatusLine&) = delete;
  StatusLine& operator=(const StatusLine&) = delete;

 private:
  std::ostream& log_;
  std::size_t length_;
};

// What shot_content_hash reads: the scene file (and its resources, which the
// confinement decides), the scene index, the environment map.
std::string content_key(const ShotSpec& spec) {
  const EnvironmentSettings& environment = spec.settings.lighting.environment;
  return spec.scene_file.string() + "|" + std::to_string(spec.scene_index) + (spec.allow_outside_uris ? "|outside" : "") +
         (environment.kind == EnvironmentKind::map ? "|" + environment.map.string() : std::string());
}

}  // namespace

void SceneLibrary::know_content_hash(const ShotSpec& spec, std::string content_hash) {
  known_hashes_[content_key(spec)] = std::move(content_hash);
}

LoadedScene SceneLibrary::get(const ShotSpec& spec, std::ostream& log) {
  LoadedScene loaded;
  const auto load_start = Clock::now();
  const std::string scene_key =
      spec.scene_file.string() + "|" + std::to_string(spec.scene_index) + "|" + (spec.lenient ? "lenient" : "strict") +
      (spec.allow_outside_uris ? "|outside" : "");
  auto scene = scenes_.find(scene_key);
  if (scene == scenes_.end()) {
    GltfLoadOptions options;
    options.scene_index = spec.scene_index;
    options.lenient = spec.lenient;
    options.allow_outside_uris = spec.allow_outside_uris;
    SceneEntry entry;
    {
      const StatusLine status(log, log_is_terminal_, "loading " + spec.scene_file.string());
      entry.scene = std::make_unique<Scene>(load_gltf(spec.scene_file, options));
    }
    for (const std::string& warning : entry.scene->warnings) log << "camanim: warning: " << warning << '\n';
    scene = scenes_.emplace(scene_key, std::move(entry)).first;
  }

  const LightingSettings& lighting = spec.settings.lighting;
  const bool has_map = lighting.environment.kind == EnvironmentKind::map;
  std::string render_key = scene_key;
  render_key += '|';
  render_key += describe_lighting(lighting);
  if (has_map) {
    render_key += '|';
    render_key += lighting.environment.map.string();
  }
  auto built = render_scenes_.find(render_key);
  if (built == render_scenes_.end()) {
    FloatImage environment_map;
    if (has_map) environment_map = read_float_image(lighting.environment.map);
    // The same hash ShotFingerprints computes without loading anything.
    const auto known = known_hashes_.find(content_key(spec));
    std::string content_hash = known != known_hashes_.end() ? known->second : shot_content_hash(spec);
    loaded.load_seconds = seconds_since(load_start);
    const StatusLine status(log, log_is_terminal_, "building the BVH of " + spec.scene_file.string());
    const auto build_start = Clock::now();
    RenderEntry entry{std::make_unique<RenderScene>(*scene->second.scene, lighting, std::move(environment_map)), std::move(content_hash)};
    loaded.build_seconds = seconds_since(build_start);
    built = render_scenes_.emplace(render_key, std::move(entry)).first;
  }
  loaded.scene = scene->second.scene.get();
  loaded.render_scene = built->second.render_scene.get();
  loaded.content_hash = built->second.content_hash;
  return loaded;
}

}  // namespace camanim
