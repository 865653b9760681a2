#include "camanim/scene/gltf_nodes.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "camanim/anim/key_sampler.hpp"
#include "camanim/scene/gltf_lights.hpp"

namespace camanim::gltf {
namespace {

glm::dmat4 local_transform(const LoadContext& context, int node_index) {
  const tinygltf::Node& node = context.model.nodes[std::size_t(node_index)];
  const std::string item = indexed("nodes", std::size_t(node_index));
  auto check = [&](const std::vector<double>& values, std::size_t expected, const char* field) {
    if (values.empty()) return false;
    if (values.size() != expected) {
      context.fail(item + "." + field, "expected " + std::to_string(expected) + " numbers, got " +
                                           std::to_string(values.size()));
    }
    for (double v : values) {
      if (!std::isfinite(v)) context.fail(item + "." + field, "value is not finite");
    }
    return true;
  };
  if (check(node.matrix, 16, "matrix")) return glm::make_mat4(node.matrix.data());  // column-major
  glm::dvec3 translation(0.0), scale(1.0);
  glm::dquat rotation(1.0, 0.0, 0.0, 0.0);
  if (check(node.translation, 3, "translation")) translation = {node.translation[0], node.translation[1], node.translation[2]};
  if (check(node.rotation, 4, "rotation")) {
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // w, x, y, z
    const double length = glm::length(q);
    if (!(length > 1e-12)) context.fail(item + ".rotation", "quaternion has zero length");
    rotation = q / length;
  }
  if (check(node.scale, 3, "scale")) scale = {node.scale[0], node.scale[1], node.scale[2]};
  return trs_matrix(translation, rotation, scale);
}

void add_camera(LoadContext& context, int node_index, const glm::dmat4& world_from_node) {
  const tinygltf::Node& node = context.model.nodes[std::size_t(node_index)];
  const std::string item = indexed("nodes", std::size_t(node_index)) + ".camera";
  if (!in_range(node.camera, context.model.cameras.size())) {
    context.fail(item, "camera " + std::to_string(node.camera) + " does not exist");
  }
  const tinygltf::Camera& camera = context.model.cameras[std::size_t(node.camera)];
  const std::string camera_item = indexed("cameras", std::size_t(node.camera));
  SceneCamera out;
  out.name = camera.name;
  out.node = node_index;
  if (camera.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = camera.perspective;
    if (!(p.yfov > 0.0 && p.yfov < 3.14159265358979) || !(p.znear > 0.0) || !std::isfinite(p.zfar) ||
        p.zfar < 0.0 || !std::isfinite(p.aspectRatio) || p.aspectRatio < 0.0) {
      context.warn(camera_item, "invalid perspective parameters; camera ignored");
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
      context.warn(camera_item, "invalid orthographic parameters; camera ignored");
      return;
    }
    out.perspective = false;
    out.xmag = std::abs(o.xmag);
    out.ymag = std::abs(o.ymag);
    out.znear = o.znear;
    out.zfar = o.zfar;
  } else {
    context.warn(camera_item, "unknown camera type \"" + camera.type + "\"; camera ignored");
    return;
  }
  // glTF camera nodes should be rigid. Keep position and orientation and drop
  // any scale (Gram-Schmidt), so the renderer's rays stay unit length.
  glm::dvec3 x(world_from_node[0]), y(world_from_node[1]);
  const glm::dvec3 z(world_from_node[2]);
  const double sx = glm::length(x), sy = glm::length(y), sz = glm::length(z);
  if (!(sx > 1e-12 && sy > 1e-12 && sz > 1e-12)) {
    context.warn(item, "camera node has a degenerate transform; camera ignored");
    return;
  }
  if (std::abs(sx - 1.0) > 1e-3 || std::abs(sy - 1.0) > 1e-3 || std::abs(sz - 1.0) > 1e-3) {
    context.warn(item, "camera node transform has scale; the scale is ignored");
  }
  glm::dvec3 axis_z = z / sz;
  glm::dvec3 axis_x = x - glm::dot(x, axis_z) * axis_z;
  if (!(glm::length(axis_x) > 1e-12)) {
    context.warn(item, "camera node has a degenerate transform; camera ignored");
    return;
  }
  axis_x = glm::normalize(axis_x);
  const glm::dvec3 axis_y = glm::cross(axis_z, axis_x);
  out.world_from_camera = glm::dmat4(glm::dvec4(axis_x, 0.0), glm::dvec4(axis_y, 0.0),
                                     glm::dvec4(axis_z, 0.0), world_from_node[3]);
  context.scene.cameras.push_back(out);
}

}  // namespace

// Depth-first over the scene's node forest with an explicit stack (a hostile
// file may nest deeply). Each node may be reached once: a node that is its own
// ancestor is a cycle, a node reached twice has two parents; both are errors.
void walk_nodes(LoadContext& context, MeshConverter& meshes, int scene_index) {
  enum class State : std::uint8_t { unseen, on_path, done };
  std::vector<State> state(context.model.nodes.size(), State::unseen);
  struct Frame {
    int node;
    glm::dmat4 world_from_node;
    std::size_t next_child = 0;
  };
  std::vector<Frame> stack;

  auto enter = [&](int node_index, const glm::dmat4& world_from_parent, const std::string& item) {
    if (!in_range(node_index, context.model.nodes.size())) {
      context.fail(item, "node " + std::to_string(node_index) + " does not exist (the file has " +
                             std::to_string(context.model.nodes.size()) + " nodes)");
    }
    State& seen = state[std::size_t(node_index)];
    if (seen == State::on_path) {
      context.fail(item, "node " + std::to_string(node_index) +
                             " is its own ancestor (cycle in the node hierarchy)");
    }
    if (seen == State::done) {
      context.fail(item, "node " + std::to_string(node_index) +
                             " appears twice in the node hierarchy (a node may have one parent only)");
    }
    seen = State::on_path;
    const glm::dmat4 world = world_from_parent * local_transform(context, node_index);
    const tinygltf::Node& node = context.model.nodes[std::size_t(node_index)];
    const std::string node_item = indexed("nodes", std::size_t(node_index));
    if (node.mesh >= 0 || node.mesh < -1) {
      if (!in_range(node.mesh, context.model.meshes.size())) {
        context.fail(node_item + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
      }
      const int slot = meshes.convert_mesh(node.mesh);
      if (!context.scene.meshes[std::size_t(slot)].primitives.empty()) {
        MeshInstance instance;
        instance.mesh = slot;
        instance.world_from_object = world;
        instance.node = node_index;
        instance.mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
        context.scene.instances.push_back(instance);
      }
    }
    if (node.camera >= 0 || node.camera < -1) add_camera(context, node_index, world);
    add_light(context, node_index, world);
    stack.push_back(Frame{node_index, world});
  };

  const tinygltf::Scene& scene = context.model.scenes[std::size_t(scene_index)];
  const std::string scene_item = indexed("scenes", std::size_t(scene_index));
  for (std::size_t root = 0; root < scene.nodes.size(); ++root) {
    enter(scene.nodes[root], glm::dmat4(1.0), scene_item + ".nodes[" + std::to_string(root) + "]");
    while (!stack.empty()) {
      Frame& top = stack.back();
      const tinygltf::Node& node = context.model.nodes[std::size_t(top.node)];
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

void compute_bounds(Scene& scene) {
  for (const MeshInstance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[std::size_t(instance.mesh)];
    for (const MeshPrimitive& primitive : mesh.primitives) {
      for (const glm::vec3& p : primitive.positions) {
        scene.world_bounds.extend(glm::dvec3(instance.world_from_object * glm::dvec4(glm::dvec3(p), 1.0)));
      }
    }
  }
}

}  // namespace camanim::gltf
