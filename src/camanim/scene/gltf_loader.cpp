// glTF loading: tinygltf (Debian's shared library) parses, this file validates
// everything the renderer will trust and flattens it into camanim::Scene.
// tinygltf is included here only; images are decoded by camanim/image.
#include "camanim/scene/gltf_loader.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <set>
#include <span>
#include <system_error>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

// Images are decoded with OpenImageIO (camanim/image), never with stb.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/image/image_decode.hpp"
#include "camanim/scene/mesh_build.hpp"

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian; the accessor reader copies them as is");

namespace camanim {
namespace {

// glTF constants (the spec's WebGL enums).
using gltf::area_weighted_normals, gltf::component_as_float, gltf::component_as_index, gltf::component_size,
    gltf::triangle_list;
using gltf::kFloat, gltf::kModeFan, gltf::kModePoints, gltf::kModeStrip, gltf::kModeTriangles,
    gltf::kUnsignedByte, gltf::kUnsignedInt, gltf::kUnsignedShort;

// Input files and external resources above this size are refused (the GLB
// format itself cannot describe more than 4 GiB).
constexpr std::uintmax_t kMaxFileBytes = (std::uintmax_t{1} << 32) - 1;

// Extensions whose meaning the loader implements (or that need nothing from it).
constexpr const char* kSupportedExtensions[] = {
    "KHR_lights_punctual", "KHR_texture_transform", "KHR_materials_emissive_strength",
    "KHR_mesh_quantization"};

// tinygltf passes nlohmann-json's exception text on: drop its "[json.exception...] " tag.
std::string tidy(std::string line) {
  if (line.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = line.find("] ");
    if (end != std::string::npos) line.erase(0, end + 2);
  }
  return line;
}

std::string indexed(const char* array, std::size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

bool in_range(int index, std::size_t size) { return index >= 0 && std::size_t(index) < size; }

template <glm::length_t N>
bool all_finite(const glm::vec<N, float, glm::defaultp>& v) {
  for (glm::length_t i = 0; i < N; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// --- Reading files for tinygltf ---------------------------------------------

// Reads a regular file whole; false with a reason otherwise (never a device or
// a directory, never more than kMaxFileBytes).
bool read_regular_file(const std::string& path, std::vector<unsigned char>& out,
                       std::string& reason) {
  std::error_code ec;
  const std::filesystem::path file(path);
  if (!std::filesystem::exists(file, ec)) {
    reason = "file not found";
    return false;
  }
  if (!std::filesystem::is_regular_file(file, ec)) {
    reason = "not a regular file";
    return false;
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) {
    reason = ec.message();
    return false;
  }
  if (size > kMaxFileBytes) {
    reason = "file is larger than 4 GiB";
    return false;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    reason = "cannot open file (permission denied?)";
    return false;
  }
  out.resize(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size()));
  if (!in && !out.empty()) {
    reason = "read error";
    return false;
  }
  return true;
}

// tinygltf looks resources up in the base directory and then in ".": only
// absolute candidates (the base directory is made absolute) are allowed, so a
// resource never resolves against the current directory.
bool fs_file_exists(const std::string& path, void*) {
  std::error_code ec;
  const std::filesystem::path file(path);
  return file.is_absolute() && std::filesystem::is_regular_file(file, ec);
}

std::string fs_expand_path(const std::string& path, void*) { return path; }  // no shell expansion

bool fs_read_whole_file(std::vector<unsigned char>* out, std::string* err,
                        const std::string& path, void*) {
  std::string reason;
  if (read_regular_file(path, *out, reason)) return true;
  if (err) *err += reason;
  return false;
}

bool fs_write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                         void*) {
  if (err) *err += "writing is disabled";
  return false;
}

// Image loader callback: keeps the encoded bytes (decoded later, once, with
// proper messages) and checks what tinygltf does not, that an image's
// bufferView lies inside its buffer.
struct ImageCapture {
  const tinygltf::Model* model = nullptr;
};

bool capture_encoded_image(tinygltf::Image* image, const int image_index, std::string* err,
                           std::string*, int, int, const unsigned char* bytes, int size,
                           void* user_data) {
  const auto* capture = static_cast<const ImageCapture*>(user_data);
  if (image->bufferView >= 0) {
    const tinygltf::Model& model = *capture->model;
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(image->bufferView)];
    const std::size_t buffer_size = model.buffers[std::size_t(view.buffer)].data.size();
    if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
      if (err) {
        *err += "images[" + std::to_string(image_index) + "]: bufferViews[" +
                std::to_string(image->bufferView) + "] runs past the end of buffers[" +
                std::to_string(view.buffer) + "] (" + std::to_string(buffer_size) + " bytes)\n";
      }
      return false;
    }
  }
  image->image.clear();
  if (bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;  // marks "encoded bytes captured"
  return true;
}

// --- JSON values -----------------------------------------------------------

const tinygltf::Value* member(const tinygltf::Value& object, const std::string& key) {
  if (!object.IsObject() || !object.Has(key)) return nullptr;
  return &object.Get(key);
}

const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const std::string& name) {
  auto it = extensions.find(name);
  return it == extensions.end() ? nullptr : &it->second;
}

std::optional<double> number(const tinygltf::Value* value) {
  if (value == nullptr || !value->IsNumber()) return std::nullopt;
  const double x = value->GetNumberAsDouble();
  if (!std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<int> integer(const tinygltf::Value* value) {
  if (value == nullptr) return std::nullopt;
  if (value->IsInt()) return value->GetNumberAsInt();
  std::optional<double> x = number(value);
  if (!x || *x != std::floor(*x) || *x < -2147483648.0 || *x > 2147483647.0) return std::nullopt;
  return static_cast<int>(*x);
}

std::optional<glm::vec2> vec2(const tinygltf::Value* value) {
  if (value == nullptr || !value->IsArray() || value->ArrayLen() != 2) return std::nullopt;
  std::optional<double> x = number(&value->Get(0)), y = number(&value->Get(1));
  if (!x || !y) return std::nullopt;
  return glm::vec2(float(*x), float(*y));
}

// --- The loader -----------------------------------------------------------

class Loader {
 public:
  Loader(const tinygltf::Model& model, std::string file, const GltfLoadOptions& options)
      : model_(model), file_(std::move(file)), options_(options) {
    std::uint64_t buffer_bytes = 0;
    for (const tinygltf::Buffer& buffer : model_.buffers) buffer_bytes += buffer.data.size();
    // Decoded vertex data may exceed the buffers (shared accessors, sparse
    // accessors without a bufferView) but not without bound.
    budget_bytes_ = (std::uint64_t{256} << 20) + 64 * buffer_bytes;
  }

  Scene run();

 private:
  [[noreturn]] void fail(const std::string& item, const std::string& problem) const {
    throw InputError(located_message(file_, item, problem));
  }
  void warn(const std::string& item, const std::string& problem) {
    scene_.warnings.push_back(located_message(file_, item, problem));
  }

  void check_asset();
  int choose_scene() const;
  void walk_nodes(int scene_index);
  glm::dmat4 local_transform(int node_index) const;
  void add_camera(int node_index, const glm::dmat4& world_from_node);
  void add_light(int node_index, const glm::dmat4& world_from_node);
  int convert_mesh(int mesh_index);
  bool convert_primitive(int mesh_index, int primitive_index, MeshPrimitive& out);
  void convert_materials();
  TextureRef texture_ref(const tinygltf::TextureInfo& info, int tex_coord, const std::string& item);
  int image_slot(int image_index);
  void compute_bounds();

  // Accessors: validated views and readers.
  struct View {
    const std::uint8_t* data = nullptr;  // nullptr: no bufferView, all zeros
    std::size_t stride = 0;
    std::size_t count = 0;
    int component_type = 0;
    int components = 0;
    bool normalized = false;
  };
  View accessor_view(int accessor_index, const std::string& item, std::span<const int> components);
  std::vector<float> read_floats(int accessor_index, const std::string& item,
                                 std::span<const int> components, int& components_out);
  std::vector<std::uint32_t> read_indices(int accessor_index, const std::string& item);
  void charge(std::uint64_t bytes, const std::string& item);
  const std::uint8_t* checked_range(int buffer_view, std::uint64_t offset, std::uint64_t length,
                                    const std::string& item, const std::string& what) const;

  const tinygltf::Model& model_;
  std::string file_;
  GltfLoadOptions options_;
  Scene scene_;
  std::uint64_t budget_bytes_ = 0;
  std::map<int, int> mesh_slots_;   // glTF mesh -> Scene::meshes index
  std::map<int, int> image_slots_;  // glTF image -> Scene::images index, -1 = dropped
  std::size_t skipped_primitives_ = 0;
  std::set<int> skipped_modes_;
  bool warned_morph_targets_ = false;
  bool warned_invalid_normals_ = false;
};

Scene Loader::run() {
  scene_.source = file_;
  check_asset();
  const int scene_index = choose_scene();
  convert_materials();
  walk_nodes(scene_index);
  if (skipped_primitives_ > 0) {
    std::string modes;
    for (int mode : skipped_modes_) modes += (modes.empty() ? "" : ", ") + std::to_string(mode);
    warn("", "skipped " + std::to_string(skipped_primitives_) +
                 " primitive(s) that are not triangles (mode " + modes + ")");
  }
  if (!model_.skins.empty()) warn("skins", "skinning is ignored; meshes are used in their bind pose");
  if (scene_.instanced_triangle_count() == 0) {
    fail(indexed("scenes", std::size_t(scene_index)), "no triangle mesh is reachable from this scene");
  }
  compute_bounds();
  return std::move(scene_);
}

void Loader::check_asset() {
  const std::string& version = model_.asset.version;
  if (version.empty() || version[0] != '2') {
    fail("asset.version", "glTF version \"" + version + "\" is not supported (only 2.x)");
  }
  for (const std::string& name : model_.extensionsRequired) {
    const bool supported = std::any_of(std::begin(kSupportedExtensions), std::end(kSupportedExtensions),
                                       [&](const char* known) { return name == known; });
    if (!supported) fail("extensionsRequired", "extension " + name + " is not supported");
  }
  for (const std::string& name : model_.extensionsUsed) {
    const bool supported = std::any_of(std::begin(kSupportedExtensions), std::end(kSupportedExtensions),
                                       [&](const char* known) { return name == known; });
    if (!supported) warn("extensionsUsed", "extension " + name + " is ignored");
  }
}

int Loader::choose_scene() const {
  const std::size_t count = model_.scenes.size();
  if (options_.scene_index >= 0) {
    if (std::size_t(options_.scene_index) >= count) {
      fail(indexed("scenes", std::size_t(options_.scene_index)),
           "no such scene (the file has " + std::to_string(count) + ")");
    }
    return options_.scene_index;
  }
  if (count == 0) fail("scenes", "the file defines no scene");
  if (model_.defaultScene >= 0) {
    if (std::size_t(model_.defaultScene) >= count) {
      fail("scene", "default scene " + std::to_string(model_.defaultScene) +
                        " does not exist (the file has " + std::to_string(count) + ")");
    }
    return model_.defaultScene;
  }
  return 0;
}

glm::dmat4 Loader::local_transform(int node_index) const {
  const tinygltf::Node& node = model_.nodes[std::size_t(node_index)];
  const std::string item = indexed("nodes", std::size_t(node_index));
  auto check = [&](const std::vector<double>& values, std::size_t expected, const char* field) {
    if (values.empty()) return false;
    if (values.size() != expected) {
      fail(item + "." + field, "expected " + std::to_string(expected) + " numbers, got " +
                                   std::to_string(values.size()));
    }
    for (double v : values) {
      if (!std::isfinite(v)) fail(item + "." + field, "value is not finite");
    }
    return true;
  };
  if (check(node.matrix, 16, "matrix")) return glm::make_mat4(node.matrix.data());  // column-major
  glm::dmat4 translation(1.0), rotation(1.0), scale(1.0);
  if (check(node.translation, 3, "translation")) {
    translation[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
  }
  if (check(node.rotation, 4, "rotation")) {
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // w, x, y, z
    const double length = glm::length(q);
    if (!(length > 1e-12)) fail(item + ".rotation", "quaternion has zero length");
    rotation = glm::mat4_cast(q / length);
  }
  if (check(node.scale, 3, "scale")) {
    scale[0][0] = node.scale[0];
    scale[1][1] = node.scale[1];
    scale[2][2] = node.scale[2];
  }
  return translation * rotation * scale;
}

// Depth-first over the scene's node forest with an explicit stack (a hostile
// file may nest deeply). Each node may be reached once: a node that is its own
// ancestor is a cycle, a node reached twice has two parents; both are errors.
void Loader::walk_nodes(int scene_index) {
  enum class State : std::uint8_t { unseen, on_path, done };
  std::vector<State> state(model_.nodes.size(), State::unseen);
  struct Frame {
    int node;
    glm::dmat4 world_from_node;
    std::size_t next_child = 0;
  };
  std::vector<Frame> stack;

  auto enter = [&](int node_index, const glm::dmat4& world_from_parent, const std::string& item) {
    if (!in_range(node_index, model_.nodes.size())) {
      fail(item, "node " + std::to_string(node_index) + " does not exist (the file has " +
                     std::to_string(model_.nodes.size()) + " nodes)");
    }
    State& seen = state[std::size_t(node_index)];
    if (seen == State::on_path) {
      fail(item, "node " + std::to_string(node_index) +
                     " is its own ancestor (cycle in the node hierarchy)");
    }
    if (seen == State::done) {
      fail(item, "node " + std::to_string(node_index) +
                     " appears twice in the node hierarchy (a node may have one parent only)");
    }
    seen = State::on_path;
    const glm::dmat4 world = world_from_parent * local_transform(node_index);
    const tinygltf::Node& node = model_.nodes[std::size_t(node_index)];
    const std::string node_item = indexed("nodes", std::size_t(node_index));
    if (node.mesh >= 0 || node.mesh < -1) {
      if (!in_range(node.mesh, model_.meshes.size())) {
        fail(node_item + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
      }
      const int slot = convert_mesh(node.mesh);
      if (!scene_.meshes[std::size_t(slot)].primitives.empty()) {
        MeshInstance instance;
        instance.mesh = slot;
        instance.world_from_object = world;
        instance.node = node_index;
        instance.mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
        scene_.instances.push_back(instance);
      }
    }
    if (node.camera >= 0 || node.camera < -1) add_camera(node_index, world);
    add_light(node_index, world);
    stack.push_back(Frame{node_index, world});
  };

  const tinygltf::Scene& scene = model_.scenes[std::size_t(scene_index)];
  const std::string scene_item = indexed("scenes", std::size_t(scene_index));
  for (std::size_t root = 0; root < scene.nodes.size(); ++root) {
    enter(scene.nodes[root], glm::dmat4(1.0), scene_item + ".nodes[" + std::to_string(root) + "]");
    while (!stack.empty()) {
      Frame& top = stack.back();
      const tinygltf::Node& node = model_.nodes[std::size_t(top.node)];
      if (top.next_child < node.children.size()) {
        const std::size_t child = top.next_child++;
        const std::string item =
            indexed("nodes", std::size_t(top.node)) + ".children[" + std::to_string(child) + "]";
        const glm::dmat4 world = top.world_from_node;  // copy: enter() may reallocate the stack
        enter(node.children[child], world, item);
      } else {
        state[std::size_t(top.node)] = State::done;
        stack.pop_back();
      }
    }
  }
}

void Loader::add_camera(int node_index, const glm::dmat4& world_from_node) {
  const tinygltf::Node& node = model_.nodes[std::size_t(node_index)];
  const std::string item = indexed("nodes", std::size_t(node_index)) + ".camera";
  if (!in_range(node.camera, model_.cameras.size())) {
    fail(item, "camera " + std::to_string(node.camera) + " does not exist");
  }
  const tinygltf::Camera& camera = model_.cameras[std::size_t(node.camera)];
  const std::string camera_item = indexed("cameras", std::size_t(node.camera));
  SceneCamera out;
  out.name = camera.name;
  out.node = node_index;
  if (camera.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = camera.perspective;
    if (!(p.yfov > 0.0 && p.yfov < 3.14159265358979) || !(p.znear > 0.0) || !std::isfinite(p.zfar) ||
        p.zfar < 0.0 || !std::isfinite(p.aspectRatio) || p.aspectRatio < 0.0) {
      warn(camera_item, "invalid perspective parameters; camera ignored");
      return;
    }
    out.perspective = true;
    out.yfov = p.yfov;
    out.aspect_ratio = p.aspectRatio;
    out.znear = p.znear;
    out.zfar = p.zfar;
  } else if (camera.type == "orthographic") {
    const tinygltf::OrthographicCamera& o = camera.orthographic;
    if (!std::isfinite(o.xmag) || !std::isfinite(o.ymag) || o.xmag == 0.0 || o.ymag == 0.0 ||
        !std::isfinite(o.znear) || !std::isfinite(o.zfar) || o.znear < 0.0 || !(o.zfar > o.znear)) {
      warn(camera_item, "invalid orthographic parameters; camera ignored");
      return;
    }
    out.perspective = false;
    out.xmag = std::abs(o.xmag);
    out.ymag = std::abs(o.ymag);
    out.znear = o.znear;
    out.zfar = o.zfar;
  } else {
    warn(camera_item, "unknown camera type \"" + camera.type + "\"; camera ignored");
    return;
  }
  // glTF camera nodes should be rigid. Keep position and orientation and drop
  // any scale (Gram-Schmidt), so the renderer's rays stay unit length.
  glm::dvec3 x(world_from_node[0]), y(world_from_node[1]);
  const glm::dvec3 z(world_from_node[2]);
  const double sx = glm::length(x), sy = glm::length(y), sz = glm::length(z);
  if (!(sx > 1e-12 && sy > 1e-12 && sz > 1e-12)) {
    warn(item, "camera node has a degenerate transform; camera ignored");
    return;
  }
  if (std::abs(sx - 1.0) > 1e-3 || std::abs(sy - 1.0) > 1e-3 || std::abs(sz - 1.0) > 1e-3) {
    warn(item, "camera node transform has scale; the scale is ignored");
  }
  glm::dvec3 axis_z = z / sz;
  glm::dvec3 axis_x = x - glm::dot(x, axis_z) * axis_z;
  if (!(glm::length(axis_x) > 1e-12)) {
    warn(item, "camera node has a degenerate transform; camera ignored");
    return;
  }
  axis_x = glm::normalize(axis_x);
  const glm::dvec3 axis_y = glm::cross(axis_z, axis_x);
  out.world_from_camera = glm::dmat4(glm::dvec4(axis_x, 0.0), glm::dvec4(axis_y, 0.0),
                                     glm::dvec4(axis_z, 0.0), world_from_node[3]);
  scene_.cameras.push_back(out);
}

void Loader::add_light(int node_index, const glm::dmat4& world_from_node) {
  const tinygltf::Node& node = model_.nodes[std::size_t(node_index)];
  const tinygltf::Value* ext = extension(node.extensions, "KHR_lights_punctual");
  if (ext == nullptr) return;
  const std::string item = indexed("nodes", std::size_t(node_index)) + ".extensions.KHR_lights_punctual";
  std::optional<int> light_index = integer(member(*ext, "light"));
  if (!light_index || !in_range(*light_index, model_.lights.size())) {
    fail(item, "light index is missing or out of range (the file has " +
                   std::to_string(model_.lights.size()) + " lights)");
  }
  const tinygltf::Light& light = model_.lights[std::size_t(*light_index)];
  const std::string light_item = "extensions.KHR_lights_punctual.lights[" + std::to_string(*light_index) + "]";
  PunctualLight out;
  out.name = light.name;
  if (light.type == "directional") {
    out.type = LightType::directional;
  } else if (light.type == "point") {
    out.type = LightType::point;
  } else if (light.type == "spot") {
    out.type = LightType::spot;
  } else {
    warn(light_item, "unknown light type \"" + light.type + "\"; light ignored");
    return;
  }
  if (light.color.size() == 3) {
    out.color = glm::vec3(float(light.color[0]), float(light.color[1]), float(light.color[2]));
  } else if (!light.color.empty()) {
    warn(light_item + ".color", "expected 3 numbers; using white");
  }
  out.intensity = float(light.intensity);
  out.range = float(light.range);
  out.inner_cone_angle = float(light.spot.innerConeAngle);
  out.outer_cone_angle = float(light.spot.outerConeAngle);
  const bool finite = std::isfinite(out.intensity) && std::isfinite(out.range) &&
                      all_finite(out.color) && std::isfinite(out.inner_cone_angle) &&
                      std::isfinite(out.outer_cone_angle);
  if (!finite || out.intensity < 0.0f || out.range < 0.0f ||
      (out.type == LightType::spot &&
       !(out.inner_cone_angle >= 0.0f && out.inner_cone_angle < out.outer_cone_angle &&
         out.outer_cone_angle <= 1.5707964f))) {
    warn(light_item, "invalid light parameters; light ignored");
    return;
  }
  out.position = glm::dvec3(world_from_node[3]);
  const glm::dvec3 direction = glm::dmat3(world_from_node) * glm::dvec3(0.0, 0.0, -1.0);
  if (!(glm::length(direction) > 1e-12)) {
    warn(item, "light node has a degenerate transform; light ignored");
    return;
  }
  out.direction = glm::normalize(direction);
  scene_.lights.push_back(out);
}

// --- Accessors ---------------------------------------------------------------

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices are never vertex attributes or indices
  }
}

void Loader::charge(std::uint64_t bytes, const std::string& item) {
  if (bytes > budget_bytes_) {
    fail(item, "decoded data would exceed " + std::to_string(budget_bytes_ >> 20) +
                   " MiB; the file is implausibly large for its buffers");
  }
  budget_bytes_ -= bytes;
}

// Pointer to [offset, offset + length) of a bufferView, after checking that the
// range lies inside the view and the view inside its buffer.
const std::uint8_t* Loader::checked_range(int buffer_view, std::uint64_t offset, std::uint64_t length,
                                          const std::string& item, const std::string& what) const {
  if (!in_range(buffer_view, model_.bufferViews.size())) {
    fail(item, what + ": bufferView " + std::to_string(buffer_view) + " does not exist");
  }
  const tinygltf::BufferView& view = model_.bufferViews[std::size_t(buffer_view)];
  const std::string view_item = indexed("bufferViews", std::size_t(buffer_view));
  if (!in_range(view.buffer, model_.buffers.size())) {
    fail(view_item, "buffer " + std::to_string(view.buffer) + " does not exist");
  }
  const std::uint64_t buffer_size = model_.buffers[std::size_t(view.buffer)].data.size();
  if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
    fail(view_item, "byteOffset " + std::to_string(view.byteOffset) + " + byteLength " +
                        std::to_string(view.byteLength) + " runs past the end of buffers[" +
                        std::to_string(view.buffer) + "] (" + std::to_string(buffer_size) + " bytes)");
  }
  if (offset > view.byteLength || length > view.byteLength - offset) {
    fail(item, what + " needs bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
                   " of bufferViews[" + std::to_string(buffer_view) + "], which has " +
                   std::to_string(view.byteLength));
  }
  return model_.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + offset;
}

Loader::View Loader::accessor_view(int accessor_index, const std::string& item,
                                   std::span<const int> components) {
  if (!in_range(accessor_index, model_.accessors.size())) {
    fail(item, "accessor " + std::to_string(accessor_index) + " does not exist (the file has " +
                   std::to_string(model_.accessors.size()) + ")");
  }
  const tinygltf::Accessor& accessor = model_.accessors[std::size_t(accessor_index)];
  const std::string acc_item = indexed("accessors", std::size_t(accessor_index));
  View view;
  view.count = accessor.count;
  view.component_type = accessor.componentType;
  view.components = component_count(accessor.type);
  view.normalized = accessor.normalized;
  const int size = component_size(accessor.componentType);
  if (size == 0) {
    fail(acc_item, "componentType " + std::to_string(accessor.componentType) + " is not valid in glTF 2.0");
  }
  if (std::find(components.begin(), components.end(), view.components) == components.end()) {
    fail(acc_item, "type does not suit its use as " + item);
  }
  if (accessor.normalized && (accessor.componentType == kFloat || accessor.componentType == kUnsignedInt)) {
    fail(acc_item, "normalized is not allowed for this componentType");
  }
  const std::uint64_t element = std::uint64_t(size) * std::uint64_t(view.components);
  if (view.count > (std::uint64_t{1} << 40)) fail(acc_item, "count is implausibly large");

  if (accessor.bufferView >= 0 || accessor.bufferView < -1) {
    if (!in_range(accessor.bufferView, model_.bufferViews.size())) {
      fail(acc_item, "bufferView " + std::to_string(accessor.bufferView) + " does not exist");
    }
    const tinygltf::BufferView& buffer_view = model_.bufferViews[std::size_t(accessor.bufferView)];
    view.stride = buffer_view.byteStride != 0 ? buffer_view.byteStride : std::size_t(element);
    if (view.stride < element) {
      fail(acc_item, "byteStride " + std::to_string(view.stride) + " of bufferViews[" +
                         std::to_string(accessor.bufferView) + "] is smaller than one element (" +
                         std::to_string(element) + " bytes)");
    }
    if (view.count > 0) {
      const std::uint64_t length = std::uint64_t(view.stride) * (view.count - 1) + element;
      view.data = checked_range(accessor.bufferView, accessor.byteOffset, length, acc_item,
                                "count " + std::to_string(view.count));
    }
  } else if (!accessor.sparse.isSparse) {
    // Allowed by the spec (all zeros) but useless for geometry: say so.
    fail(acc_item, "has neither a bufferView nor sparse values");
  }
  return view;
}

std::vector<float> Loader::read_floats(int accessor_index, const std::string& item,
                                       std::span<const int> components, int& components_out) {
  const View view = accessor_view(accessor_index, item, components);
  const tinygltf::Accessor& accessor = model_.accessors[std::size_t(accessor_index)];
  const std::string acc_item = indexed("accessors", std::size_t(accessor_index));
  const auto n = std::size_t(view.components);
  charge(std::uint64_t(view.count) * n * sizeof(float), acc_item);
  components_out = view.components;
  std::vector<float> values(view.count * n, 0.0f);
  const auto size = std::size_t(component_size(view.component_type));
  if (view.data != nullptr) {
    for (std::size_t i = 0; i < view.count; ++i) {
      const std::uint8_t* element = view.data + i * view.stride;
      for (std::size_t c = 0; c < n; ++c) {
        values[i * n + c] = component_as_float(element + c * size, view.component_type, view.normalized);
      }
    }
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    const std::string sparse_item = acc_item + ".sparse";
    if (sparse.count < 1 || std::size_t(sparse.count) > view.count) {
      fail(sparse_item, "count " + std::to_string(sparse.count) + " is outside 1.." +
                            std::to_string(view.count));
    }
    const int index_size = component_size(sparse.indices.componentType);
    if (sparse.indices.componentType != kUnsignedByte && sparse.indices.componentType != kUnsignedShort &&
        sparse.indices.componentType != kUnsignedInt) {
      fail(sparse_item + ".indices", "componentType must be an unsigned integer type");
    }
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
      fail(sparse_item, "byteOffset is negative");
    }
    const auto count = std::size_t(sparse.count);
    const std::uint8_t* indices =
        checked_range(sparse.indices.bufferView, std::uint64_t(sparse.indices.byteOffset),
                      std::uint64_t(count) * std::uint64_t(index_size), sparse_item + ".indices", "indices");
    const std::uint64_t element = std::uint64_t(size) * n;
    const std::uint8_t* sparse_values =
        checked_range(sparse.values.bufferView, std::uint64_t(sparse.values.byteOffset),
                      std::uint64_t(count) * element, sparse_item + ".values", "values");
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t target = component_as_index(indices + k * std::size_t(index_size),
                                                      sparse.indices.componentType);
      if (target >= view.count) {
        fail(sparse_item + ".indices", "index " + std::to_string(target) + " at position " +
                                           std::to_string(k) + " is out of range (count " +
                                           std::to_string(view.count) + ")");
      }
      for (std::size_t c = 0; c < n; ++c) {
        values[std::size_t(target) * n + c] = component_as_float(
            sparse_values + k * std::size_t(element) + c * size, view.component_type, view.normalized);
      }
    }
  }
  return values;
}

