#include "camanim/interchange/camera_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "camanim/anim/quat_math.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/interchange/gltf_file.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kZnear = 0.01;  // metres; glTF requires one, camanim does not clip

std::string lower_extension(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// Float data for the new accessors, each block 4-byte aligned in one buffer.
struct BinaryBuilder {
  std::vector<std::uint8_t> bytes;
  Json views = Json::array();
  Json accessors = Json::array();
  int view_offset = 0, accessor_offset = 0, buffer = 0;

  int add(const std::vector<float>& values, const char* type, int components, bool with_bounds) {
    const std::size_t offset = bytes.size();
    bytes.resize(offset + values.size() * sizeof(float));
    std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(float));
    views.push_back({{"buffer", buffer}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(float)}});
    Json accessor = {{"bufferView", view_offset + static_cast<int>(views.size()) - 1},
                     {"componentType", 5126},
                     {"count", values.size() / components},
                     {"type", type}};
    if (with_bounds) {
      // The spec requires min and max on animation inputs; exact float values.
      accessor["min"] = {*std::min_element(values.begin(), values.end())};
      accessor["max"] = {*std::max_element(values.begin(), values.end())};
    }
    accessors.push_back(std::move(accessor));
    return accessor_offset + static_cast<int>(accessors.size()) - 1;
  }
};

struct CameraAnimation {
  std::vector<float> times, translations, rotations, yfovs;
  bool yfov_moves = false;
  CameraPose first;
};

CameraAnimation sample_animation(const CameraPath& path, std::optional<double> fps) {
  const Shot shot(path, fps);
  CameraAnimation animation;
  Quat previous{1, 0, 0, 0};
  for (int f = 0; f < shot.frame_count(); ++f) {
    PathSample sample = shot.sample(f);
    // One hemisphere throughout: glTF LINEAR slerps the short arc anyway, but
    // tools that lerp components (and the validator's checks) expect it.
    const Quat rotation = f == 0 ? short_arc(sample.pose.rotation) : align_hemisphere(previous, sample.pose.rotation);
    previous = rotation;
    if (f == 0) {
      animation.first = sample.pose;
      animation.first.rotation = rotation;
    }
    animation.times.push_back(static_cast<float>(f / shot.fps()));
    for (int c = 0; c < 3; ++c) animation.translations.push_back(static_cast<float>(sample.pose.position[c]));
    for (const double v : quat_to_xyzw(rotation)) animation.rotations.push_back(static_cast<float>(v));
    animation.yfovs.push_back(static_cast<float>(sample.pose.vfov_degrees * kPi / 180.0));
  }
  animation.yfov_moves = std::any_of(animation.yfovs.begin(), animation.yfovs.end(),
                                     [&](float v) { return v != animation.yfovs.front(); });
  return animation;
}

std::vector<std::uint8_t> glb_bytes(const Json& json, const std::vector<std::uint8_t>& binary) {
  std::string text = json.dump();
  while (text.size() % 4) text += ' ';
  std::vector<std::uint8_t> bin = binary;
  while (bin.size() % 4) bin.push_back(0);
  std::vector<std::uint8_t> out;
  auto u32 = [&](std::uint32_t value) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  };
  const std::size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  u32(0x46546C67u);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(total));
  u32(static_cast<std::uint32_t>(text.size()));
  u32(0x4E4F534Au);  // JSON
  out.insert(out.end(), text.begin(), text.end());
  if (!bin.empty()) {
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942u);  // BIN
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

// A scene's relative URI as seen from the output's folder.
std::string rebased_uri(const std::string& uri, const fs::path& scene, const fs::path& output) {
  if (uri.rfind("data:", 0) == 0 || uri.find("://") != std::string::npos) return uri;
  const fs::path target = fs::absolute(scene).parent_path() / uri;
  return fs::relative(target, fs::absolute(output).parent_path()).generic_string();
}

void append_to(Json& root, const char* field, const Json& items) {
  if (!root.contains(field) || !root[field].is_array()) root[field] = Json::array();
  for (const Json& item : items) root[field].push_back(item);
}

}  // namespace

