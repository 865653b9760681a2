#include "camanim/scene/mesh_build.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace camanim::gltf {

int component_size(int component_type) {
  switch (component_type) {
    case kByte:
    case kUnsignedByte: return 1;
    case kShort:
    case kUnsignedShort: return 2;
    case kUnsignedInt:
    case kFloat: return 4;
    default: return 0;
  }
}

float component_as_float(const std::uint8_t* p, int component_type, bool normalized) {
  switch (component_type) {
    case kFloat: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case kUnsignedByte: return normalized ? float(p[0]) / 255.0f : float(p[0]);
    case kByte: {
      const auto v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case kUnsignedShort: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case kShort: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case kUnsignedInt: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? float(double(v) / 4294967295.0) : float(v);
    }
    default: return 0.0f;
  }
}

std::uint32_t component_as_index(const std::uint8_t* p, int component_type) {
  switch (component_type) {
    case kUnsignedByte: return p[0];
    case kUnsignedShort: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

std::vector<glm::vec3> area_weighted_normals(const std::vector<glm::vec3>& positions,
                                             const std::vector<std::uint32_t>& indices) {
  std::vector<glm::dvec3> sums(positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a(positions[indices[t]]), b(positions[indices[t + 1]]), c(positions[indices[t + 2]]);
    const glm::dvec3 weighted = glm::cross(b - a, c - a);
    for (std::size_t k = 0; k < 3; ++k) sums[indices[t + k]] += weighted;
  }
  std::vector<glm::vec3> normals(positions.size());
  for (std::size_t i = 0; i < sums.size(); ++i) {
    const double length = glm::length(sums[i]);
    normals[i] = length > 0.0 && std::isfinite(length) ? glm::vec3(sums[i] / length) : glm::vec3(0, 0, 1);
  }
  return normals;
}

std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& sequence, int mode) {
  std::vector<std::uint32_t> out;
  const std::size_t n = sequence.size();
  if (mode == kModeTriangles) {
    out.assign(sequence.begin(), sequence.begin() + std::ptrdiff_t(n - n % 3));
  } else if (n >= 3) {
    out.reserve((n - 2) * 3);
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (mode == kModeStrip) {
        out.push_back(sequence[i]);
        out.push_back(sequence[i + 1 + i % 2]);
        out.push_back(sequence[i + 2 - i % 2]);
      } else {
        out.push_back(sequence[i + 1]);
        out.push_back(sequence[i + 2]);
        out.push_back(sequence[0]);
      }
    }
  }
  return out;
}

}  // namespace camanim::gltf