std::vector<std::uint32_t> Loader::read_indices(int accessor_index, const std::string& item) {
  static constexpr int kScalar[] = {1};
  const tinygltf::Accessor* accessor =
      in_range(accessor_index, model_.accessors.size()) ? &model_.accessors[std::size_t(accessor_index)] : nullptr;
  if (accessor != nullptr && accessor->componentType != kUnsignedByte &&
      accessor->componentType != kUnsignedShort && accessor->componentType != kUnsignedInt) {
    fail(indexed("accessors", std::size_t(accessor_index)),
         "componentType " + std::to_string(accessor->componentType) + " is not allowed for indices");
  }
  if (accessor != nullptr && accessor->sparse.isSparse) {
    // Rare; go through the float path, which is exact below 2^24.
    int components = 0;
    std::vector<float> values = read_floats(accessor_index, item, kScalar, components);
    std::vector<std::uint32_t> indices(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) indices[i] = static_cast<std::uint32_t>(values[i]);
    return indices;
  }
  const View view = accessor_view(accessor_index, item, kScalar);
  charge(std::uint64_t(view.count) * sizeof(std::uint32_t), indexed("accessors", std::size_t(accessor_index)));
  std::vector<std::uint32_t> indices(view.count);
  for (std::size_t i = 0; i < view.count; ++i) {
    indices[i] = component_as_index(view.data + i * view.stride, view.component_type);
  }
  return indices;
}

