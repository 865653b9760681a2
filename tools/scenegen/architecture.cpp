#include "architecture.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace scenegen {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// Planar quad given counter-clockwise (seen from where `normal` points), with
// UVs in metres along its first edge and the in-plane perpendicular.
void add_planar_quad(MeshData& mesh, const std::array<glm::vec3, 4>& corners, glm::vec3 normal) {
  const glm::vec3 u_axis = glm::normalize(corners[1] - corners[0]);
  const glm::vec3 v_axis = glm::cross(normal, u_axis);
  std::array<std::uint32_t, 4> index{};
  for (std::size_t k = 0; k < 4; ++k) {
    const glm::vec2 uv(glm::dot(corners[k], u_axis), -glm::dot(corners[k], v_axis));
    index[k] = mesh.add_vertex(corners[k], normal, uv);
  }
  mesh.add_quad(index[0], index[1], index[2], index[3]);
}

// Profile of a smooth surface of revolution given as radius(height), walked
// upward; normals come from the slope, so the function must be smooth.
Profile curve_profile(const std::function<float(float)>& radius_at_height, float y0, float y1,
                      int steps) {
  constexpr float kStep = 1e-3f;
  Profile profile;
  for (int i = 0; i <= steps; ++i) {
    const float y = y0 + (y1 - y0) * float(i) / float(steps);
    const float slope =
        (radius_at_height(y + kStep) - radius_at_height(y - kStep)) / (2.0f * kStep);
    profile.push_back({{radius_at_height(y), y}, glm::normalize(glm::vec2(1.0f, -slope))});
  }
  return profile;
}

Profile scaled(Profile profile, float scale) {
  for (ProfilePoint& point : profile) point.point *= scale;
  return profile;
}

// --- column ------------------------------------------------------------------

// Radial depth of the flutes at angle phi: a flat fillet between concave
// parabolic channels, as on an Ionic shaft (Doric arrises would be sharp).
float flute_depth_at(const ColumnShape& shape, float phi) {
  constexpr float kFillet = 0.1f;  // of each flute's angular width, at each side
  const float flute_angle = 2.0f * kPi / float(shape.flutes);
  float along = phi / flute_angle;
  along -= std::floor(along);
  if (along <= kFillet || along >= 1.0f - kFillet) return 0.0f;
  const float q = (along - kFillet) / (1.0f - 2.0f * kFillet);
  return shape.flute_depth * 4.0f * q * (1.0f - q);
}

// The fluted shaft from y0 to y1. Entasis: the taper grows toward the top,
// which reads as the slight swelling of a classical shaft.
void add_fluted_shaft(MeshData& mesh, const ColumnShape& shape, float y0, float y1) {
  const auto radius_at_height = [&](float y) {
    const float s = std::clamp((y - y0) / (y1 - y0), 0.0f, 1.0f);
    return shape.shaft_bottom_radius -
           (shape.shaft_bottom_radius - shape.shaft_top_radius) * std::pow(s, 1.6f);
  };
  const auto radius_at = [&](float phi, float y) {
    return radius_at_height(y) - flute_depth_at(shape, phi);
  };
  // Samples within one flute: denser in the channel than on the fillet.
  constexpr std::array<float, 8> kFluteSamples = {0.0f, 0.1f,  0.25f, 0.4f,
                                                  0.5f, 0.6f, 0.75f, 0.9f};
  const int around = shape.flutes * int(kFluteSamples.size());
  const float flute_angle = 2.0f * kPi / float(shape.flutes);
  constexpr float kStep = 1e-3f;

  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (int ring = 0; ring <= shape.shaft_rings; ++ring) {
    const float y = y0 + (y1 - y0) * float(ring) / float(shape.shaft_rings);
    for (int k = 0; k <= around; ++k) {
      const int flute = k / int(kFluteSamples.size());
      const float within = k == around ? 0.0f : kFluteSamples[std::size_t(k) % kFluteSamples.size()];
      const float phi = flute_angle * (float(flute) + within);
      const float radius = radius_at(phi, y);
      const glm::vec3 radial(std::sin(phi), 0.0f, std::cos(phi));
      const glm::vec3 tangential(std::cos(phi), 0.0f, -std::sin(phi));
      const float dr_dphi = (radius_at(phi + kStep, y) - radius_at(phi - kStep, y)) / (2 * kStep);
      const float dr_dy = (radius_at_height(y + kStep) - radius_at_height(y - kStep)) / (2 * kStep);
      const glm::vec3 along_phi = dr_dphi * radial + radius * tangential;
      const glm::vec3 along_y = dr_dy * radial + glm::vec3(0.0f, 1.0f, 0.0f);
      mesh.add_vertex(radius * radial + glm::vec3(0.0f, y, 0.0f), glm::cross(along_phi, along_y),
                      {float(k) / float(around), y - y0});
    }
  }
  const auto ring_size = static_cast<std::uint32_t>(around + 1);
  for (std::uint32_t ring = 0; ring < std::uint32_t(shape.shaft_rings); ++ring) {
    for (std::uint32_t k = 0; k < ring_size - 1; ++k) {
      const std::uint32_t lower = first + ring * ring_size + k;
      mesh.add_quad(lower, lower + 1, lower + ring_size + 1, lower + ring_size);
    }
  }
}

