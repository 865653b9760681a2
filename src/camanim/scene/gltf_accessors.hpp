// Internal to the scene module: reads glTF accessors (through their bufferViews,
// sparse or not) into typed arrays, checking every index, range and size first.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "camanim/scene/gltf_context.hpp"

namespace camanim::gltf {

// One reader per load: all reads share one budget of decoded bytes, 256 MiB plus
// 64 times the file's buffer bytes, so a small file cannot make the loader
// allocate without bound. Every problem fails through the context.
class AccessorReader {
 public:
  explicit AccessorReader(const LoadContext& context);

  // The accessor's elements as floats, components_out per element (normalized
  // integers mapped as glTF says, sparse values applied). `components` lists
  // the element sizes the use `item` allows.
  std::vector<float> read_floats(int accessor_index, const std::string& item,
                                 std::span<const int> components, int& components_out);
  // A SCALAR accessor of unsigned integers; values are not checked against a vertex count.
  std::vector<std::uint32_t> read_indices(int accessor_index, const std::string& item);

 private:
  struct View {
    const std::uint8_t* data = nullptr;  // nullptr: no bufferView, all zeros
    std::size_t stride = 0;
    std::size_t count = 0;
    int component_type = 0;
    int components = 0;
    bool normalized = false;
  };
  View accessor_view(int accessor_index, const std::string& item, std::span<const int> components);
  void charge(std::uint64_t bytes, const std::string& item);
  const std::uint8_t* checked_range(int buffer_view, std::uint64_t offset, std::uint64_t length,
                                    const std::string& item, const std::string& what) const;

  const LoadContext& context_;
  const tinygltf::Model& model_;
  std::uint64_t budget_bytes_ = 0;
};

}  // namespace camanim::gltf
