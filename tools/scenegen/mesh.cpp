#include "mesh.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace scenegen {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;

// Point of the lathe at profile position (radius, height) and angle phi.
// phi = 0 lies on +Z and phi grows toward +X, which together with profiles
// walked "outward on the right" gives counter-clockwise triangles.
glm::vec3 revolve(glm::vec2 radius_height, float phi) {
  return {radius_height.x * std::sin(phi), radius_height.y, radius_height.x * std::cos(phi)};
}

}  // namespace

std::uint32_t MeshData::add_vertex(glm::vec3 position, glm::vec3 normal, glm::vec2 uv) {
  positions.push_back(position);
  normals.push_back(glm::normalize(normal));
  uvs.push_back(uv);
  return static_cast<std::uint32_t>(positions.size() - 1);
}

void MeshData::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const glm::vec3 doubled_area_vector =
      glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
  // Lathe rings of radius 0 (poles) give zero-area triangles; a ray tracer
  // gains nothing from them and some validators complain.
  if (glm::length(doubled_area_vector) < 1e-10f) return;
  indices.insert(indices.end(), {a, b, c});
}

void MeshData::add_quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  add_triangle(a, b, c);
  add_triangle(a, c, d);
}

void MeshData::append(const MeshData& other) {
  const auto offset = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  tangents.insert(tangents.end(), other.tangents.begin(), other.tangents.end());
  for (std::uint32_t index : other.indices) indices.push_back(index + offset);
}

void add_box(MeshData& mesh, glm::vec3 lo, glm::vec3 hi, unsigned skip_faces) {
  struct Face {
    unsigned bit;
    glm::vec3 normal;
    glm::vec3 u_axis;  // along the face, right when seen from outside
    glm::vec3 v_axis;  // along the face, up when seen from outside
  };
  const std::array<Face, 6> faces = {{
      {kNegX, {-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {kPosX, {1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
      {kNegY, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {kPosY, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      {kNegZ, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
      {kPosZ, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
  }};
  const glm::vec3 center = 0.5f * (lo + hi);
  const glm::vec3 half = 0.5f * (hi - lo);
  for (const Face& face : faces) {
    if (skip_faces & face.bit) continue;
    const glm::vec3 face_center = center + face.normal * half;
    const glm::vec3 du = face.u_axis * glm::dot(glm::abs(face.u_axis), half);
    const glm::vec3 dv = face.v_axis * glm::dot(glm::abs(face.v_axis), half);
    std::array<std::uint32_t, 4> corner{};
    const std::array<glm::vec2, 4> signs = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
    for (std::size_t k = 0; k < 4; ++k) {
      const glm::vec3 position = face_center + signs[k].x * du + signs[k].y * dv;
      // UVs in metres along the face's own axes.
      const glm::vec2 uv(glm::dot(position, face.u_axis), -glm::dot(position, face.v_axis));
      corner[k] = mesh.add_vertex(position, face.normal, uv);
    }
    mesh.add_quad(corner[0], corner[1], corner[2], corner[3]);
  }
}

Profile arc_profile(glm::vec2 center, float radius, float from_deg, float to_deg, int steps,
                    bool concave) {
  Profile profile;
  for (int i = 0; i <= steps; ++i) {
    const float angle = glm::radians(from_deg + (to_deg - from_deg) * float(i) / float(steps));
    const glm::vec2 direction(std::cos(angle), std::sin(angle));
    profile.push_back({center + radius * direction, concave ? -direction : direction});
  }
  return profile;
}

Profile line_profile(glm::vec2 a, glm::vec2 b, int steps) {
  const glm::vec2 along = glm::normalize(b - a);
  const glm::vec2 outward(along.y, -along.x);
  Profile profile;
  for (int i = 0; i <= steps; ++i) {
    profile.push_back({a + (b - a) * (float(i) / float(steps)), outward});
  }
  return profile;
}

void add_lathe(MeshData& mesh, const Profile& profile, int segments, glm::vec3 origin) {
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  const auto ring_size = static_cast<std::uint32_t>(segments + 1);
  for (std::size_t j = 0; j < profile.size(); ++j) {
    const float v = float(j) / float(profile.size() - 1);
    for (int s = 0; s <= segments; ++s) {
      const float phi = kTwoPi * float(s) / float(segments);
      // Snap poles onto the axis: cos(90 deg) in float is not 0, and a
      // slightly negative radius would leave inside-out slivers.
      glm::vec2 radius_height = profile[j].point;
      if (radius_height.x < 1e-6f) radius_height.x = 0.0f;
      const glm::vec3 position = origin + revolve(radius_height, phi);
      const glm::vec3 normal = revolve(profile[j].normal, phi);
      mesh.add_vertex(position, normal, {float(s) / float(segments), v});
    }
  }
  for (std::uint32_t j = 0; j + 1 < profile.size(); ++j) {
    for (std::uint32_t s = 0; s < ring_size - 1; ++s) {
      const std::uint32_t lower = first + j * ring_size + s;
      const std::uint32_t upper = lower + ring_size;
      mesh.add_quad(lower, lower + 1, upper + 1, upper);
    }
  }
}

void add_torus(MeshData& mesh, glm::vec3 center, float major, float minor, int segments,
               int tube_segments) {
  // Start the tube at its innermost point so the tube seam is out of sight.
  add_lathe(mesh, arc_profile({major, 0.0f}, minor, -180.0f, 180.0f, tube_segments), segments,
            center);
}

void add_sphere(MeshData& mesh, glm::vec3 center, float radius, int segments, int rings) {
  add_lathe(mesh, arc_profile({0.0f, 0.0f}, radius, -90.0f, 90.0f, rings), segments, center);
}

void add_cylinder(MeshData& mesh, glm::vec3 base_center, float radius, float height,
                  int segments) {
  add_lathe(mesh, line_profile({0.0f, 0.0f}, {radius, 0.0f}), segments, base_center);
  add_lathe(mesh, line_profile({radius, 0.0f}, {radius, height}), segments, base_center);
  add_lathe(mesh, line_profile({radius, height}, {0.0f, height}), segments, base_center);
}

void check_winding(const MeshData& mesh, const char* what) {
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::vec3 face_normal =
        glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    const glm::vec3 vertex_normal = mesh.normals[a] + mesh.normals[b] + mesh.normals[c];
    if (glm::dot(face_normal, vertex_normal) <= 0.0f) {
      throw std::logic_error(std::string(what) + ": triangle " + std::to_string(t / 3) +
                             " is wound against its normals (at " +
                             std::to_string(mesh.positions[a].x) + ", " + std::to_string(mesh.positions[a].y) +
                             ", " + std::to_string(mesh.positions[a].z) + ")");
    }
  }
}

}  // namespace scenegen
