// Which pixels' camera rays can hit anything at all: every drawn triangle
// projected through a still pinhole camera onto the film, widened by the pixel
// filter's reach and a margin for rounding. A pixel outside every such rectangle
// sends all its camera rays to the sky, so the path integrator resolves them as
// misses without tracing them (the same pixels: a miss's value never depends on
// how it was found). Internal to the render module.
#pragma once

#include <cstdint>
#include <vector>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/render/scene_geometry.hpp"

namespace camanim::render {

class CameraCoverage {
 public:
  // Every pixel may hit.
  CameraCoverage() = default;
  // Camera samples of pixel (x, y) land within `filter_radius` pixels of its
  // centre. `camera` must be a perspective pinhole and no instance may move
  // (callers keep the empty coverage otherwise). When a triangle reaches behind
  // the camera plane, any pixel may see it and every pixel may hit.
  CameraCoverage(const SceneGeometry& geometry, const FrameCamera& camera, double filter_radius);

  bool may_hit(int x, int y) const {
    return may_hit_.empty() ||
           may_hit_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] != 0;
  }
  // Pixels no camera ray of which can hit geometry (0 for the empty coverage).
  std::size_t sky_pixels() const;

 private:
  int width_ = 0;
  std::vector<std::uint8_t> may_hit_;  // row-major; empty: every pixel may hit
};

}  // namespace camanim::render
