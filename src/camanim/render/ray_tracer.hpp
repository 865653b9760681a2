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
};

// Structure-of-arrays rays and hits for one packet.
inline constexpr int kPacketSize = 16;
struct RayPacket {
  std::array<float, kPacketSize> org_x, org_y, org_z, dir_x, dir_y, dir_z, tfar;
  std::array<int, kPacketSize> valid;  // -1 active, 0 inactive (Embree's convention)
};
struct HitPacket {
  std::array<float, kPacketSize> t, b1, b2;
  std::array<glm::vec3, kPacketSize> world_normal;  // unnormalised geometric normal, world space
  std::array<int, kPacketSize> instance;  // -1 = miss
  std::array<int, kPacketSize> primitive;
  std::array<std::uint32_t, kPacketSize> triangle;

  bool hit(int lane) const { return instance[static_cast<std::size_t>(lane)] >= 0; }
  TraceHit trace_hit(int lane) const {
    const auto k = static_cast<std::size_t>(lane);
    return {t[k], {b1[k], b2[k]}, {instance[k], primitive[k]}, triangle[k]};
  }
};

struct BuildStats {
  double seconds = 0.0;
  std::size_t triangles = 0;          // stored in BVHs
  std::size_t instanced_triangles = 0;  // as drawn
  std::size_t instanced_meshes = 0;
};

class RayTracer {
 public:
  // Builds the BVH; throws InternalError when Embree fails (e.g. out of memory).
  explicit RayTracer(const SceneGeometry& geometry);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // Closest hit in (tnear, tfar); alpha-masked and blended surfaces are filtered.
  bool intersect(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, TraceHit& hit) const;
  // Any hit in (tnear, tfar).
  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar) const;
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