// --- Meshes ------------------------------------------------------------------

int Loader::convert_mesh(int mesh_index) {
  auto found = mesh_slots_.find(mesh_index);
  if (found != mesh_slots_.end()) return found->second;
  const tinygltf::Mesh& source = model_.meshes[std::size_t(mesh_index)];
  Mesh mesh;
  mesh.name = source.name;
  for (std::size_t p = 0; p < source.primitives.size(); ++p) {
    MeshPrimitive primitive;
    if (convert_primitive(mesh_index, int(p), primitive) && !primitive.indices.empty()) {
      mesh.primitives.push_back(std::move(primitive));
    }
  }
  const int slot = int(scene_.meshes.size());
  scene_.meshes.push_back(std::move(mesh));
  mesh_slots_[mesh_index] = slot;
  return slot;
}

bool Loader::convert_primitive(int mesh_index, int primitive_index, MeshPrimitive& out) {
  const tinygltf::Primitive& primitive = model_.meshes[std::size_t(mesh_index)].primitives[std::size_t(primitive_index)];
  const std::string item = indexed("meshes", std::size_t(mesh_index)) + ".primitives[" +
                           std::to_string(primitive_index) + "]";
  const int mode = primitive.mode;
  if (mode != kModeTriangles && mode != kModeStrip && mode != kModeFan) {
    if (mode < kModePoints || mode > kModeFan) fail(item + ".mode", "mode " + std::to_string(mode) + " is not valid");
    ++skipped_primitives_;
    skipped_modes_.insert(mode);
    return false;
  }
  auto attribute = [&](const char* name) {
    auto it = primitive.attributes.find(name);
    return it == primitive.attributes.end() ? -1 : it->second;
  };
  const int position_accessor = attribute("POSITION");
  if (position_accessor < 0) {
    warn(item, "has no POSITION attribute; primitive skipped");
    return false;
  }
  if (!primitive.targets.empty() && !warned_morph_targets_) {
    warned_morph_targets_ = true;
    warn(item, "morph targets are ignored; the base geometry is used");
  }
  if (primitive.material >= 0 || primitive.material < -1) {
    if (!in_range(primitive.material, model_.materials.size())) {
      fail(item + ".material", "material " + std::to_string(primitive.material) + " does not exist");
    }
  }
  out.material = primitive.material;

  static constexpr int kVec2[] = {2}, kVec3[] = {3}, kVec4[] = {4}, kVec3or4[] = {3, 4};
  int components = 0;
  const std::string position_item = item + ".attributes.POSITION";
  const std::vector<float> positions = read_floats(position_accessor, position_item, kVec3, components);
  const std::size_t vertex_count = positions.size() / 3;
  if (vertex_count > std::size_t(std::numeric_limits<std::uint32_t>::max())) {
    fail(position_item, "more than 2^32 - 1 vertices");
  }
  out.positions.resize(vertex_count);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    const glm::vec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    if (!all_finite(p)) {
      fail(position_item, "vertex " + std::to_string(i) + " of accessors[" + std::to_string(position_accessor) +
                              "] is not finite");
    }
    out.positions[i] = p;
  }

  // Reads an optional per-vertex attribute; its count must match POSITION.
  auto optional_attribute = [&](const char* name, std::span<const int> allowed) -> std::vector<float> {
    const int accessor = attribute(name);
    if (accessor < 0) return {};
    const std::string attribute_item = item + ".attributes." + name;
    std::vector<float> values = read_floats(accessor, attribute_item, allowed, components);
    if (values.size() / std::size_t(components) != vertex_count) {
      fail(attribute_item, "accessors[" + std::to_string(accessor) + "] has " +
                               std::to_string(values.size() / std::size_t(components)) +
                               " elements but POSITION has " + std::to_string(vertex_count));
    }
    return values;
  };
  auto finite_or_zero = [](float v) { return std::isfinite(v) ? v : 0.0f; };

  for (const auto& [name, target] :
       {std::pair{"TEXCOORD_0", &out.texcoords0}, std::pair{"TEXCOORD_1", &out.texcoords1}}) {
    const std::vector<float> values = optional_attribute(name, kVec2);
    target->resize(values.size() / 2);
    for (std::size_t i = 0; i < target->size(); ++i) {
      (*target)[i] = glm::vec2(finite_or_zero(values[2 * i]), finite_or_zero(values[2 * i + 1]));
    }
  }
  {
    const std::vector<float> values = optional_attribute("COLOR_0", kVec3or4);
    if (!values.empty()) {
      const auto n = std::size_t(components);
      out.colors.resize(vertex_count);
      for (std::size_t i = 0; i < vertex_count; ++i) {
        glm::vec4 c(1.0f);
        for (std::size_t k = 0; k < n; ++k) c[int(k)] = std::clamp(finite_or_zero(values[i * n + k]), 0.0f, 1.0f);
        out.colors[i] = c;
      }
    }
  }
  {
    const std::vector<float> values = optional_attribute("TANGENT", kVec4);
    out.tangents.resize(values.size() / 4);
    for (std::size_t i = 0; i < out.tangents.size(); ++i) {
      const glm::vec4 t(values[4 * i], values[4 * i + 1], values[4 * i + 2], values[4 * i + 3]);
      out.tangents[i] = all_finite(t) ? t : glm::vec4(1, 0, 0, 1);
    }
  }

  std::vector<std::uint32_t> sequence;
  if (primitive.indices >= 0 || primitive.indices < -1) {
    const std::string indices_item = item + ".indices";
    sequence = read_indices(primitive.indices, indices_item);
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      if (sequence[i] >= vertex_count) {
        fail(indices_item, "index " + std::to_string(sequence[i]) + " at position " + std::to_string(i) +
                               " is out of range (" + std::to_string(vertex_count) + " vertices)");
      }
    }
  } else {
    sequence.resize(vertex_count);
    for (std::size_t i = 0; i < vertex_count; ++i) sequence[i] = std::uint32_t(i);
  }
  out.indices = triangle_list(sequence, mode);

  const std::vector<float> normals = optional_attribute("NORMAL", kVec3);
  if (normals.empty()) {
    out.normals = area_weighted_normals(out.positions, out.indices);
  } else {
    out.normals.resize(vertex_count);
    std::vector<glm::vec3> computed;
    for (std::size_t i = 0; i < vertex_count; ++i) {
      const glm::vec3 n(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
      const float length = glm::length(n);
      if (std::isfinite(length) && length > 1e-6f) {
        out.normals[i] = n / length;
        continue;
      }
      if (computed.empty()) computed = area_weighted_normals(out.positions, out.indices);
      out.normals[i] = computed[i];
      if (!warned_invalid_normals_) {
        warned_invalid_normals_ = true;
        warn(item + ".attributes.NORMAL", "zero or non-finite normals replaced by computed ones");
      }
    }
  }
  return true;
}

