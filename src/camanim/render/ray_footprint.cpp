#include "camanim/render/ray_footprint.hpp"

#include <algorithm>
#include <cmath>

#include "camanim/render/sampling.hpp"

namespace camanim::render {

float footprint_scale(int samples_per_pixel) {
  return std::clamp(2.0f / std::sqrt(static_cast<float>(std::max(samples_per_pixel, 1))), 0.125f, 1.0f);
}

CameraSpread::CameraSpread(const FrameCamera& camera, float scale)
    : forward_(camera.forward), orthographic_(camera.projection == Projection::orthographic) {
  const double half = orthographic_ ? camera.half_height : camera.tan_half_vfov;
  dfilm_dx_ = glm::vec3(camera.right * (2.0 * half * camera.aspect() / camera.width * scale));
  dfilm_dy_ = glm::vec3(camera.up * (-2.0 * half / camera.height * scale));
}

RayFootprint CameraSpread::footprint(const glm::vec3& direction) const {
  RayFootprint footprint;
  if (orthographic_) {
    footprint.dorigin_dx = dfilm_dx_;
    footprint.dorigin_dy = dfilm_dy_;
    return footprint;
  }
  // d = D / |D| with D = film + forward, so |D| = 1 / (d . forward) and
  // dd = (dD - d (d . dD)) / |D|.
  const float inverse_length = glm::dot(direction, forward_);
  footprint.ddirection_dx = (dfilm_dx_ - direction * glm::dot(direction, dfilm_dx_)) * inverse_length;
  footprint.ddirection_dy = (dfilm_dy_ - direction * glm::dot(direction, dfilm_dy_)) * inverse_length;
  return footprint;
}

RayFootprint camera_footprint(const FrameCamera& camera, const glm::vec3& direction, float scale) {
  return CameraSpread(camera, scale).footprint(direction);
}

SurfaceFootprint transfer_footprint(const RayFootprint& footprint, float t, const glm::vec3& direction,
                                    const glm::vec3& normal) {
  float cosine = glm::dot(direction, normal);
  constexpr float kMinCosine = 1e-3f;
  if (std::abs(cosine) < kMinCosine) cosine = std::copysign(kMinCosine, cosine);
  const auto transfer = [&](const glm::vec3& dorigin, const glm::vec3& ddirection) {
    const glm::vec3 moved = dorigin + t * ddirection;
    return moved - direction * (glm::dot(moved, normal) / cosine);
  };
  return {transfer(footprint.dorigin_dx, footprint.ddirection_dx), transfer(footprint.dorigin_dy, footprint.ddirection_dy)};
}

RayFootprint continue_footprint(const RayFootprint& incoming, float t, const glm::vec3& next) {
  const float width = std::max(glm::length(incoming.dorigin_dx + t * incoming.ddirection_dx),
                               glm::length(incoming.dorigin_dy + t * incoming.ddirection_dy));
  const float spread = std::max(glm::length(incoming.ddirection_dx), glm::length(incoming.ddirection_dy));
  const Frame frame = Frame::from_normal(next);
  RayFootprint cone;
  cone.dorigin_dx = frame.tangent * width;
  cone.dorigin_dy = frame.bitangent * width;
  cone.ddirection_dx = frame.tangent * spread;
  cone.ddirection_dy = frame.bitangent * spread;
  cone.anisotropic = false;
  return cone;
}

}  // namespace camanim::render
