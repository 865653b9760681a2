// `camanim path export`: a camanim path as an animated glTF camera
// (docs/interop.md), for Blender, three.js and other glTF tools. One camera
// node, animated per frame (LINEAR translation and rotation, quaternions kept
// on one hemisphere, key times f / fps from 0), a perspective camera with the
// path's yfov and aspectRatio, and yfov animated through KHR_animation_pointer
// when the fov changes. The path file itself goes into the node's
// extras.camanim_path, so that `path import` gives the same path back.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "camanim/path/path_file.hpp"

namespace camanim {

struct CameraExportOptions {
  std::filesystem::path output;  // .gltf (buffers embedded as a data URI) or .glb
  std::optional<std::filesystem::path> scene;  // write a copy of this scene with the camera added
  std::optional<double> fps;                   // default: the path's
  bool overwrite = false;
};

// The file's bytes. `path_text` is the path file's JSON, stored in the extras.
// Throws InputError for an unknown output extension or an unreadable scene.
std::vector<std::uint8_t> export_gltf_camera(const CameraPath& path, const std::string& path_text,
                                             const CameraExportOptions& options);

// Reads the path file, exports it and writes options.output atomically
// (refusing to replace an existing file unless options.overwrite).
void write_gltf_camera(const std::filesystem::path& path_file, const CameraExportOptions& options);

// The name of the exported camera node and its animation.
inline constexpr const char* kExportedCameraName = "camanim camera";

}  // namespace camanim