// --- arched wall ---------------------------------------------------------------

// One sample of the opening's outline, paired with the point of the wall's
// outer rectangle it is joined to, so each face is a strip of quads.
struct OutlineSample {
  glm::vec2 inner;
  glm::vec2 outer;
  glm::vec2 normal;  // of the opening's surface (the intrados), into the opening
};

// Outline walked counter-clockwise (seen from +Z): right jamb up, over the
// semicircle, left jamb down. Arc points join the rectangle along rays from
// the arc's centre; the rectangle's top corners get samples of their own.
std::vector<OutlineSample> opening_outline(const ArchedWallShape& shape) {
  const float r = shape.opening_radius;
  const float w = shape.half_width;
  const float jamb_height = shape.spring - shape.bottom;
  const int jamb_steps = jamb_height > 0.0f ? std::max(1, int(std::ceil(jamb_height / 0.5f))) : 0;
  std::vector<OutlineSample> outline;
  for (int i = 0; i < jamb_steps; ++i) {
    const float y = shape.bottom + jamb_height * float(i) / float(jamb_steps);
    outline.push_back({{r, y}, {w, y}, {-1.0f, 0.0f}});
  }

  std::vector<float> angles;
  for (int k = 0; k <= shape.arc_segments; ++k) angles.push_back(kPi * float(k) / float(shape.arc_segments));
  const float corner_angle = std::atan2(shape.top - shape.spring, w);
  angles.push_back(corner_angle);
  angles.push_back(kPi - corner_angle);
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end(),
                           [](float a, float b) { return std::abs(a - b) < 1e-4f; }),
               angles.end());
  const glm::vec2 center(0.0f, shape.spring);
  for (float angle : angles) {
    const glm::vec2 direction(std::cos(angle), std::sin(angle));
    const float to_side = std::abs(direction.x) > 1e-6f ? w / std::abs(direction.x) : 1e9f;
    const float to_top = direction.y > 1e-6f ? (shape.top - shape.spring) / direction.y : 1e9f;
    outline.push_back({center + r * direction, center + std::min(to_side, to_top) * direction,
                       -direction});
  }

  for (int i = 1; i <= jamb_steps; ++i) {
    const float y = shape.spring - jamb_height * float(i) / float(jamb_steps);
    outline.push_back({{-r, y}, {-w, y}, {1.0f, 0.0f}});
  }
  return outline;
}

