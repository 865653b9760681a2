#include "camanim/scene/gltf_validation.hpp"

#include <algorithm>
#include <iterator>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim::gltf {
namespace {

// Extensions whose meaning the loader implements (or that need nothing from it).
constexpr const char* kSupportedExtensions[] = {
    "KHR_lights_punctual", "KHR_texture_transform", "KHR_materials_emissive_strength",
    "KHR_mesh_quantization", "KHR_materials_clearcoat"};

}  // namespace

void check_asset(LoadContext& context) {
  const std::string& version = context.model.asset.version;
  if (version.empty() || version[0] != '2') {
    context.fail("asset.version", "glTF version \"" + version + "\" is not supported (only 2.x)");
  }
  for (const std::string& name : context.model.extensionsRequired) {
    const bool supported = std::any_of(std::begin(kSupportedExtensions), std::end(kSupportedExtensions),
                                       [&](const char* known) { return name == known; });
    if (!supported) context.fail("extensionsRequired", "extension " + name + " is not supported");
  }
  for (const std::string& name : context.model.extensionsUsed) {
    const bool supported = std::any_of(std::begin(kSupportedExtensions), std::end(kSupportedExtensions),
                                       [&](const char* known) { return name == known; });
    if (!supported) context.warn("extensionsUsed", "extension " + name + " is ignored");
  }
}

int choose_scene(const LoadContext& context) {
  const std::size_t count = context.model.scenes.size();
  if (context.options.scene_index >= 0) {
    if (std::size_t(context.options.scene_index) >= count) {
      context.fail(indexed("scenes", std::size_t(context.options.scene_index)),
                   "no such scene (the file has " + std::to_string(count) + ")");
    }
    return context.options.scene_index;
  }
  if (count == 0) context.fail("scenes", "the file defines no scene");
  if (context.model.defaultScene >= 0) {
    if (std::size_t(context.model.defaultScene) >= count) {
      context.fail("scene", "default scene " + std::to_string(context.model.defaultScene) +
                                " does not exist (the file has " + std::to_string(count) + ")");
    }
    return context.model.defaultScene;
  }
  return 0;
}

std::string tidy_parser_message(std::string line) {
  if (line.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = line.find("] ");
    if (end != std::string::npos) line.erase(0, end + 2);
  }
  return line;
}

void append_parser_warnings(const std::string& text, const std::string& file, std::vector<std::string>& out) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = first_line(text.substr(begin, end - begin));
    begin = end + 1;
    if (line.empty()) continue;
    // Missing images are reported (or raised) by the loader itself, once.
    if (line.rfind("File not found", 0) == 0 || line.rfind("Failed to load external 'uri' for image", 0) == 0) {
      continue;
    }
    out.push_back(located_message(file, "", "tinygltf: " + line));
  }
}

}  // namespace camanim::gltf
