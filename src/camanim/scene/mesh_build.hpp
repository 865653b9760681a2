// Geometry helpers of the glTF loader that need no tinygltf: decoding accessor
// components, turning strips and fans into triangle lists, computing normals.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace camanim::gltf {

// glTF accessor component types and primitive modes (the spec's WebGL enums).
inline constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123,
                     kUnsignedInt = 5125, kFloat = 5126;
inline constexpr int kModePoints = 0, kModeTriangles = 4, kModeStrip = 5, kModeFan = 6;

// Bytes per component; 0 for a type glTF 2.0 does not allow.
int component_size(int component_type);

// One little-endian component at `p` as float. Normalized integers map as the
// glTF spec says: unsigned c / (2^n - 1), signed max(c / (2^(n-1) - 1), -1).
float component_as_float(const std::uint8_t* p, int component_type, bool normalized);

// One unsigned index component (UNSIGNED_BYTE, _SHORT or _INT) at `p`.
std::uint32_t component_as_index(const std::uint8_t* p, int component_type);

// Triangle list from a primitive's vertex sequence for mode TRIANGLES (a
// trailing partial triangle is dropped), TRIANGLE_STRIP or TRIANGLE_FAN, with
// the winding the glTF spec defines: strip triangle i = {v_i, v_(i+1+i%2),
// v_(i+2-i%2)}, fan triangle i = {v_(i+1), v_(i+2), v_0}.
std::vector<std::uint32_t> triangle_list(const std::vector<std::uint32_t>& sequence, int mode);

// Per-vertex normals, area-weighted: each triangle adds cross(b - a, c - a)
// (twice its area times its unit normal) to its vertices. Vertices on no
// non-degenerate triangle get +Z. `indices` must be in range.
std::vector<glm::vec3> area_weighted_normals(const std::vector<glm::vec3>& positions,
                                             const std::vector<std::uint32_t>& indices);

}  // namespace camanim::gltf