void add_wall_faces(MeshData& mesh, const std::vector<OutlineSample>& outline, float half_depth) {
  for (float side : {1.0f, -1.0f}) {
    const glm::vec3 normal(0.0f, 0.0f, side);
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (const OutlineSample& sample : outline) {
      mesh.add_vertex({sample.inner, side * half_depth}, normal, {sample.inner.x, -sample.inner.y});
      mesh.add_vertex({sample.outer, side * half_depth}, normal, {sample.outer.x, -sample.outer.y});
    }
    for (std::uint32_t i = 0; i + 1 < outline.size(); ++i) {
      const std::uint32_t inner = first + 2 * i, outer = inner + 1;
      const std::uint32_t next_inner = inner + 2, next_outer = inner + 3;
      // The outline runs counter-clockwise seen from +Z; the back face reverses.
      if (side > 0) {
        mesh.add_quad(inner, outer, next_outer, next_inner);
      } else {
        mesh.add_quad(inner, next_inner, next_outer, outer);
      }
    }
  }
}

void add_intrados(MeshData& mesh, const std::vector<OutlineSample>& outline, float half_depth) {
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  float along = 0.0f;  // arc length, so the stone's UVs do not stretch
  for (std::size_t i = 0; i < outline.size(); ++i) {
    if (i > 0) along += glm::length(outline[i].inner - outline[i - 1].inner);
    const glm::vec3 normal(outline[i].normal, 0.0f);
    mesh.add_vertex({outline[i].inner, half_depth}, normal, {along, 0.0f});
    mesh.add_vertex({outline[i].inner, -half_depth}, normal, {along, 2.0f * half_depth});
  }
  for (std::uint32_t i = 0; i + 1 < outline.size(); ++i) {
    const std::uint32_t front = first + 2 * i, back = front + 1;
    mesh.add_quad(front, front + 2, back + 2, back);
  }
}

}  // namespace

MeshData build_column(const ColumnShape& shape) {
  MeshData mesh;
  const float p = shape.plinth_half_width;
  add_box(mesh, {-p, 0.0f, -p}, {p, shape.plinth_height, p}, kNegY);

  // Attic base: a fat torus on the plinth and a slimmer one above it.
  const float lower_minor = 0.09f, upper_minor = 0.06f;
  const float lower_y = shape.plinth_height + lower_minor;
  const float upper_y = lower_y + lower_minor + upper_minor;
  add_torus(mesh, {0.0f, lower_y, 0.0f}, p - lower_minor - 0.01f, lower_minor, shape.segments, 16);
  add_torus(mesh, {0.0f, upper_y, 0.0f}, shape.shaft_bottom_radius + 0.02f, upper_minor,
            shape.segments, 12);

  // Capital: abacus on top, a quarter-round echinus under it, a necking
  // ring under that. The shaft's ends hide inside the rings.
  const float abacus_bottom = shape.height - shape.abacus_height;
  const float echinus_radius = shape.abacus_half_width - 0.04f - shape.shaft_top_radius;
  const float necking_minor = 0.035f;
  const float necking_y = abacus_bottom - echinus_radius - necking_minor;
  add_fluted_shaft(mesh, shape, upper_y, necking_y);
  add_torus(mesh, {0.0f, necking_y, 0.0f}, shape.shaft_top_radius + 0.005f, necking_minor,
            shape.segments, 10);
  add_lathe(mesh,
            arc_profile({shape.shaft_top_radius, abacus_bottom}, echinus_radius, -90.0f, 0.0f, 8),
            shape.segments);
  const float a = shape.abacus_half_width;
  add_box(mesh, {-a, abacus_bottom, -a}, {a, shape.height, a});
  return mesh;
}

