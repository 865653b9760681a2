// The Embree 3 BVH of a scene behind a small interface: single rays, shadow
// rays and 16-wide packets of coherent camera rays. Built once per run.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include <glm/glm.hpp>

#include "camanim/render/scene_geometry.hpp"

namespace camanim::render {

struct TraceHit {
  float t = 0.0f;
  glm::vec2 barycentric{0.0f};  // (b1, b2): weights of vertices 1 and 2
  HitTarget target;
  std::uint32_t triangle = 0;
  float time = 0.0f;  // the ray's time in [0, 1] over the frame's exposure (animated instances)
};

// Structure-of-arrays rays and hits for one packet.
inline constexpr int kPacketSize = 16;
struct RayPacket {
  std::array<float, kPacketSize> org_x, org_y, org_z, dir_x, dir_y, dir_z, tfar;
  std::array<int, kPacketSize> valid;  // -1 active, 0 inactive (Embree's convention)
  std::array<float, kPacketSize> time{};  // ray time in [0, 1] over the frame's exposure
};
struct HitPacket {
  std::array<float, kPacketSize> t, b1, b2;
  std::array<glm::vec3, kPacketSize> world_normal;  // unnormalised geometric normal, world space
  std::array<int, kPacketSize> instance;  // -1 = miss
  std::array<int, kPacketSize> primitive;
  std::array<std::uint32_t, kPacketSize> triangle;
  std::array<float, kPacketSize> time;

  bool hit(int lane) const { return instance[static_cast<std::size_t>(lane)] >= 0; }
  TraceHit trace_hit(int lane) const {
    const auto k = static_cast<std::size_t>(lane);
    return {t[k], {b1[k], b2[k]}, {instance[k], primitive[k]}, triangle[k], time[k]};
  }
};

struct BuildStats {
  double seconds = 0.0;
  std::size_t triangles = 0;          // stored in BVHs
  std::size_t instanced_triangles = 0;  // as drawn
  std::size_t instanced_meshes = 0;
};

struct MotionUpdateStats {
  double seconds = 0.0;          // setting the instances' time steps and committing the top-level BVH
  double evaluation_seconds = 0.0;  // evaluating the animation and choosing the time steps
  std::size_t instances = 0;     // moved
  std::size_t time_steps = 0;    // over all moved instances
};

class RayTracer {
 public:
  // Builds the BVH; throws InternalError when Embree fails (e.g. out of memory).
  explicit RayTracer(const SceneGeometry& geometry);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // Closest hit in (tnear, tfar); alpha-masked and blended surfaces are filtered.
  // `time` in [0, 1] is the ray's time over the frame's exposure (animated instances).
  bool intersect(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, TraceHit& hit,
                 float time = 0.0f) const;
  // Any hit in (tnear, tfar).
  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, float time = 0.0f) const;

  // Gives each movable instance the time steps of geometry().motion() and
  // commits the top-level BVH (the meshes' BVHs stay). Not while a frame renders.
  MotionUpdateStats update_motion();
  // Closest hits of a packet of coherent rays.
  void intersect_packet(const RayPacket& rays, HitPacket& hits) const;
  // Any hit in (0, tfar) for each active lane of a packet of coherent rays; inactive lanes report false.
  void occluded_packet(const RayPacket& rays, std::array<bool, kPacketSize>& blocked) const;

  const BuildStats& stats() const { return stats_; }
  const SceneGeometry& geometry() const { return *geometry_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const SceneGeometry* geometry_;
  BuildStats stats_;
};

}  // namespace camanim::render