// --- Materials and textures ---------------------------------------------------

WrapMode wrap_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return WrapMode::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return WrapMode::mirrored_repeat;
    default: return WrapMode::repeat;
  }
}

// Nearest when texels within a mip level are not interpolated
// (NEAREST, NEAREST_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR); undefined = linear.
FilterMode filter_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR: return FilterMode::nearest;
    default: return FilterMode::linear;
  }
}

int Loader::image_slot(int image_index) {
  auto found = image_slots_.find(image_index);
  if (found != image_slots_.end()) return found->second;
  const tinygltf::Image& image = model_.images[std::size_t(image_index)];
  const std::string item = indexed("images", std::size_t(image_index));
  const std::string name = !image.uri.empty() && image.uri.rfind("data:", 0) != 0
                               ? image.uri
                               : (!image.name.empty() ? image.name : item);
  int slot = -1;
  try {
    if (!image.as_is || image.image.empty()) {
      throw InputError(image.uri.empty() ? std::string("image data is missing")
                                         : "image file \"" + image.uri + "\" is missing or unreadable");
    }
    TextureImage decoded = decode_texture(image.image, name);
    slot = int(scene_.images.size());
    scene_.images.push_back(std::move(decoded));
  } catch (const InputError& e) {
    // decode_texture's message starts with `name`, which may already be the item
    const std::string where = name == item ? std::string() : item;
    if (!options_.lenient) fail(where, e.what());
    warn(where, std::string(e.what()) + "; texture dropped");
  }
  image_slots_[image_index] = slot;
  return slot;
}

