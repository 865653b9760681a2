// glTF loading: tinygltf (Debian's shared library) parses, the gltf_*.cpp files
// of this module validate everything the renderer will trust and flatten it into
// camanim::Scene. This file reads the file and runs those steps in order.
#include "camanim/scene/gltf_loader.hpp"

#include <cstring>
#include <exception>
#include <fstream>
#include <system_error>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"
#include "camanim/scene/gltf_context.hpp"
#include "camanim/scene/gltf_materials.hpp"
#include "camanim/scene/gltf_meshes.hpp"
#include "camanim/scene/gltf_nodes.hpp"
#include "camanim/scene/gltf_validation.hpp"

namespace camanim {
namespace {

// Input files and external resources above this size are refused (the GLB
// format itself cannot describe more than 4 GiB).
constexpr std::uintmax_t kMaxFileBytes = (std::uintmax_t{1} << 32) - 1;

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

// --- The loader's steps -------------------------------------------------------

Scene convert_model(const tinygltf::Model& model, const std::string& file, const GltfLoadOptions& options) {
  gltf::LoadContext context{model, file, options, Scene{}};
  context.scene.source = context.file;
  gltf::check_asset(context);
  const int scene_index = gltf::choose_scene(context);
  gltf::convert_materials(context);
  gltf::MeshConverter meshes(context);
  gltf::walk_nodes(context, meshes, scene_index);
  meshes.warn_skipped_primitives();
  if (!model.skins.empty()) context.warn("skins", "skinning is ignored; meshes are used in their bind pose");
  if (context.scene.instanced_triangle_count() == 0) {
    context.fail(gltf::indexed("scenes", std::size_t(scene_index)),
                 "no triangle mesh is reachable from this scene");
  }
  gltf::compute_bounds(context.scene);
  return std::move(context.scene);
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
  std::string problem = gltf::tidy_parser_message(first_line(err));
  if (!ok && problem.empty()) problem = gltf::tidy_parser_message(first_line(warn));
  if (!ok || !problem.empty()) {
    if (problem.empty()) problem = "not a valid glTF file";
    throw InputError(located_message(name, "", (binary ? "invalid GLB: " : "invalid glTF: ") + problem));
  }

  Scene scene = convert_model(model, name, options);
  std::vector<std::string> parse_warnings;
  gltf::append_parser_warnings(warn, name, parse_warnings);
  scene.warnings.insert(scene.warnings.begin(), parse_warnings.begin(), parse_warnings.end());
  return scene;
}

}  // namespace camanim