MeshData build_arched_wall(const ArchedWallShape& shape) {
  MeshData mesh;
  const std::vector<OutlineSample> outline = opening_outline(shape);
  add_wall_faces(mesh, outline, shape.half_depth);
  add_intrados(mesh, outline, shape.half_depth);

  const float w = shape.half_width, d = shape.half_depth, r = shape.opening_radius;
  const float y0 = shape.bottom, y1 = shape.top;
  // Ends of the slab (the top is under the cornice).
  add_planar_quad(mesh, {{{w, y0, d}, {w, y0, -d}, {w, y1, -d}, {w, y1, d}}}, {1, 0, 0});
  add_planar_quad(mesh, {{{-w, y0, -d}, {-w, y0, d}, {-w, y1, d}, {-w, y1, -d}}}, {-1, 0, 0});
  // Undersides of the two piers, seen from below when they stand on columns.
  add_planar_quad(mesh, {{{r, y0, d}, {r, y0, -d}, {w, y0, -d}, {w, y0, d}}}, {0, -1, 0});
  add_planar_quad(mesh, {{{-w, y0, d}, {-w, y0, -d}, {-r, y0, -d}, {-r, y0, d}}}, {0, -1, 0});

  const float end_overhang = shape.cornice_caps_ends ? shape.cornice_overhang : 0.0f;
  const float depth_overhang = d + shape.cornice_overhang;
  add_box(mesh, {-w - end_overhang, y1, -depth_overhang},
          {w + end_overhang, y1 + shape.cornice_height, depth_overhang}, kNegY);
  // The keystone hangs a little below the crown: lanterns are hung from it.
  const float crown = crown_height(shape);
  add_box(mesh, {-0.12f, crown - 0.10f, -d - 0.03f}, {0.12f, std::min(crown + 0.35f, y1), d + 0.03f});
  return mesh;
}

MeshData build_stairs(const StairShape& shape) {
  MeshData mesh;
  const float back = -float(shape.steps) * shape.tread;
  for (int step = 0; step < shape.steps; ++step) {
    // Each slab runs back to the dais, so every riser and the stepped sides
    // are solid; hidden bottoms and backs are left out.
    const float front = -float(step) * shape.tread;
    add_box(mesh, {-shape.half_width, float(step) * shape.rise, back},
            {shape.half_width, float(step + 1) * shape.rise, front}, kNegY | kNegZ);
  }
  return mesh;
}

MeshData build_floor(float half_x, float half_z, float texture_period) {
  MeshData mesh;
  const std::array<glm::vec3, 4> corners = {{{-half_x, 0.0f, half_z},
                                             {half_x, 0.0f, half_z},
                                             {half_x, 0.0f, -half_z},
                                             {-half_x, 0.0f, -half_z}}};
  for (const glm::vec3& corner : corners) {
    // u follows +X and v follows +Z, both from the floor's corner so that
    // texel rows line up with whole metres (the tiles are 1 m).
    mesh.add_vertex(corner, {0, 1, 0},
                    {(corner.x + half_x) / texture_period, (corner.z + half_z) / texture_period});
    // Bitangent = cross(N, T) * w = -Z: "up" in the image (decreasing v).
    mesh.tangents.push_back({1.0f, 0.0f, 0.0f, 1.0f});
  }
  mesh.add_quad(0, 1, 2, 3);
  return mesh;
}

MeshData build_pedestal() {
  MeshData mesh;
  constexpr int kSegments = 64;
  const float top = pedestal_height;
  add_lathe(mesh, line_profile({0.34f, 0.0f}, {0.34f, 0.10f}), kSegments);
  add_lathe(mesh, line_profile({0.34f, 0.10f}, {0.26f, 0.10f}), kSegments);
  add_lathe(mesh, arc_profile({0.26f, 0.14f}, 0.04f, -90.0f, 90.0f, 8), kSegments);
  add_lathe(mesh, line_profile({0.26f, 0.18f}, {0.22f, 0.18f}), kSegments);
  add_lathe(mesh, line_profile({0.22f, 0.18f}, {0.22f, top - 0.10f}), kSegments);
  add_lathe(mesh, line_profile({0.22f, top - 0.10f}, {0.30f, top - 0.10f}), kSegments);
  add_lathe(mesh, line_profile({0.30f, top - 0.10f}, {0.30f, top}), kSegments);
  add_lathe(mesh, line_profile({0.30f, top}, {0.0f, top}), kSegments);
  return mesh;
}

