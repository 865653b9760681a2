#include "camanim/interchange/gltf_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "camanim/anim/quat_math.hpp"
#include "camanim/base/text.hpp"

namespace camanim {
using Json = nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string indexed(const char* array, std::size_t index) { return std::string(array) + "[" + std::to_string(index) + "]"; }

const Json& array_field(const Json& object, const char* field) {
  static const Json empty = Json::array();
  const auto found = object.find(field);
  return found != object.end() && found->is_array() ? *found : empty;
}

}  // namespace

GltfCameraRig::GltfCameraRig(const GltfFile& file, const GltfCameraChoice& choice) {
  const Json& root = file.json();
  const Json& nodes = array_field(root, "nodes");
  const Json& cameras = array_field(root, "cameras");
  nodes_.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Json& node = nodes[i];
    const std::string item = indexed("nodes", i);
    if (!node.is_object()) file.fail(item, "is not an object");
    NodeRest& rest = nodes_[i];
    auto numbers = [&](const char* field, std::size_t count) {
      std::vector<double> values;
      const auto found = node.find(field);
      if (found == node.end()) return values;
      if (!found->is_array() || found->size() != count) file.fail(item + "." + field, "expected " + std::to_string(count) + " numbers");
      for (const Json& v : *found) {
        if (!v.is_number()) file.fail(item + "." + field, "expected numbers");
        values.push_back(v.get<double>());
      }
      return values;
    };
    if (const auto t = numbers("translation", 3); !t.empty()) rest.translation = {t[0], t[1], t[2]};
    if (const auto r = numbers("rotation", 4); !r.empty()) rest.rotation_xyzw = {r[0], r[1], r[2], r[3]};
    if (const auto s = numbers("scale", 3); !s.empty()) rest.scale = {s[0], s[1], s[2]};
    if (const auto m = numbers("matrix", 16); !m.empty()) {
      glm::dmat4 matrix;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) matrix[c][r] = m[c * 4 + r];  // column-major, as glm
      rest.matrix = matrix;
    }
  }
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (const Json& child : array_field(nodes[i], "children")) {
      const int c = child.is_number_integer() ? child.get<int>() : -1;
      if (c < 0 || c >= static_cast<int>(nodes.size()) || nodes_[c].parent >= 0)
        file.fail(indexed("nodes", i) + ".children", "invalid child " + child.dump());
      nodes_[c].parent = static_cast<int>(i);
    }

  // The camera node.
  auto camera_of = [&](std::size_t i) {
    const auto found = nodes[i].find("camera");
    return found != nodes[i].end() && found->is_number_integer() ? found->get<int>() : -1;
  };
  std::string available;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const int camera = camera_of(i);
    if (camera < 0) continue;
    if (camera >= static_cast<int>(cameras.size())) file.fail(indexed("nodes", i) + ".camera", "does not exist");
    const std::string node_name = nodes[i].value("name", "");
    const std::string camera_name = cameras[camera].value("name", "");
    available += (available.empty() ? "" : ", ") + (node_name.empty() ? indexed("nodes", i) : "'" + node_name + "'");
    const bool chosen = choice.camera.empty() ? node_ < 0
                        : is_index_text(choice.camera) ? node_ < 0 && std::to_string(camera) == choice.camera
                                                       : node_ < 0 && (node_name == choice.camera || camera_name == choice.camera);
    if (chosen) {
      node_ = static_cast<int>(i);
      camera_ = camera;
      node_name_ = node_name.empty() ? indexed("nodes", i) : node_name;
    }
  }
  if (node_ < 0) {
    if (available.empty()) file.fail("nodes", "no node has a camera");
    file.fail("--camera", "no camera node '" + choice.camera + "' (cameras: " + available + ")");
  }
  const std::string camera_item = indexed("cameras", camera_);
  const Json& camera = cameras[camera_];
  if (camera.value("type", "") != "perspective")
    file.fail(camera_item, "is " + camera.value("type", std::string("untyped")) + "; camanim paths are perspective");
  const Json& perspective = camera.value("perspective", Json::object());
  if (!perspective.is_object() || !perspective.contains("yfov") || !perspective["yfov"].is_number())
    file.fail(camera_item + ".perspective.yfov", "missing");
  yfov_ = perspective["yfov"].get<double>();
  if (!(yfov_ > 0.0 && yfov_ < kPi)) file.fail(camera_item + ".perspective.yfov", "must be in (0, pi)");
  if (perspective.contains("aspectRatio") && perspective["aspectRatio"].is_number() && perspective["aspectRatio"].get<double>() > 0.0)
    aspect_ratio_ = perspective["aspectRatio"].get<double>();
  znear_ = perspective.value("znear", 0.0);
  const Json& extras = nodes[node_].value("extras", Json::object());
  if (extras.is_object() && extras.contains("camanim_path") && extras["camanim_path"].is_object())
    stored_path_ = extras["camanim_path"].dump(2) + "\n";

  // The animation: channels on the camera node, its ancestors, or its yfov.
  std::vector<bool> in_chain(nodes.size(), false);
  for (int n = node_; n >= 0; n = nodes_[n].parent) in_chain[n] = true;
  const std::string yfov_pointer = "/cameras/" + std::to_string(camera_) + "/perspective/yfov";
  const Json& animations = array_field(root, "animations");
  auto relevant = [&](const Json& channel, int& node, int& target) {
    const Json& channel_target = channel.value("target", Json::object());
    const std::string path = channel_target.value("path", "");
    if (path == "pointer") {
      const Json& pointer = channel_target.value("extensions", Json::object()).value("KHR_animation_pointer", Json::object());
      if (pointer.value("pointer", "") != yfov_pointer) return false;
      target = 3;
      return true;
    }
    node = channel_target.value("node", -1);
    target = path == "translation" ? 0 : path == "rotation" ? 1 : path == "scale" ? 2 : -1;
    return target >= 0 && node >= 0 && node < static_cast<int>(nodes.size()) && in_chain[node];
  };
  for (std::size_t a = 0; a < animations.size() && !animation_; ++a) {
    const bool chosen = choice.animation.empty()
                            ? std::any_of(array_field(animations[a], "channels").begin(), array_field(animations[a], "channels").end(),
                                          [&](const Json& c) { int n = -1, t = -1; return relevant(c, n, t); })
                            : is_index_text(choice.animation) ? std::to_string(a) == choice.animation
                                                              : animations[a].value("name", "") == choice.animation;
    if (chosen) animation_ = static_cast<int>(a);
  }
  if (!choice.animation.empty() && !animation_)
    file.fail("--animation", "no animation '" + choice.animation + "' (the file has " + std::to_string(animations.size()) + ")");
  if (!animation_) return;  // a still camera
  const Json& animation = animations[*animation_];
  animation_name_ = animation.value("name", indexed("animations", *animation_));
  const Json& samplers = array_field(animation, "samplers");
  bool first = true;
  const Json& channels = array_field(animation, "channels");
  for (std::size_t c = 0; c < channels.size(); ++c) {
    Channel channel;
    if (!relevant(channels[c], channel.node, channel.target)) continue;
    const std::string item = indexed("animations", *animation_) + "." + indexed("channels", c);
    const int s = channels[c].value("sampler", -1);
    if (s < 0 || s >= static_cast<int>(samplers.size())) file.fail(item + ".sampler", "does not exist");
    if (channel.target != 3 && nodes_[channel.node].matrix)
      file.fail(item, "animates a node that has a matrix (not allowed by glTF)");
    const Json& sampler = samplers[s];
    const std::string sampler_item = indexed("animations", *animation_) + "." + indexed("samplers", s);
    const std::string interpolation = sampler.value("interpolation", "LINEAR");
    const std::optional<GltfInterpolation> kind = interpolation_from_name(interpolation);
    if (!kind) file.fail(sampler_item + ".interpolation", "unknown '" + interpolation + "'");
    channel.sampler.interpolation = *kind;
    channel.sampler.components = channel.target == 1 ? 4 : channel.target == 3 ? 1 : 3;
    channel.sampler.times = file.read_accessor(sampler.value("input", -1), 1, sampler_item + ".input");
    channel.sampler.values = file.read_accessor(sampler.value("output", -1), channel.sampler.components, sampler_item + ".output");
    if (const std::optional<SamplerProblem> wrong = sampler_problem(channel.sampler))
      file.fail(sampler_item + "." + wrong->field, wrong->text);
    if (channel.sampler.times.front() < 0.0) file.fail(sampler_item + ".input", "negative key time");
    start_ = first ? channel.sampler.times.front() : std::min(start_, channel.sampler.times.front());
    end_ = first ? channel.sampler.times.back() : std::max(end_, channel.sampler.times.back());
    first = false;
    if (channel.target == 3) yfov_channel_ = static_cast<int>(channels_.size());
    channels_.push_back(std::move(channel));
  }
}

