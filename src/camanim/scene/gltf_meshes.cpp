#include "camanim/scene/gltf_meshes.hpp"

#include <algorithm>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "camanim/scene/mesh_build.hpp"

namespace camanim::gltf {

MeshConverter::MeshConverter(LoadContext& context)
    : context_(context), model_(context.model), accessors_(context) {}

int MeshConverter::convert_mesh(int mesh_index) {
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
  const int slot = int(context_.scene.meshes.size());
  context_.scene.meshes.push_back(std::move(mesh));
  mesh_slots_[mesh_index] = slot;
  return slot;
}

bool MeshConverter::convert_primitive(int mesh_index, int primitive_index, MeshPrimitive& out) {
  const tinygltf::Primitive& primitive = model_.meshes[std::size_t(mesh_index)].primitives[std::size_t(primitive_index)];
  const std::string item = indexed("meshes", std::size_t(mesh_index)) + ".primitives[" +
                           std::to_string(primitive_index) + "]";
  const int mode = primitive.mode;
  if (mode != kModeTriangles && mode != kModeStrip && mode != kModeFan) {
    if (mode < kModePoints || mode > kModeFan) {
      context_.fail(item + ".mode", "mode " + std::to_string(mode) + " is not valid");
    }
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
    context_.warn(item, "has no POSITION attribute; primitive skipped");
    return false;
  }
  if (!primitive.targets.empty() && !warned_morph_targets_) {
    warned_morph_targets_ = true;
    context_.warn(item, "morph targets are ignored; the base geometry is used");
  }
  if (primitive.material >= 0 || primitive.material < -1) {
    if (!in_range(primitive.material, model_.materials.size())) {
      context_.fail(item + ".material", "material " + std::to_string(primitive.material) + " does not exist");
    }
  }
  out.material = primitive.material;

  static constexpr int kVec2[] = {2}, kVec3[] = {3}, kVec4[] = {4}, kVec3or4[] = {3, 4};
  int components = 0;
  const std::string position_item = item + ".attributes.POSITION";
  const std::vector<float> positions = accessors_.read_floats(position_accessor, position_item, kVec3, components);
  const std::size_t vertex_count = positions.size() / 3;
  if (vertex_count > std::size_t(std::numeric_limits<std::uint32_t>::max())) {
    context_.fail(position_item, "more than 2^32 - 1 vertices");
  }
  out.positions.resize(vertex_count);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    const glm::vec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    if (!all_finite(p)) {
      context_.fail(position_item, "vertex " + std::to_string(i) + " of accessors[" +
                                       std::to_string(position_accessor) + "] is not finite");
    }
    out.positions[i] = p;
  }

  // Reads an optional per-vertex attribute; its count must match POSITION.
  auto optional_attribute = [&](const char* name, std::span<const int> allowed) -> std::vector<float> {
    const int accessor = attribute(name);
    if (accessor < 0) return {};
    const std::string attribute_item = item + ".attributes." + name;
    std::vector<float> values = accessors_.read_floats(accessor, attribute_item, allowed, components);
    if (values.size() / std::size_t(components) != vertex_count) {
      context_.fail(attribute_item, "accessors[" + std::to_string(accessor) + "] has " +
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
    sequence = accessors_.read_indices(primitive.indices, indices_item);
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      if (sequence[i] >= vertex_count) {
        context_.fail(indices_item, "index " + std::to_string(sequence[i]) + " at position " + std::to_string(i) +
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
        context_.warn(item + ".attributes.NORMAL", "zero or non-finite normals replaced by computed ones");
      }
    }
  }
  return true;
}

void MeshConverter::warn_skipped_primitives() {
  if (skipped_primitives_ > 0) {
    std::string modes;
    for (int mode : skipped_modes_) modes += (modes.empty() ? "" : ", ") + std::to_string(mode);
    context_.warn("", "skipped " + std::to_string(skipped_primitives_) +
                          " primitive(s) that are not triangles (mode " + modes + ")");
  }
}

}  // namespace camanim::gltf