MeshData build_urn(float height) {
  // Designed 1.32 units tall, then scaled: foot, stem, bulb, neck, lip, and
  // the inside of the mouth so that looking in does not see through.
  const float scale = height / 1.32f;
  constexpr int kSegments = 96;
  const auto bulb_radius = [](float y) {
    const float s = std::clamp((y - 0.2f) / 1.0f, 0.0f, 1.0f);
    const float bulge = std::pow(std::max(0.0f, std::sin(kPi * s)), 1.3f) * (1.0f - 0.3f * s);
    return 0.10f + 0.03f * s + 0.34f * bulge;
  };
  MeshData mesh;
  add_lathe(mesh, scaled(line_profile({0.20f, 0.0f}, {0.20f, 0.05f}), scale), kSegments);
  add_lathe(mesh, scaled(line_profile({0.20f, 0.05f}, {0.09f, 0.05f}), scale), kSegments);
  add_lathe(mesh, scaled(line_profile({0.09f, 0.05f}, {0.10f, 0.20f}, 2), scale), kSegments);
  add_lathe(mesh, scaled(curve_profile(bulb_radius, 0.2f, 1.2f, 40), scale), kSegments);
  add_lathe(mesh, scaled(line_profile({0.13f, 1.20f}, {0.20f, 1.28f}), scale), kSegments);
  add_lathe(mesh, scaled(line_profile({0.20f, 1.28f}, {0.20f, 1.32f}), scale), kSegments);
  add_lathe(mesh, scaled(line_profile({0.20f, 1.32f}, {0.15f, 1.32f}), scale), kSegments);
  add_lathe(mesh, scaled(line_profile({0.15f, 1.32f}, {0.11f, 1.20f}), scale), kSegments);
  add_lathe(mesh, scaled(line_profile({0.11f, 1.20f}, {0.0f, 1.20f}), scale), kSegments);
  return mesh;
}

LanternParts build_lantern() {
  constexpr int kSegments = 32;
  LanternParts lantern;
  MeshData& frame = lantern.frame;
  add_lathe(frame, line_profile({0.012f, -0.50f}, {0.012f, 0.0f}), 12);        // rod
  add_lathe(frame, line_profile({0.16f, -0.62f}, {0.03f, -0.50f}), kSegments);  // cap, top
  add_lathe(frame, line_profile({0.0f, -0.62f}, {0.16f, -0.62f}), kSegments);   // cap, under
  add_torus(frame, {0.0f, lantern_glass_center, 0.0f}, 0.13f, 0.012f, kSegments, 8);
  add_sphere(frame, {0.0f, lantern_bottom + 0.03f, 0.0f}, 0.03f, 16, 8);         // finial
  add_sphere(lantern.glass, {0.0f, lantern_glass_center, 0.0f}, 0.13f, kSegments, 16);
  return lantern;
}

BrazierParts build_brazier() {
  constexpr int kSegments = 48;
  BrazierParts brazier;
  MeshData& bowl = brazier.bowl;
  add_cylinder(bowl, {0.0f, 0.0f, 0.0f}, 0.25f, 0.05f, kSegments);
  add_lathe(bowl, line_profile({0.045f, 0.05f}, {0.045f, 0.85f}), 16);
  const glm::vec2 bowl_center(0.0f, 1.2f);
  add_lathe(bowl, arc_profile(bowl_center, 0.35f, -90.0f, 0.0f, 12), kSegments);
  add_lathe(bowl, line_profile({0.35f, 1.2f}, {0.31f, 1.2f}), kSegments);
  add_lathe(bowl, arc_profile(bowl_center, 0.31f, 0.0f, -90.0f, 12, true), kSegments);

  // A teardrop whose widest point sits low in the bowl.
  const float flame_bottom = 1.0f;
  const auto flame_radius = [&](float y) {
    const float s = std::clamp((y - flame_bottom) / (brazier_flame_top - flame_bottom), 0.0f, 1.0f);
    return 0.55f * std::sqrt(s) * std::pow(1.0f - s, 1.5f);
  };
  add_lathe(brazier.flame, curve_profile(flame_radius, flame_bottom, brazier_flame_top, 16), 24);
  return brazier;
}

}  // namespace scenegen
