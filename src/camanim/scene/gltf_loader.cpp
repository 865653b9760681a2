// glTF loading: tinygltf (Debian's shared library) parses, the gltf_*.cpp files
// of this module validate everything the renderer will trust and flatten it into
// camanim::Scene. This file reads the file and runs those steps in order.
#include "camanim/scene/gltf_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <system_error>

#include "camanim/base/errors.hpp"
#include "camanim/base/files.hpp"
#include "camanim/base/text.hpp"
#include "camanim/scene/gltf_animations.hpp"
#include "camanim/scene/gltf_context.hpp"
#include "camanim/scene/gltf_document.hpp"
#include "camanim/scene/gltf_materials.hpp"
#include "camanim/scene/gltf_meshes.hpp"
#include "camanim/scene/gltf_nodes.hpp"
#include "camanim/scene/gltf_validation.hpp"

namespace camanim {
namespace {

// Input files and external resources above this size are refused (the GLB
// format itself cannot describe more than 4 GiB).
constexpr std::uint64_t kMaxFileBytes = (std::uint64_t{1} << 32) - 1;

// World-space geometry must lie within this many metres of the origin (as path positions do).
constexpr double kMaxSceneExtent = 1e15;

// --- Reading files for tinygltf ---------------------------------------------

// Reads a regular file whole without blocking (never a FIFO, a device or a
// directory, never more than kMaxFileBytes); false with a reason otherwise.
bool read_regular_file(const std::string& path, std::vector<unsigned char>& out, std::string& reason) {
  try {
    const std::string contents = read_input_file(path, "file", kMaxFileBytes);
    out.assign(contents.begin(), contents.end());
    return true;
  } catch (const InputError& e) {
    reason = e.what();
    return false;
  }
}

// Where resources may come from: the scene's folder, after resolving "..", and
// symlinks, unless the options allow anything.
struct ResourceRoot {
  std::filesystem::path folder;  // canonical
  bool allow_outside = false;
};

// tinygltf looks resources up in the base directory and then in ".": only
// absolute candidates (the base directory is made absolute) are allowed, so a
// resource never resolves against the current directory. A file outside the
// root "exists", so that reading it gives the reason.
bool fs_file_exists(const std::string& path, void*) {
  std::error_code ec;
  const std::filesystem::path file(path);
  return file.is_absolute() && std::filesystem::exists(file, ec);
}

bool no_file_exists(const std::string&, void*) { return false; }  // in-memory loads resolve nothing outside

std::string fs_expand_path(const std::string& path, void*) { return path; }  // no shell expansion

bool fs_read_whole_file(std::vector<unsigned char>* out, std::string* err,
                        const std::string& path, void* user_data) {
  const auto* root = static_cast<const ResourceRoot*>(user_data);
  std::error_code ec;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ec);
  if (root != nullptr && !root->allow_outside && (ec || !path_is_inside(root->folder, resolved))) {
    // The message names the resource only: its contents are never quoted.
    if (err) *err += "resolves outside the scene's folder (" + resolved.string() + "); use --allow-outside-uris";
    return false;
  }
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

// --- The loader's steps -------------------------------------------------------

// Whether some instance has a triangle of non-zero, finite area in world space
// (stops at the first, so it is cheap on every real scene).
bool has_visible_triangle(const Scene& scene) {
  for (const MeshInstance& instance : scene.instances) {
    for (const MeshPrimitive& primitive : scene.meshes[std::size_t(instance.mesh)].primitives) {
      const auto world = [&](std::uint32_t index) {
        return glm::dvec3(instance.world_from_object * glm::dvec4(glm::dvec3(primitive.positions[index]), 1.0));
      };
      for (std::size_t t = 0; t + 2 < primitive.indices.size(); t += 3) {
        const glm::dvec3 a = world(primitive.indices[t]);
        const double area = glm::length(glm::cross(world(primitive.indices[t + 1]) - a, world(primitive.indices[t + 2]) - a));
        if (area > 0.0 && std::isfinite(area)) return true;
      }
    }
  }
  return false;
}

Scene convert_model(const tinygltf::Model& model, const std::string& file, const GltfLoadOptions& options) {
  gltf::LoadContext context{model, file, options, Scene{}};
  context.scene.source = context.file;
  gltf::check_asset(context);
  gltf::check_buffer_ranges(context);
  const int scene_index = gltf::choose_scene(context);
  gltf::convert_materials(context);
  gltf::MeshConverter meshes(context);
  gltf::walk_nodes(context, meshes, scene_index);
  meshes.warn_skipped_primitives();
  gltf::convert_animations(context, meshes.accessors());
  // Node TRS animation plays (scene/scene_animation.hpp); what does not is said once here.
  for (const std::string& line : context.scene.animation.unsupported)
    context.warn(line.rfind("animation", 0) == 0 ? "animations" : "skins", line);
  if (context.scene.instanced_triangle_count() == 0) {
    context.fail(gltf::indexed("scenes", std::size_t(scene_index)),
                 "no triangle mesh is reachable from this scene");
  }
  if (!has_visible_triangle(context.scene)) {
    context.fail(gltf::indexed("scenes", std::size_t(scene_index)),
                 "every reachable triangle is degenerate (zero area): there is nothing to render");
  }
  gltf::compute_bounds(context.scene);
  // The renderer works in float: geometry this far out would become infinite.
  const Bounds& bounds = context.scene.world_bounds;
  double reach = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    reach = std::max({reach, std::abs(bounds.lower[axis]), std::abs(bounds.upper[axis])});
  if (!(reach <= kMaxSceneExtent)) {
    context.fail(gltf::indexed("scenes", std::size_t(scene_index)),
                 "geometry reaches " + format_double(reach) + " m from the origin, beyond the " +
                     format_double(kMaxSceneExtent) + " accepted");
  }
  return std::move(context.scene);
}

// Parses `bytes` with tinygltf, resolving external resources in `base_dir`
// (none at all when it is empty), and converts the model.
Scene load_gltf_bytes(std::span<const unsigned char> bytes, const std::string& name, const std::string& base_dir,
                      const GltfLoadOptions& options) {
  if (bytes.empty()) throw InputError(located_message(name, "", "file is empty"));
  if (bytes.size() > kMaxFileBytes) throw InputError(located_message(name, "", "file is larger than 4 GiB"));
  // Before tinygltf: the GLB container, the nesting depth (its JSON parser
  // recurses) and the index and offset types it would silently drop.
  std::vector<std::string> container_warnings;
  gltf::check_gltf_json(gltf::gltf_json_text(bytes, name, container_warnings), name);

  tinygltf::Model model;
  tinygltf::TinyGLTF parser;
  ImageCapture capture{&model};
  parser.SetImageLoader(&capture_encoded_image, &capture);
  std::error_code ec;
  ResourceRoot root{base_dir.empty() ? std::filesystem::path() : std::filesystem::weakly_canonical(base_dir, ec),
                    options.allow_outside_uris};
  parser.SetFsCallbacks(tinygltf::FsCallbacks{base_dir.empty() ? &no_file_exists : &fs_file_exists, &fs_expand_path,
                                              &fs_read_whole_file, &fs_write_whole_file, &root});
  std::string err, warn;
  bool ok = false;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  try {
    if (binary) {
      ok = parser.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                       base_dir);
    } else {
      ok = parser.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                      static_cast<unsigned int>(bytes.size()), base_dir);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(located_message(name, "", "cannot parse glTF: " + first_line(e.what())));
  }
  // tinygltf reports some errors (e.g. a buffer without uri) yet succeeds;
  // any error text is fatal here.
  std::string problem = gltf::tidy_parser_message(first_line(err));
  if (!ok && problem.empty()) problem = gltf::tidy_parser_message(first_line(warn));
  if (!ok || !problem.empty()) {
    if (problem.empty()) problem = "not a valid glTF file";
    throw InputError(located_message(name, "", (binary ? "invalid GLB: " : "invalid glTF: ") + problem));
  }

  Scene scene = convert_model(model, name, options);
  std::vector<std::string> parse_warnings = container_warnings;
  gltf::append_parser_warnings(warn, name, parse_warnings);
  scene.warnings.insert(scene.warnings.begin(), parse_warnings.begin(), parse_warnings.end());
  return scene;
}

}  // namespace

Scene load_gltf(const std::filesystem::path& file, const GltfLoadOptions& options) {
  const std::string name = file.string();
  const std::string contents = read_input_file(file, "scene", kMaxFileBytes);
  std::error_code ec;
  std::filesystem::path base_dir = std::filesystem::absolute(file, ec).parent_path();
  if (ec) base_dir = std::filesystem::current_path(ec) / file.parent_path();
  return load_gltf_bytes({reinterpret_cast<const unsigned char*>(contents.data()), contents.size()}, name,
                         base_dir.string(), options);
}

Scene load_gltf_from_memory(std::span<const unsigned char> bytes, const std::string& name,
                            const GltfLoadOptions& options) {
  return load_gltf_bytes(bytes, name, "", options);
}

}  // namespace camanim