TextureRef Loader::texture_ref(const tinygltf::TextureInfo& info, int tex_coord, const std::string& item) {
  TextureRef ref;
  if (info.index == -1) return ref;
  if (!in_range(info.index, model_.textures.size())) {
    fail(item + ".index", "texture " + std::to_string(info.index) + " does not exist");
  }
  const tinygltf::Texture& texture = model_.textures[std::size_t(info.index)];
  const std::string texture_item = indexed("textures", std::size_t(info.index));
  int source = texture.source;
  if (source == -1) {
    // Image formats by extension (EXT_texture_webp, ...): OIIO may still read them.
    for (const auto& [name, value] : texture.extensions) {
      if (std::optional<int> s = integer(member(value, "source"))) source = *s;
    }
  }
  if (source == -1) {
    warn(texture_item, "has no image source; texture dropped");
    return ref;
  }
  if (!in_range(source, model_.images.size())) {
    fail(texture_item + ".source", "image " + std::to_string(source) + " does not exist");
  }
  if (texture.sampler != -1) {
    if (!in_range(texture.sampler, model_.samplers.size())) {
      fail(texture_item + ".sampler", "sampler " + std::to_string(texture.sampler) + " does not exist");
    }
    const tinygltf::Sampler& sampler = model_.samplers[std::size_t(texture.sampler)];
    ref.wrap_s = wrap_mode(sampler.wrapS);
    ref.wrap_t = wrap_mode(sampler.wrapT);
    ref.mag_filter = filter_mode(sampler.magFilter);
    ref.min_filter = filter_mode(sampler.minFilter);
  }
  ref.texcoord = tex_coord;
  if (const tinygltf::Value* transform = extension(info.extensions, "KHR_texture_transform")) {
    UvTransform uv;
    if (std::optional<glm::vec2> offset = vec2(member(*transform, "offset"))) uv.offset = *offset;
    if (std::optional<double> rotation = number(member(*transform, "rotation"))) uv.rotation = float(*rotation);
    if (std::optional<glm::vec2> scale = vec2(member(*transform, "scale"))) uv.scale = *scale;
    if (std::optional<int> override_set = integer(member(*transform, "texCoord"))) ref.texcoord = *override_set;
    ref.transform = uv;
  }
  if (ref.texcoord != 0 && ref.texcoord != 1) {
    warn(item, "TEXCOORD_" + std::to_string(ref.texcoord) + " is not supported (only 0 and 1); texture dropped");
    return TextureRef{};
  }
  ref.image = image_slot(source);
  if (ref.image < 0) return TextureRef{};
  return ref;
}