std::optional<GltfInterpolation> GltfCameraRig::interpolation() const {
  if (channels_.empty()) return std::nullopt;
  for (const Channel& channel : channels_)
    if (channel.sampler.interpolation != channels_.front().sampler.interpolation) return std::nullopt;
  return channels_.front().sampler.interpolation;
}

glm::dmat4 GltfCameraRig::local_matrix(int node, double t) const {
  const NodeRest& rest = nodes_[node];
  if (rest.matrix) return *rest.matrix;
  glm::dvec3 translation = rest.translation, scale = rest.scale;
  glm::dvec4 rotation = rest.rotation_xyzw;
  for (const Channel& channel : channels_) {
    if (channel.node != node || channel.target == 3) continue;
    const std::vector<double> v = evaluate_sampler(channel.sampler, t, channel.target == 1);
    if (channel.target == 0) translation = {v[0], v[1], v[2]};
    if (channel.target == 1) rotation = {v[0], v[1], v[2], v[3]};
    if (channel.target == 2) scale = {v[0], v[1], v[2]};
  }
  return trs_matrix(translation, glm::normalize(quat_from_xyzw(rotation.x, rotation.y, rotation.z, rotation.w)), scale);
}

CameraPose GltfCameraRig::pose_at(double t) const {
  glm::dmat4 world(1.0);
  for (int n = node_; n >= 0; n = nodes_[n].parent) world = local_matrix(n, t) * world;
  CameraPose pose;
  pose.position = glm::dvec3(world[3]);
  // Scale in the chain is removed; shear (non-uniform scale under a rotation) is measured.
  const glm::dvec3 x = glm::dvec3(world[0]), y = glm::dvec3(world[1]), z = glm::dvec3(world[2]);
  const glm::dvec3 back = glm::normalize(z);
  const glm::dvec3 right = glm::normalize(glm::cross(y, back));
  const glm::dvec3 up = glm::cross(back, right);
  const double shear = std::max({std::abs(glm::dot(glm::normalize(x), back)), std::abs(glm::dot(glm::normalize(y), back)),
                                 std::abs(glm::dot(glm::normalize(x), glm::normalize(y))),
                                 glm::dot(glm::normalize(x), right) < 0.0 ? 1.0 : 0.0});  // a mirror counts as fully wrong
  max_shear_ = std::max(max_shear_, shear);
  pose.rotation = glm::normalize(glm::quat_cast(glm::dmat3(right, up, back)));
  double yfov = yfov_;
  if (yfov_channel_ >= 0) yfov = evaluate_sampler(channels_[yfov_channel_].sampler, t, false)[0];
  pose.vfov_degrees = yfov * 180.0 / kPi;
  return pose;
}

}  // namespace camanim
