// Shared by the motion-blur tests: glowing boxes on black, and the width of a
// smear measured from a row of pixels.
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

#include "camanim/image/frame_buffer.hpp"
#include "camanim/render/render_settings.hpp"
#include "camanim/scene/scene.hpp"

namespace camanim::testing {

// An axis-aligned box from `lower` to `upper`, outward normals, flat faces.
inline MeshPrimitive make_box(const glm::vec3& lower, const glm::vec3& upper) {
  MeshPrimitive box;
  const auto face = [&](glm::vec3 normal, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const auto base = static_cast<std::uint32_t>(box.positions.size());
    for (const glm::vec3& p : {a, b, c, d}) {
      box.positions.push_back(p);
      box.normals.push_back(normal);
    }
    box.indices.insert(box.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };
  const glm::vec3 l = lower, u = upper;
  face({0, 0, 1}, {l.x, l.y, u.z}, {u.x, l.y, u.z}, {u.x, u.y, u.z}, {l.x, u.y, u.z});
  face({0, 0, -1}, {u.x, l.y, l.z}, {l.x, l.y, l.z}, {l.x, u.y, l.z}, {u.x, u.y, l.z});
  face({1, 0, 0}, {u.x, l.y, u.z}, {u.x, l.y, l.z}, {u.x, u.y, l.z}, {u.x, u.y, u.z});
  face({-1, 0, 0}, {l.x, l.y, l.z}, {l.x, l.y, u.z}, {l.x, u.y, u.z}, {l.x, u.y, l.z});
  face({0, 1, 0}, {l.x, u.y, u.z}, {u.x, u.y, u.z}, {u.x, u.y, l.z}, {l.x, u.y, l.z});
  face({0, -1, 0}, {l.x, l.y, l.z}, {u.x, l.y, l.z}, {u.x, l.y, u.z}, {l.x, l.y, u.z});
  return box;
}

inline Material glowing() {
  Material material;
  material.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  material.metallic_factor = 0.0f;
  material.emissive_factor = glm::vec3(1.0f);
  return material;
}

// Black surroundings, no sun: only the glowing geometry shows.
inline RenderSettings dark_settings(Integrator integrator, int spp) {
  RenderSettings settings;
  settings.integrator = integrator;
  settings.spp = spp;
  settings.lighting.environment.kind = EnvironmentKind::constant;
  settings.lighting.environment.color = glm::vec3(0.0f);
  settings.lighting.default_sun = false;
  return settings;
}

// The red channel of row y.
inline std::vector<double> row_of(const FrameBuffer& image, int y) {
  std::vector<double> row(static_cast<std::size_t>(image.width));
  for (int x = 0; x < image.width; ++x)
    row[static_cast<std::size_t>(x)] = image.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4];
  return row;
}

struct Smear {
  double width = 0.0;     // pixels: the profile's area over its plateau (a box smear of a thin pole)
  double centroid = 0.0;  // pixels, continuous coordinates
};

// A pole's row profile under a box shutter is its sharp profile spread evenly
// over the smear, so the smear's width is the profile's area over its plateau,
// whatever the pixel filter does at its ends. The plateau is the mean of the
// middle half of the pixels above half the peak.
inline Smear measure_smear(const std::vector<double>& row) {
  const double area = std::accumulate(row.begin(), row.end(), 0.0);
  double moment = 0.0;
  for (std::size_t x = 0; x < row.size(); ++x) moment += (static_cast<double>(x) + 0.5) * row[x];
  const double peak = *std::max_element(row.begin(), row.end());
  std::size_t first = row.size(), last = 0;
  for (std::size_t x = 0; x < row.size(); ++x)
    if (row[x] > 0.5 * peak) {
      first = std::min(first, x);
      last = x;
    }
  const std::size_t quarter = (last - first) / 4;
  double plateau = 0.0;
  for (std::size_t x = first + quarter; x <= last - quarter; ++x) plateau += row[x];
  plateau /= static_cast<double>(last - first - 2 * quarter + 1);
  return {area / plateau, moment / area};
}

}  // namespace camanim::testing
