#include "camanim/render/scene_probes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace camanim::render {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// Crossings counted along one inside ray at most (a pathological scene cannot stall lint).
constexpr int kMaxCrossings = 4096;

const std::array<glm::vec3, kInsideRays>& inside_directions() {
  static const std::array<glm::vec3, kInsideRays> directions = [] {
    std::array<glm::vec3, kInsideRays> out{};
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kInsideRays; ++i) {
      const double y = 1.0 - (2.0 * i + 1.0) / kInsideRays;
      const double r = std::sqrt(1.0 - y * y);
      const double phi = 0.5 + golden_angle * i;  // 0.5 rad: off the axes
      out[static_cast<std::size_t>(i)] = glm::vec3(r * std::cos(phi), y, r * std::sin(phi));
    }
    return out;
  }();
  return directions;
}

// The 6 axes and the 8 cube diagonals.
const std::array<glm::vec3, kClearanceRays>& clearance_directions() {
  static const std::array<glm::vec3, kClearanceRays> directions = [] {
    std::array<glm::vec3, kClearanceRays> out{};
    std::size_t n = 0;
    for (int axis = 0; axis < 3; ++axis)
      for (const float sign : {1.0f, -1.0f}) {
        glm::vec3 d(0.0f);
        d[axis] = sign;
        out[n++] = d;
      }
    for (const float x : {1.0f, -1.0f})
      for (const float y : {1.0f, -1.0f})
        for (const float z : {1.0f, -1.0f}) out[n++] = glm::normalize(glm::vec3(x, y, z));
    return out;
  }();
  return directions;
}

// Whether the ray met the hit triangle's back (the side its glTF winding does not call front).
bool hits_back_face(const SceneGeometry& geometry, const TraceHit& hit, const glm::vec3& direction) {
  const InstanceShading& instance = geometry.instances()[static_cast<std::size_t>(hit.target.instance)];
  const MeshPrimitive& primitive = geometry.primitive(hit.target);
  const std::size_t base = static_cast<std::size_t>(hit.triangle) * 3;
  const glm::vec3& p0 = primitive.positions[primitive.indices[base]];
  const glm::vec3& p1 = primitive.positions[primitive.indices[base + 1]];
  const glm::vec3& p2 = primitive.positions[primitive.indices[base + 2]];
  // The inverse transpose keeps the object-space winding's side under mirroring (see surface.cpp).
  const glm::vec3 normal = instance.normal_from_object * glm::cross(p1 - p0, p2 - p0);
  return glm::dot(normal, direction) > 0.0f;
}

// The next ray start past a hit at distance t: past the surface at float precision,
// so a ray through a shared edge counts one crossing, not two.
float past(float t) { return t + std::max(1e-4f, t * 1e-5f); }

}  // namespace

InsideTest inside_closed_geometry(const RayTracer& tracer, const glm::dvec3& point) {
  InsideTest test;
  const glm::vec3 origin(point);
  std::array<int, kInsideRays> voted;
  voted.fill(-1);
  for (std::size_t i = 0; i < inside_directions().size(); ++i) {
    const glm::vec3& direction = inside_directions()[i];
    TraceHit hit;
    ++test.rays;
    if (!tracer.intersect(origin, direction, 0.0f, kInfinity, hit)) continue;
    const int object = hit.target.instance;
    const bool back = hits_back_face(tracer.geometry(), hit, direction);
    int crossings = 1;
    for (int n = 0; n < kMaxCrossings; ++n) {
      ++test.rays;
      if (!tracer.intersect(origin, direction, past(hit.t), kInfinity, hit)) break;
      if (hit.target.instance == object) ++crossings;
    }
    if (back && crossings % 2 == 1) voted[i] = object;
  }
  int best_count = 0;
  for (const int object : voted) {
    if (object < 0) continue;
    ++test.votes;
    const int count = static_cast<int>(std::count(voted.begin(), voted.end(), object));
    if (count > best_count) {
      best_count = count;
      test.instance = object;
    }
  }
  return test;
}

SweepTest sweep_sphere(const RayTracer& tracer, const glm::dvec3& a, const glm::dvec3& b, double radius) {
  SweepTest test;
  auto record = [&](double distance, int instance, bool through, bool swept) {
    if (!test.hit) test.hit = SweepHit{};
    if (through) test.hit->through = true;
    if (swept) test.hit->swept = true;
    if (test.hit->instance < 0 || distance < test.hit->distance) {
      test.hit->distance = distance;
      test.hit->instance = instance;
    }
  };
  enum class Line { radial, offset, centre };
  auto cast = [&](const glm::dvec3& origin, const glm::vec3& direction, double length, Line line) {
    TraceHit hit;
    ++test.rays;
    if (tracer.intersect(glm::vec3(origin), direction, 0.0f, static_cast<float>(length), hit))
      record(line == Line::radial ? 0.0 : hit.t, hit.target.instance, line == Line::centre, line != Line::radial);
  };
  if (radius > 0.0)
    for (const glm::vec3& direction : clearance_directions()) cast(a, direction, radius, Line::radial);
  const glm::dvec3 delta = b - a;
  const double length = glm::length(delta);
  if (!(length > 1e-9)) return test;
  const glm::dvec3 direction = delta / length;
  cast(a, glm::vec3(direction), length, Line::centre);
  if (radius > 0.0) {
    // An orthonormal frame round the segment.
    const glm::dvec3 helper = std::abs(direction.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(direction, helper));
    const glm::dvec3 v = glm::cross(direction, u);
    for (int k = 0; k < kSweepOffsetRays; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kSweepOffsetRays;
      cast(a + radius * (std::cos(angle) * u + std::sin(angle) * v), glm::vec3(direction), length, Line::offset);
    }
  }
  return test;
}

ViewProbe probe_view(const RayTracer& tracer, const FrameCamera& camera, int columns) {
  ViewProbe probe;
  columns = std::max(columns, 1);
  const int rows = std::max(3, static_cast<int>(std::lround(columns / camera.aspect())));
  int hits = 0;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const glm::dvec2 pixel((column + 0.5) * camera.width / columns, (row + 0.5) * camera.height / rows);
      const Ray ray = generate_ray(camera, pixel);
      TraceHit hit;
      ++probe.rays;
      if (!tracer.intersect(glm::vec3(ray.origin), glm::vec3(ray.direction), 0.0f, kInfinity, hit)) continue;
      ++hits;
      if (!probe.nearest || hit.t < *probe.nearest) {
        probe.nearest = hit.t;
        probe.nearest_instance = hit.target.instance;
      }
    }
  }
  probe.coverage = static_cast<double>(hits) / (rows * columns);
  return probe;
}

}  // namespace camanim::render
