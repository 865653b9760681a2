#include "camanim/scene/gltf_accessors.hpp"

#include <algorithm>
#include <bit>

#include "camanim/scene/mesh_build.hpp"

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian; the accessor reader copies them as is");

namespace camanim::gltf {
namespace {

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices are never vertex attributes or indices
  }
}

}  // namespace

AccessorReader::AccessorReader(const LoadContext& context) : context_(context), model_(context.model) {
  std::uint64_t buffer_bytes = 0;
  for (const tinygltf::Buffer& buffer : model_.buffers) buffer_bytes += buffer.data.size();
  // Decoded vertex data may exceed the buffers (shared accessors, sparse
  // accessors without a bufferView) but not without bound.
  budget_bytes_ = (std::uint64_t{256} << 20) + 64 * buffer_bytes;
}

void AccessorReader::charge(std::uint64_t bytes, const std::string& item) {
  if (bytes > budget_bytes_) {
    context_.fail(item, "decoded data would exceed " + std::to_string(budget_bytes_ >> 20) +
                            " MiB; the file is implausibly large for its buffers");
  }
  budget_bytes_ -= bytes;
}

// Pointer to [offset, offset + length) of a bufferView, after checking that the
// range lies inside the view and the view inside its buffer.
const std::uint8_t* AccessorReader::checked_range(int buffer_view, std::uint64_t offset, std::uint64_t length,
                                                  const std::string& item, const std::string& what) const {
  if (!in_range(buffer_view, model_.bufferViews.size())) {
    context_.fail(item, what + ": bufferView " + std::to_string(buffer_view) + " does not exist");
  }
  const tinygltf::BufferView& view = model_.bufferViews[std::size_t(buffer_view)];
  const std::string view_item = indexed("bufferViews", std::size_t(buffer_view));
  if (!in_range(view.buffer, model_.buffers.size())) {
    context_.fail(view_item, "buffer " + std::to_string(view.buffer) + " does not exist");
  }
  const std::uint64_t buffer_size = model_.buffers[std::size_t(view.buffer)].data.size();
  if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
    context_.fail(view_item, "byteOffset " + std::to_string(view.byteOffset) + " + byteLength " +
                                 std::to_string(view.byteLength) + " runs past the end of buffers[" +
                                 std::to_string(view.buffer) + "] (" + std::to_string(buffer_size) + " bytes)");
  }
  if (offset > view.byteLength || length > view.byteLength - offset) {
    context_.fail(item, what + " needs bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
                            " of bufferViews[" + std::to_string(buffer_view) + "], which has " +
                            std::to_string(view.byteLength));
  }
  return model_.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + offset;
}

AccessorReader::View AccessorReader::accessor_view(int accessor_index, const std::string& item,
                                                   std::span<const int> components) {
  if (!in_range(accessor_index, model_.accessors.size())) {
    context_.fail(item, "accessor " + std::to_string(accessor_index) + " does not exist (the file has " +
                            std::to_string(model_.accessors.size()) + ")");
  }
  const tinygltf::Accessor& accessor = model_.accessors[std::size_t(accessor_index)];
  const std::string acc_item = indexed("accessors", std::size_t(accessor_index));
  View view;
  view.count = accessor.count;
  view.component_type = accessor.componentType;
  view.components = component_count(accessor.type);
  view.normalized = accessor.normalized;
  const int size = component_size(accessor.componentType);
  if (size == 0) {
    context_.fail(acc_item, "componentType " + std::to_string(accessor.componentType) + " is not valid in glTF 2.0");
  }
  if (std::find(components.begin(), components.end(), view.components) == components.end()) {
    context_.fail(acc_item, "type does not suit its use as " + item);
  }
  if (accessor.normalized && (accessor.componentType == kFloat || accessor.componentType == kUnsignedInt)) {
    context_.fail(acc_item, "normalized is not allowed for this componentType");
  }
  const std::uint64_t element = std::uint64_t(size) * std::uint64_t(view.components);
  if (view.count > (std::uint64_t{1} << 40)) context_.fail(acc_item, "count is implausibly large");

  if (accessor.bufferView >= 0 || accessor.bufferView < -1) {
    if (!in_range(accessor.bufferView, model_.bufferViews.size())) {
      context_.fail(acc_item, "bufferView " + std::to_string(accessor.bufferView) + " does not exist");
    }
    const tinygltf::BufferView& buffer_view = model_.bufferViews[std::size_t(accessor.bufferView)];
    view.stride = buffer_view.byteStride != 0 ? buffer_view.byteStride : std::size_t(element);
    if (view.stride < element) {
      context_.fail(acc_item, "byteStride " + std::to_string(view.stride) + " of bufferViews[" +
                                  std::to_string(accessor.bufferView) + "] is smaller than one element (" +
                                  std::to_string(element) + " bytes)");
    }
    if (view.count > 0) {
      const std::uint64_t length = std::uint64_t(view.stride) * (view.count - 1) + element;
      view.data = checked_range(accessor.bufferView, accessor.byteOffset, length, acc_item,
                                "count " + std::to_string(view.count));
    }
  } else if (!accessor.sparse.isSparse) {
    // Allowed by the spec (all zeros) but useless for geometry: say so.
    context_.fail(acc_item, "has neither a bufferView nor sparse values");
  }
  return view;
}