std::vector<std::uint8_t> export_gltf_camera(const CameraPath& path, const std::string& path_text,
                                             const CameraExportOptions& options) {
  const std::string extension = lower_extension(options.output);
  if (extension != ".gltf" && extension != ".glb")
    throw InputError(located_message(options.output.string(), "", "unsupported extension (use .gltf or .glb)"));
  const bool glb = extension == ".glb";
  const CameraAnimation animation = sample_animation(path, options.fps);

  Json root = {{"asset", {{"version", "2.0"}, {"generator", std::string("camanim ") + CAMANIM_VERSION}}}};
  std::vector<std::uint8_t> scene_binary;  // the scene's GLB chunk, when the copy keeps it
  bool append_to_glb_chunk = false;
  if (options.scene) {
    const GltfFile scene(*options.scene);
    root = scene.json();
    // Relative URIs must still find their files from the copy's folder.
    for (const char* field : {"buffers", "images"})
      if (root.contains(field) && root[field].is_array())
        for (Json& item : root[field])
          if (item.is_object() && item.contains("uri") && item["uri"].is_string())
            item["uri"] = rebased_uri(item["uri"].get<std::string>(), *options.scene, options.output);
    if (scene.is_glb() && root.contains("buffers") && !root["buffers"].empty() && !root["buffers"][0].contains("uri")) {
      scene_binary = scene.glb_binary();
      if (glb) {
        append_to_glb_chunk = true;
      } else {
        root["buffers"][0]["uri"] = "data:application/octet-stream;base64," +
                                    encode_base64(scene_binary.data(), scene_binary.size());
        scene_binary.clear();
      }
    }
  }

  BinaryBuilder binary;
  binary.view_offset = root.contains("bufferViews") ? static_cast<int>(root["bufferViews"].size()) : 0;
  binary.accessor_offset = root.contains("accessors") ? static_cast<int>(root["accessors"].size()) : 0;
  binary.buffer = append_to_glb_chunk ? 0 : root.contains("buffers") ? static_cast<int>(root["buffers"].size()) : 0;
  if (append_to_glb_chunk) {
    binary.bytes = scene_binary;
    while (binary.bytes.size() % 4) binary.bytes.push_back(0);
  }
  const int times = binary.add(animation.times, "SCALAR", 1, true);
  const int translations = binary.add(animation.translations, "VEC3", 3, false);
  const int rotations = binary.add(animation.rotations, "VEC4", 4, false);
  const int yfovs = animation.yfov_moves ? binary.add(animation.yfovs, "SCALAR", 1, false) : -1;

  const int camera = root.contains("cameras") ? static_cast<int>(root["cameras"].size()) : 0;
  const int node = root.contains("nodes") ? static_cast<int>(root["nodes"].size()) : 0;
  const auto rotation = quat_to_xyzw(animation.first.rotation);
  Json stored_path;
  try {
    stored_path = Json::parse(path_text);
  } catch (const Json::parse_error&) {
    throw InputError(located_message(path.source, "", "is not JSON"));  // parse_path_text accepted it, so unreachable
  }
  append_to(root, "cameras", Json::array({{{"name", kExportedCameraName},
                                           {"type", "perspective"},
                                           {"perspective",
                                            {{"yfov", animation.yfovs.front()},
                                             {"aspectRatio", static_cast<double>(path.width) / path.height},
                                             {"znear", kZnear}}}}}));
  append_to(root, "nodes", Json::array({{{"name", kExportedCameraName},
                                         {"camera", camera},
                                         {"translation", {animation.translations[0], animation.translations[1], animation.translations[2]}},
                                         {"rotation", {rotation[0], rotation[1], rotation[2], rotation[3]}},
                                         {"extras", {{"camanim_path", stored_path}}}}}));
  Json samplers = Json::array({{{"input", times}, {"output", translations}, {"interpolation", "LINEAR"}},
                               {{"input", times}, {"output", rotations}, {"interpolation", "LINEAR"}}});
  Json channels = Json::array({{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}},
                               {{"sampler", 1}, {"target", {{"node", node}, {"path", "rotation"}}}}});
  if (yfovs >= 0) {
    samplers.push_back({{"input", times}, {"output", yfovs}, {"interpolation", "LINEAR"}});
    const std::string pointer = "/cameras/" + std::to_string(camera) + "/perspective/yfov";
    channels.push_back({{"sampler", 2},
                        {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", pointer}}}}}}}});
    append_to(root, "extensionsUsed", Json::array({"KHR_animation_pointer"}));
  }
  append_to(root, "animations", Json::array({{{"name", kExportedCameraName}, {"samplers", samplers}, {"channels", channels}}}));

  // The camera joins the default scene's root nodes.
  if (!root.contains("scenes") || !root["scenes"].is_array() || root["scenes"].empty()) root["scenes"] = Json::array({Json::object()});
  const int scene_index = root.value("scene", 0);
  Json& scene_nodes = root["scenes"][std::clamp(scene_index, 0, static_cast<int>(root["scenes"].size()) - 1)]["nodes"];
  if (!scene_nodes.is_array()) scene_nodes = Json::array();
  scene_nodes.push_back(node);
  if (!root.contains("scene")) root["scene"] = 0;

  append_to(root, "bufferViews", binary.views);
  append_to(root, "accessors", binary.accessors);
  if (append_to_glb_chunk) {
    root["buffers"][0]["byteLength"] = binary.bytes.size();
    return glb_bytes(root, binary.bytes);
  }
  Json buffer = {{"byteLength", binary.bytes.size()}};
  const bool own_chunk = glb && binary.buffer == 0;  // a GLB's BIN chunk must be buffer 0
  if (!own_chunk) buffer["uri"] = "data:application/octet-stream;base64," + encode_base64(binary.bytes.data(), binary.bytes.size());
  append_to(root, "buffers", Json::array({buffer}));
  if (glb) return glb_bytes(root, own_chunk ? binary.bytes : std::vector<std::uint8_t>{});
  const std::string text = root.dump(2) + "\n";
  return {text.begin(), text.end()};
}

void write_gltf_camera(const fs::path& path_file, const CameraExportOptions& options) {
  const std::string text = read_input_file(path_file, "path file");
  const CameraPath path = parse_path_text(text, path_file.string());
  if (!options.overwrite && fs::exists(options.output))
    throw InputError(located_message(options.output.string(), "", "exists; pass --overwrite to replace it"));
  const std::vector<std::uint8_t> bytes = export_gltf_camera(path, text, options);
  write_file_atomically(options.output, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace camanim
