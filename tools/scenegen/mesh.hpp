// Triangle meshes for the scene generator and the few shapes everything else is
// built from: boxes, surfaces of revolution (lathes) and profile helpers.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace scenegen {

// One glTF primitive's worth of geometry: indexed triangles, counter-clockwise
// seen from outside, with per-vertex normals and UVs (metres unless noted).
struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> tangents;  // empty, or one per vertex (glTF TANGENT)
  std::vector<std::uint32_t> indices;

  std::uint32_t add_vertex(glm::vec3 position, glm::vec3 normal, glm::vec2 uv);
  // Adds triangle (a, b, c) unless it has (almost) no area, e.g. at a lathe pole.
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  // Quad a-b-c-d in counter-clockwise order, split along a-c.
  void add_quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d);
  // Appends another mesh (same material) in place.
  void append(const MeshData& other);

  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Axis-aligned box [lo, hi] with flat-shaded faces. UVs are in metres along
// each face, so tiled textures keep their scale. Faces in `skip_faces` (by
// bit: 1 -x, 2 +x, 4 -y, 8 +y, 16 -z, 32 +z) are left out where they are
// never visible (e.g. a bottom resting on the floor).
enum BoxFace : unsigned { kNegX = 1, kPosX = 2, kNegY = 4, kPosY = 8, kNegZ = 16, kPosZ = 32 };
void add_box(MeshData& mesh, glm::vec3 lo, glm::vec3 hi, unsigned skip_faces = 0);

// A point of a lathe profile in the (radius, height) half-plane with the
// outward unit normal of the surface there, also in (radius, height).
struct ProfilePoint {
  glm::vec2 point;
  glm::vec2 normal;
};
using Profile = std::vector<ProfilePoint>;

// Circular arc around `center` (radius, height) from angle `from_deg` to
// `to_deg` (0 = +radius, 90 = +height), `steps` segments. Normals point away
// from the center; for a concave arc (normals toward the center) pass
// `concave = true`.
Profile arc_profile(glm::vec2 center, float radius, float from_deg, float to_deg, int steps,
                    bool concave = false);
// Straight segment from a to b, `steps` segments. Its outward normal is the
// direction of travel turned clockwise, so walk profiles upward on the
// outside and inward across tops.
Profile line_profile(glm::vec2 a, glm::vec2 b, int steps = 1);

// Surface of revolution about +Y through `origin`. Each profile is one smooth
// run (separate runs give creases). `segments` around the axis; the seam
// vertex is duplicated so that u in [0, 1] wraps cleanly.
void add_lathe(MeshData& mesh, const Profile& profile, int segments,
               glm::vec3 origin = glm::vec3(0.0f));

// Torus around +Y: ring radius `major`, tube radius `minor`.
void add_torus(MeshData& mesh, glm::vec3 center, float major, float minor, int segments,
               int tube_segments);
void add_sphere(MeshData& mesh, glm::vec3 center, float radius, int segments, int rings);
// Closed cylinder around +Y, from base_center up by height.
void add_cylinder(MeshData& mesh, glm::vec3 base_center, float radius, float height,
                  int segments);

// Throws std::logic_error if a triangle faces against its vertex normals,
// which catches winding mistakes in the builders before they reach a file.
void check_winding(const MeshData& mesh, const char* what);

}  // namespace scenegen
