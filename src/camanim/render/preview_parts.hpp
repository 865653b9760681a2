// What the preview integrator's files share: the raw pixels a 4 x 4 block
// leaves for the filter, and the secondary rays a block queues. Internal to the render module.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/render/pixel_kernel.hpp"
#include "camanim/render/preview_blocks.hpp"

namespace camanim::render {

// What the filter and the final colour need of one pixel.
struct PreviewPixel {
  glm::vec3 fixed{0.0f};  // sum over samples of what is not filtered: sky, emission, punctual light, other groups
  int count = 0;          // camera samples
  int covered = 0;        // samples whose camera ray hit geometry (alpha)
  int members = 0;        // samples in the principal group (0: no group, nothing to filter)
  bool traced = false;    // the principal group traced its occlusion (and filtered light) rays: every other pixel
  bool filter_light = false;  // its sampled light is filtered (rough dielectrics), else it is in `fixed`
  glm::vec3 ambient{0.0f};      // principal group, per sample: sky ambient and reflection before occlusion
  float occlusion = 1.0f;       // principal group: its occlusion ray's visibility
  glm::vec3 reflectance{1.0f};  // principal group: the sampled light is stored divided by it
  glm::vec3 sampled{0.0f};      // principal group, per sample: emitter and weak punctual light / reflectance
  glm::vec3 position{0.0f};     // principal group's first hit and geometric normal: the filter's guide
  glm::vec3 normal{0.0f};
  float tolerance = 0.0f;       // plane distance at which the filter's weight reaches zero
};

// A rectangle of raw preview pixels in frame coordinates (the whole frame, or a
// neighbourhood for render_preview_pixel), whole 4 x 4 blocks clipped to the frame.
struct PreviewImage {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<PreviewPixel> pixels;
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - y0) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x - x0);
  }
  PreviewPixel& at(int x, int y) { return pixels[index(x, y)]; }
  const PreviewPixel& at(int x, int y) const { return pixels[index(x, y)]; }
};

// A secondary ray and where its result goes: unblocked shadow rays add `value`,
// occlusion rays scale it by their free distance.
enum class Target : std::uint8_t { fixed, principal_sampled, principal_occlusion };
struct PendingRay {
  glm::vec3 origin, direction;
  float tfar;
  int lane;
  Target target;
  glm::vec3 value;
  float time = 0.0f;  // the camera sample's ray time (animated instances)
};

// Renders the block whose top-left pixel is (x0, y0) into `image` (pixels outside the frame are skipped).
void shade_preview_block(const PixelKernel& kernel, int x0, int y0, PreviewImage& image, PreviewCounts& counts);

}  // namespace camanim::render
