#include "camanim/interchange/dataset_poses.hpp"

#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "camanim/base/name_table.hpp"
#include "camanim/base/text.hpp"
#include "camanim/camera/frame_camera.hpp"
#include "camanim/sequence/frame_list.hpp"

namespace camanim {
using Json = nlohmann::json;

std::optional<DatasetFormat> parse_dataset_format(std::string_view name) { return value_in(kDatasetFormats, name); }

PinholeIntrinsics pinhole_intrinsics(double vfov_degrees, int width, int height) {
  const double tan_half = std::tan(vfov_degrees * 3.14159265358979323846 / 360.0);
  PinholeIntrinsics intrinsics;
  intrinsics.fy = 0.5 * height / tan_half;
  intrinsics.fx = intrinsics.fy;
  intrinsics.cx = 0.5 * width;
  intrinsics.cy = 0.5 * height;
  intrinsics.width = width;
  intrinsics.height = height;
  return intrinsics;
}

namespace {

struct FramePose {
  int frame = 0;
  double time = 0.0;
  FrameCamera camera;  // right, up, forward: camanim's own camera for the frame
  PinholeIntrinsics intrinsics;
  std::string file_name;
};

std::vector<FramePose> frame_poses(const Shot& shot, const DatasetOptions& options) {
  std::vector<FramePose> poses;
  for (const int frame : options.frames) {
    const PathSample sample = shot.sample(frame);
    FramePose pose;
    pose.frame = frame;
    pose.time = sample.time;
    pose.camera = make_frame_camera(sample.pose, options.width, options.height);
    pose.intrinsics = pinhole_intrinsics(sample.pose.vfov_degrees, options.width, options.height);
    pose.file_name = frame_output_path(options.image_pattern, frame).generic_string();
    poses.push_back(std::move(pose));
  }
  return poses;
}

bool same_intrinsics(const std::vector<FramePose>& poses) {
  for (const FramePose& pose : poses)
    if (pose.intrinsics.fy != poses.front().intrinsics.fy) return false;
  return true;
}

// Rows of a rotation matrix given as its three rows, to a unit quaternion with w >= 0.
Quat quat_from_rows(const glm::dvec3& row0, const glm::dvec3& row1, const glm::dvec3& row2) {
  glm::dmat3 m;
  for (int c = 0; c < 3; ++c) m[c] = glm::dvec3(row0[c], row1[c], row2[c]);  // glm is column-major
  Quat q = glm::normalize(glm::quat_cast(m));
  return q.w < 0.0 ? -q : q;
}

std::string numbers(std::initializer_list<double> values) {
  std::string text;
  for (const double value : values) {
    if (!text.empty()) text += ' ';
    text += format_double(value);
  }
  return text;
}

void add_intrinsics(Json& object, const PinholeIntrinsics& k) {
  object["fl_x"] = k.fx;
  object["fl_y"] = k.fy;
  object["cx"] = k.cx;
  object["cy"] = k.cy;
  object["w"] = k.width;
  object["h"] = k.height;
}

DatasetFile nerfstudio(const std::vector<FramePose>& poses) {
  Json root = {{"camera_model", "OPENCV"}, {"k1", 0.0}, {"k2", 0.0}, {"p1", 0.0}, {"p2", 0.0}};
  const bool shared = same_intrinsics(poses);
  if (!poses.empty()) add_intrinsics(root, poses.front().intrinsics);
  Json frames = Json::array();
  for (const FramePose& pose : poses) {
    const FrameCamera& c = pose.camera;
    const glm::dvec3 back = -c.forward;
    Json frame = {{"file_path", pose.file_name},
                  {"transform_matrix",
                   {{c.right.x, c.up.x, back.x, c.origin.x},
                    {c.right.y, c.up.y, back.y, c.origin.y},
                    {c.right.z, c.up.z, back.z, c.origin.z},
                    {0.0, 0.0, 0.0, 1.0}}},
                  {"camanim_frame", pose.frame},
                  {"camanim_time", pose.time}};
    if (!shared) add_intrinsics(frame, pose.intrinsics);  // nerfstudio reads per-frame intrinsics when present
    frames.push_back(std::move(frame));
  }
  root["frames"] = std::move(frames);
  return {"transforms.json", root.dump(2) + "\n"};
}

std::vector<DatasetFile> colmap(const std::vector<FramePose>& poses) {
  const bool shared = same_intrinsics(poses);
  std::string cameras =
      "# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
      "# PINHOLE params: fx, fy, cx, cy (pixel centres at +0.5)\n";
  std::string images =
      "# Image list with two lines of data per image:\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
      "# World-to-camera, OpenCV axes (x right, y down, z forward).\n";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const FramePose& pose = poses[i];
    const int image_id = static_cast<int>(i) + 1;
    const int camera_id = shared ? 1 : image_id;
    const PinholeIntrinsics& k = pose.intrinsics;
    if (!shared || i == 0)
      cameras += std::to_string(camera_id) + " PINHOLE " + std::to_string(k.width) + " " + std::to_string(k.height) + " " +
                 numbers({k.fx, k.fy, k.cx, k.cy}) + "\n";
    const FrameCamera& c = pose.camera;
    // Rows of R_cv: the camera's OpenCV axes in world space.
    const glm::dvec3 x = c.right, y = -c.up, z = c.forward;
    const Quat q = quat_from_rows(x, y, z);
    const glm::dvec3 t{-glm::dot(x, c.origin), -glm::dot(y, c.origin), -glm::dot(z, c.origin)};
    images += std::to_string(image_id) + " " + numbers({q.w, q.x, q.y, q.z, t.x, t.y, t.z}) + " " +
              std::to_string(camera_id) + " " + pose.file_name + "\n\n";
  }
  return {{"cameras.txt", cameras},
          {"images.txt", images},
          {"points3D.txt", "# 3D point list (empty: camanim exports cameras only)\n"}};
}

DatasetFile tum(const std::vector<FramePose>& poses) {
  std::string text = "# camanim camera-to-world poses, OpenCV axes (x right, y down, z forward)\n"
                     "# timestamp tx ty tz qx qy qz qw\n";
  for (const FramePose& pose : poses) {
    const FrameCamera& c = pose.camera;
    // Columns of R_wc (camera axes in world space) are the rows of its transpose.
    const glm::dvec3 x = c.right, y = -c.up, z = c.forward;
    glm::dmat3 world_from_camera(x, y, z);
    Quat q = glm::normalize(glm::quat_cast(world_from_camera));
    if (q.w < 0.0) q = -q;
    text += numbers({pose.time, c.origin.x, c.origin.y, c.origin.z, q.x, q.y, q.z, q.w}) + "\n";
  }
  return {"trajectory.txt", text};
}

}  // namespace

std::vector<DatasetFile> export_dataset_poses(const Shot& shot, DatasetFormat format, const DatasetOptions& options) {
  const std::vector<FramePose> poses = frame_poses(shot, options);
  switch (format) {
    case DatasetFormat::nerfstudio: return {nerfstudio(poses)};
    case DatasetFormat::colmap: return colmap(poses);
    case DatasetFormat::tum: return {tum(poses)};
  }
  return {};
}

}  // namespace camanim