std::vector<float> AccessorReader::read_floats(int accessor_index, const std::string& item,
                                               std::span<const int> components, int& components_out) {
  const View view = accessor_view(accessor_index, item, components);
  const tinygltf::Accessor& accessor = model_.accessors[std::size_t(accessor_index)];
  const std::string acc_item = indexed("accessors", std::size_t(accessor_index));
  const auto n = std::size_t(view.components);
  charge(std::uint64_t(view.count) * n * sizeof(float), acc_item);
  components_out = view.components;
  std::vector<float> values(view.count * n, 0.0f);
  const auto size = std::size_t(component_size(view.component_type));
  if (view.data != nullptr) {
    for (std::size_t i = 0; i < view.count; ++i) {
      const std::uint8_t* element = view.data + i * view.stride;
      for (std::size_t c = 0; c < n; ++c) {
        values[i * n + c] = component_as_float(element + c * size, view.component_type, view.normalized);
      }
    }
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    const std::string sparse_item = acc_item + ".sparse";
    if (sparse.count < 1 || std::size_t(sparse.count) > view.count) {
      context_.fail(sparse_item, "count " + std::to_string(sparse.count) + " is outside 1.." +
                                     std::to_string(view.count));
    }
    const int index_size = component_size(sparse.indices.componentType);
    if (sparse.indices.componentType != kUnsignedByte && sparse.indices.componentType != kUnsignedShort &&
        sparse.indices.componentType != kUnsignedInt) {
      context_.fail(sparse_item + ".indices", "componentType must be an unsigned integer type");
    }
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
      context_.fail(sparse_item, "byteOffset is negative");
    }
    const auto count = std::size_t(sparse.count);
    const std::uint8_t* indices =
        checked_range(sparse.indices.bufferView, std::uint64_t(sparse.indices.byteOffset),
                      std::uint64_t(count) * std::uint64_t(index_size), sparse_item + ".indices", "indices");
    const std::uint64_t element = std::uint64_t(size) * n;
    const std::uint8_t* sparse_values =
        checked_range(sparse.values.bufferView, std::uint64_t(sparse.values.byteOffset),
                      std::uint64_t(count) * element, sparse_item + ".values", "values");
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t target = component_as_index(indices + k * std::size_t(index_size),
                                                      sparse.indices.componentType);
      if (target >= view.count) {
        context_.fail(sparse_item + ".indices", "index " + std::to_string(target) + " at position " +
                                                    std::to_string(k) + " is out of range (count " +
                                                    std::to_string(view.count) + ")");
      }
      for (std::size_t c = 0; c < n; ++c) {
        values[std::size_t(target) * n + c] = component_as_float(
            sparse_values + k * std::size_t(element) + c * size, view.component_type, view.normalized);
      }
    }
  }
  return values;
}

std::vector<std::uint32_t> AccessorReader::read_indices(int accessor_index, const std::string& item) {
  static constexpr int kScalar[] = {1};
  const tinygltf::Accessor* accessor =
      in_range(accessor_index, model_.accessors.size()) ? &model_.accessors[std::size_t(accessor_index)] : nullptr;
  if (accessor != nullptr && accessor->componentType != kUnsignedByte &&
      accessor->componentType != kUnsignedShort && accessor->componentType != kUnsignedInt) {
    context_.fail(indexed("accessors", std::size_t(accessor_index)),
                  "componentType " + std::to_string(accessor->componentType) + " is not allowed for indices");
  }
  if (accessor != nullptr && accessor->sparse.isSparse) {
    // Rare; go through the float path, which is exact below 2^24.
    int components = 0;
    std::vector<float> values = read_floats(accessor_index, item, kScalar, components);
    std::vector<std::uint32_t> indices(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) indices[i] = static_cast<std::uint32_t>(values[i]);
    return indices;
  }
  const View view = accessor_view(accessor_index, item, kScalar);
  charge(std::uint64_t(view.count) * sizeof(std::uint32_t), indexed("accessors", std::size_t(accessor_index)));
  std::vector<std::uint32_t> indices(view.count);
  for (std::size_t i = 0; i < view.count; ++i) {
    indices[i] = component_as_index(view.data + i * view.stride, view.component_type);
  }
  return indices;
}

}  // namespace camanim::gltf
