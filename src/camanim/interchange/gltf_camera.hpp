// A camera of a glTF scene and how an animation moves it: the camera node's
// world transform with every ancestor's animated TRS, evaluated with each
// sampler's own interpolation (anim/key_sampler.hpp: glTF 2.0, section 3.11 and
// appendix C); rotations normalised afterwards.
// yfov follows KHR_animation_pointer channels on /cameras/N/perspective/yfov.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/anim/camera_track.hpp"
#include "camanim/anim/key_sampler.hpp"
#include "camanim/interchange/gltf_file.hpp"

namespace camanim {

struct GltfCameraChoice {
  std::string camera;     // node or camera name, or a camera index; empty = the first camera node
  std::string animation;  // animation name or index; empty = the first that moves the camera
};

class GltfCameraRig {
 public:
  // Picks the camera node and the animation. Throws InputError naming the file
  // and the item (no camera, unknown name, orthographic camera, bad animation data).
  GltfCameraRig(const GltfFile& file, const GltfCameraChoice& choice);

  int node() const { return node_; }
  int camera() const { return camera_; }
  const std::string& node_name() const { return node_name_; }
  std::optional<int> animation() const { return animation_; }  // none: a still camera
  std::string animation_name() const { return animation_name_; }
  bool animated() const { return !channels_.empty(); }
  double start_time() const { return start_; }
  double end_time() const { return end_; }
  std::optional<double> aspect_ratio() const { return aspect_ratio_; }
  double znear() const { return znear_; }
  bool vfov_animated() const { return yfov_channel_ >= 0; }
  // The interpolation every moving channel uses, or nullopt when they differ.
  std::optional<GltfInterpolation> interpolation() const;
  // World pose at time t: position, camera-to-world rotation (scale removed),
  // vfov in degrees.
  CameraPose pose_at(double t) const;
  // Ancestors' scale or shear leaves the rotation inexact: the largest
  // deviation from orthonormal seen by pose_at (0 when the chain is rigid).
  double max_shear() const { return max_shear_; }
  // The camanim path stored by `camanim path export` in the node's extras, as JSON text; empty if none.
  const std::string& stored_path() const { return stored_path_; }

 private:
  struct NodeRest {
    glm::dvec3 translation{0.0};
    glm::dvec4 rotation_xyzw{0, 0, 0, 1};
    glm::dvec3 scale{1.0};
    std::optional<glm::dmat4> matrix;
    int parent = -1;
  };
  struct Channel {
    int node = -1;
    int target = 0;  // 0 translation, 1 rotation, 2 scale, 3 yfov
    GltfSampler sampler;
  };
  glm::dmat4 local_matrix(int node, double t) const;

  std::vector<NodeRest> nodes_;
  std::vector<Channel> channels_;  // only those that move the camera node, its ancestors or its yfov
  int node_ = -1, camera_ = -1;
  std::string node_name_;
  std::optional<int> animation_;
  std::string animation_name_;
  double start_ = 0.0, end_ = 0.0;
  double yfov_ = 0.0;  // radians
  int yfov_channel_ = -1;
  std::optional<double> aspect_ratio_;
  double znear_ = 0.0;
  mutable double max_shear_ = 0.0;
  std::string stored_path_;
};

}  // namespace camanim
