// Camera poses with intrinsics for NeRF, 3DGS and SLAM datasets, from a shot's
// frames (`camanim sample --format nerfstudio|colmap|tum`, docs/interop.md).
// camanim's camera is glTF's: camera-to-world rotation R, camera looks down
// local -Z, +Y up, +X right; pixel (0, 0)'s top-left corner is the origin and
// pixel centres are at +0.5, as in COLMAP and nerfstudio. So a pinhole with
//   fy = (h / 2) / tan(vfov / 2),  fx = fy (square pixels),  cx = w / 2,  cy = h / 2
// projects exactly as FrameCamera does. The formats differ in their axes:
//   nerfstudio  transform_matrix = [R | C] camera-to-world, OpenGL axes (x right, y up, z back): R as is;
//   COLMAP      world-to-camera, OpenCV axes (x right, y down, z forward):
//               R_cv = diag(1, -1, -1) R^T, t = -R_cv C, quaternion qw first;
//   TUM         camera-to-world, OpenCV axes: R diag(1, -1, -1) and C, quaternion qx qy qz qw.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "camanim/sequence/shot.hpp"

namespace camanim {

enum class DatasetFormat { nerfstudio, colmap, tum };

struct DatasetFormatInfo {
  DatasetFormat value;
  std::string_view name;
};

inline constexpr std::array<DatasetFormatInfo, 3> kDatasetFormats{{
    {DatasetFormat::nerfstudio, "nerfstudio"},
    {DatasetFormat::colmap, "colmap"},
    {DatasetFormat::tum, "tum"},
}};

std::optional<DatasetFormat> parse_dataset_format(std::string_view name);

struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

// The pinhole that projects as make_frame_camera(pose, width, height) does.
PinholeIntrinsics pinhole_intrinsics(double vfov_degrees, int width, int height);

struct DatasetOptions {
  int width = 0, height = 0;      // frame size (the path's resolution unless overridden)
  std::vector<int> frames;        // frames to export, ascending
  std::string image_pattern = "frame_####.png";  // file names of the rendered frames (render -o)
};

// The files of the export: name (relative to the output) and contents.
// nerfstudio: transforms.json; colmap: cameras.txt, images.txt, points3D.txt
// (no points); tum: trajectory.txt.
struct DatasetFile {
  std::string name;
  std::string contents;
};

std::vector<DatasetFile> export_dataset_poses(const Shot& shot, DatasetFormat format, const DatasetOptions& options);

}  // namespace camanim
