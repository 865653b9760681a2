// Ray queries that ask where a camera stands in a scene rather than what it
// sees: inside closed geometry, a swept sphere along a move, the clearance
// round a point, and how much of a view holds geometry. Used by scene-aware lint.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/render/ray_tracer.hpp"

namespace camanim::render {

// Inside test: kInsideRays fixed directions (a Fibonacci sphere turned off the
// axes, so no ray runs along the faces or the diagonal of an axis-aligned box).
// A ray votes "inside" when the first object it meets (a drawn mesh instance)
// is met from its back side and the ray crosses that object's surface an odd
// number of times: both hold for a point in a closed, consistently wound mesh,
// and only the first object's crossings count, so open meshes elsewhere in the
// scene (a ground plane, a wall panel) cannot flip the parity. A point is
// inside when at least kInsideVotes rays agree: one ray slipping through a
// crack or a hole in an open mesh does not decide either way.
inline constexpr int kInsideRays = 8;
inline constexpr int kInsideVotes = 7;

struct InsideTest {
  int votes = 0;      // rays voting inside, of kInsideRays
  int instance = -1;  // the object most of them voted for (-1 when none)
  bool inside() const { return votes >= kInsideVotes; }
  std::uint64_t rays = 0;  // rays traced (each crossing restarts the ray)
};

InsideTest inside_closed_geometry(const RayTracer& tracer, const glm::dvec3& point);

// The swept sphere of radius `radius` along the segment a-b, sampled by rays:
// the centre line (exact: anything the centre passes through is found) and, for
// radius > 0, kSweepOffsetRays lines on the surface of the swept cylinder, plus
// kClearanceRays radial rays of length `radius` round a (the sphere itself; the
// caller probes b as the next segment's a). Geometry entering the sphere only
// between those lines, i.e. thinner than 2 radius sin(pi / kSweepOffsetRays)
// = 0.77 radius across, can be missed.
inline constexpr int kSweepOffsetRays = 8;
inline constexpr int kClearanceRays = 14;

struct SweepHit {
  bool through = false;  // the centre line crosses geometry
  bool swept = false;    // a line along the move (centre or offset) hits, not only the sphere round a
  double distance = 0.0;  // from a, along a-b, of the first hit of any ray
  int instance = -1;      // what was hit
};

struct SweepTest {
  std::optional<SweepHit> hit;
  std::uint64_t rays = 0;
};

SweepTest sweep_sphere(const RayTracer& tracer, const glm::dvec3& a, const glm::dvec3& b, double radius);

// A small deterministic grid of camera rays through a view (one per cell
// centre, `columns` across and as many rows as the aspect gives, at least 3):
// the fraction that hits geometry and the nearest hit.
struct ViewProbe {
  double coverage = 0.0;  // in [0, 1]
  std::optional<double> nearest;  // distance from the camera of the nearest hit, world units
  int nearest_instance = -1;
  std::uint64_t rays = 0;
};

ViewProbe probe_view(const RayTracer& tracer, const FrameCamera& camera, int columns);

}  // namespace camanim::render
