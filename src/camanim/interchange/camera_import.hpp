// `camanim path import`: a glTF scene's camera as a camanim path file
// (docs/interop.md). camanim paths interpolate with Catmull-Rom and quaternion
// Bezier splines, which reproduce none of glTF's STEP, LINEAR or CUBICSPLINE
// curves between keys, so an animated camera is sampled at every frame: the
// path then passes through the glTF pose at every frame time (to rounding),
// and only poses between frames differ. A still camera becomes a 1 s still shot.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "camanim/interchange/gltf_camera.hpp"

namespace camanim {

struct CameraImportOptions {
  GltfCameraChoice choice;
  std::optional<double> fps;  // default: 24 (glTF has no frame rate)
  bool resample = false;      // ignore a camanim path stored in the node's extras by `path export`
};

struct CameraImport {
  std::string path_text;  // the path file, JSON
  std::vector<std::string> notes;  // what was imported and how, for the log
  std::vector<std::string> warnings;
};

// Throws InputError naming the scene file and the item.
CameraImport import_gltf_camera(const std::filesystem::path& scene, const CameraImportOptions& options);

// The key times of an import at `fps` over [start, end]: start + f / fps for
// every whole frame, and `end` itself when it does not land on a frame.
std::vector<double> frame_key_times(double start, double end, double fps);

}  // namespace camanim