void Loader::convert_materials() {
  scene_.materials.reserve(model_.materials.size());
  for (std::size_t m = 0; m < model_.materials.size(); ++m) {
    const tinygltf::Material& source = model_.materials[m];
    const std::string item = indexed("materials", m);
    Material out;
    out.name = source.name;
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      for (int k = 0; k < 4; ++k) out.base_color_factor[k] = float(pbr.baseColorFactor[std::size_t(k)]);
    }
    out.metallic_factor = float(pbr.metallicFactor);
    out.roughness_factor = float(pbr.roughnessFactor);
    if (source.emissiveFactor.size() == 3) {
      for (int k = 0; k < 3; ++k) out.emissive_factor[k] = float(source.emissiveFactor[std::size_t(k)]);
    }
    if (const tinygltf::Value* strength = extension(source.extensions, "KHR_materials_emissive_strength")) {
      if (std::optional<double> s = number(member(*strength, "emissiveStrength"))) out.emissive_strength = float(*s);
    }
    if (!all_finite(out.base_color_factor) || !all_finite(out.emissive_factor) ||
        !std::isfinite(out.metallic_factor) || !std::isfinite(out.roughness_factor) ||
        !std::isfinite(out.emissive_strength) || out.emissive_strength < 0.0f) {
      fail(item, "a factor is not finite or out of range");
    }
    out.base_color_factor = glm::clamp(out.base_color_factor, 0.0f, 1.0f);
    out.metallic_factor = std::clamp(out.metallic_factor, 0.0f, 1.0f);
    out.roughness_factor = std::clamp(out.roughness_factor, 0.0f, 1.0f);
    out.emissive_factor = glm::clamp(out.emissive_factor, 0.0f, 1.0f);
    if (source.alphaMode == "MASK") {
      out.alpha_mode = AlphaMode::mask;
    } else if (source.alphaMode == "BLEND") {
      out.alpha_mode = AlphaMode::blend;
    } else if (source.alphaMode != "OPAQUE") {
      warn(item + ".alphaMode", "unknown mode \"" + source.alphaMode + "\"; using OPAQUE");
    }
    out.alpha_cutoff = std::isfinite(source.alphaCutoff) ? float(source.alphaCutoff) : 0.5f;
    out.double_sided = source.doubleSided;

    out.base_color_texture = texture_ref(pbr.baseColorTexture, pbr.baseColorTexture.texCoord,
                                         item + ".pbrMetallicRoughness.baseColorTexture");
    out.metallic_roughness_texture =
        texture_ref(pbr.metallicRoughnessTexture, pbr.metallicRoughnessTexture.texCoord,
                    item + ".pbrMetallicRoughness.metallicRoughnessTexture");
    out.emissive_texture = texture_ref(source.emissiveTexture, source.emissiveTexture.texCoord,
                                       item + ".emissiveTexture");
    // Normal and occlusion infos are separate tinygltf types; share the code.
    auto as_info = [](int index, int tex_coord, const tinygltf::ExtensionMap& extensions) {
      tinygltf::TextureInfo info;
      info.index = index;
      info.texCoord = tex_coord;
      info.extensions = extensions;
      return info;
    };
    const auto& normal = source.normalTexture;
    out.normal_texture = texture_ref(as_info(normal.index, normal.texCoord, normal.extensions), normal.texCoord,
                                     item + ".normalTexture");
    out.normal_texture.scale = std::isfinite(normal.scale) ? float(normal.scale) : 1.0f;
    const auto& occlusion = source.occlusionTexture;
    out.occlusion_texture = texture_ref(as_info(occlusion.index, occlusion.texCoord, occlusion.extensions),
                                        occlusion.texCoord, item + ".occlusionTexture");
    out.occlusion_texture.scale =
        std::isfinite(occlusion.strength) ? std::clamp(float(occlusion.strength), 0.0f, 1.0f) : 1.0f;
    scene_.materials.push_back(std::move(out));
  }
}

