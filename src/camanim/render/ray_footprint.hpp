// How wide a ray is, for texture filtering: ray differentials (Igehy 1999,
// "Tracing Ray Differentials") from the camera's pixel spacing, transferred to
// the surface a ray hits, and continued after a bounce as a cone of the same
// spread (the ray cones of Akenine-Moller et al., "Texture Level of Detail
// Strategies for Real-Time Ray Tracing", Ray Tracing Gems 2019). Internal to render.
#pragma once

#include <glm/glm.hpp>

#include "camanim/camera/frame_camera.hpp"

namespace camanim::render {

// Derivatives of a ray's origin and unit direction along the footprint's two
// axes (image x and y for camera rays). All zero: a point lookup (level 0).
struct RayFootprint {
  glm::vec3 dorigin_dx{0.0f}, dorigin_dy{0.0f};
  glm::vec3 ddirection_dx{0.0f}, ddirection_dy{0.0f};
  // Camera rays filter anisotropically; rays after a bounce, whose texture detail
  // the path's integral blurs anyway, take one trilinear lookup.
  bool anisotropic = true;
  bool empty() const { return ddirection_dx == glm::vec3(0.0f) && ddirection_dy == glm::vec3(0.0f) &&
                              dorigin_dx == glm::vec3(0.0f) && dorigin_dy == glm::vec3(0.0f); }
};

// The footprint on a surface: how the hit point moves along the two axes.
struct SurfaceFootprint {
  glm::vec3 dp_dx{0.0f}, dp_dy{0.0f};
};

// How much of a pixel one sample's footprint covers: 2 / sqrt(spp) within
// [1/8, 1]. The pixel samples themselves filter the rest, so more samples need
// less prefiltering and stay sharp (pbrt-v4 scales its camera differentials by
// max(1/8, 1 / sqrt(spp))); a whole pixel up to 4 spp, where the checker-floor
// test measured 1.5x less flicker and error than half a pixel (docs/rendering.md).
float footprint_scale(int samples_per_pixel);

// A frame camera's pixel spacing in float, set up once per frame: footprint(d)
// is the camera ray with unit direction d differentiated over one pixel times
// `scale` (pinhole perspective or orthographic; a thin lens counts as its pinhole).
class CameraSpread {
 public:
  CameraSpread(const FrameCamera& camera, float scale);
  RayFootprint footprint(const glm::vec3& direction) const;

 private:
  glm::vec3 dfilm_dx_, dfilm_dy_, forward_;  // film units per pixel, x right and y down the image
  bool orthographic_;
};

// A camera ray's footprint, worked out only when its first hit asks for it (the
// many camera rays that miss a small object never do): from the frame's spread
// and the ray's direction, or given outright (moving cameras, thin lenses).
class CameraFootprint {
 public:
  explicit CameraFootprint(const RayFootprint& given) : given_(given) {}
  CameraFootprint(const CameraSpread& spread, const glm::vec3& direction) : spread_(&spread), direction_(direction) {}
  RayFootprint get() const { return spread_ ? spread_->footprint(direction_) : given_; }

 private:
  RayFootprint given_;
  const CameraSpread* spread_ = nullptr;
  glm::vec3 direction_{0.0f};
};

// CameraSpread(camera, scale).footprint(direction).
RayFootprint camera_footprint(const FrameCamera& camera, const glm::vec3& direction, float scale);

// Transfers the footprint to the plane with normal `normal` that the ray
// (unit `direction`) hits at distance t (Igehy's transfer equation). Grazing
// hits are limited to cos = 1e-3 so that the footprint stays finite.
SurfaceFootprint transfer_footprint(const RayFootprint& footprint, float t, const glm::vec3& direction,
                                    const glm::vec3& normal);

// The footprint of a ray leaving a hit (at distance t along the incoming ray)
// in unit direction `next`: a round cone as wide as the incoming beam there and
// with its spread, so the footprint keeps growing with the path length.
RayFootprint continue_footprint(const RayFootprint& incoming, float t, const glm::vec3& next);

}  // namespace camanim::render