void Loader::compute_bounds() {
  for (const MeshInstance& instance : scene_.instances) {
    const Mesh& mesh = scene_.meshes[std::size_t(instance.mesh)];
    for (const MeshPrimitive& primitive : mesh.primitives) {
      for (const glm::vec3& p : primitive.positions) {
        scene_.world_bounds.extend(glm::dvec3(instance.world_from_object * glm::dvec4(glm::dvec3(p), 1.0)));
      }
    }
  }
}

// --- Parsing ---------------------------------------------------------------------

void append_warnings(const std::string& text, const std::string& file, std::vector<std::string>& out) {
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

}  // namespace

Scene load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options) {
  const std::string name = file.string();
  std::vector<unsigned char> bytes;
  std::string reason;
  if (!read_regular_file(name, bytes, reason)) throw InputError(located_message(name, "", reason));
  if (bytes.empty()) throw InputError(located_message(name, "", "file is empty"));

  std::error_code ec;
  std::filesystem::path base_dir = std::filesystem::absolute(file, ec).parent_path();
  if (ec) base_dir = file.parent_path();

  tinygltf::Model model;
  tinygltf::TinyGLTF parser;
  ImageCapture capture{&model};
  parser.SetImageLoader(&capture_encoded_image, &capture);
  parser.SetFsCallbacks(tinygltf::FsCallbacks{&fs_file_exists, &fs_expand_path, &fs_read_whole_file,
                                              &fs_write_whole_file, nullptr});
  std::string err, warn;
  bool ok = false;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  try {
    if (binary) {
      if (bytes.size() < 20) throw InputError(located_message(name, "", "GLB file is truncated (no header)"));
      ok = parser.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                       base_dir.string());
    } else {
      ok = parser.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                      static_cast<unsigned int>(bytes.size()), base_dir.string());
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(located_message(name, "", "cannot parse glTF: " + first_line(e.what())));
  }
  bytes = {};  // tinygltf has copied what it needs
  // tinygltf reports some errors (e.g. a buffer without uri) yet succeeds;
  // any error text is fatal here.
  std::string problem = tidy(first_line(err));
  if (!ok && problem.empty()) problem = tidy(first_line(warn));
  if (!ok || !problem.empty()) {
    if (problem.empty()) problem = "not a valid glTF file";
    throw InputError(located_message(name, "", (binary ? "invalid GLB: " : "invalid glTF: ") + problem));
  }

  Loader loader(model, name, options);
  Scene scene = loader.run();
  std::vector<std::string> parse_warnings;
  append_warnings(warn, name, parse_warnings);
  scene.warnings.insert(scene.warnings.begin(), parse_warnings.begin(), parse_warnings.end());
  return scene;
}

}  // namespace camanim
