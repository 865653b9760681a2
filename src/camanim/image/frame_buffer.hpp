// One rendered frame in linear, scene-referred values: what the renderer
// produces and the frame writer, comparisons and sinks consume.
#pragma once

#include <vector>

namespace camanim {

// Row 0 at the top, pixels left to right.
// rgba is associated ("premultiplied") alpha: a pixel half covered by a surface
// of colour c over nothing holds (c/2, 0.5), as a box-filtered renderer with a
// black transparent background produces. EXR stores it as is (EXR's
// convention); PNG and TIFF store unassociated colour (rgb / alpha), as PNG
// requires; JPEG and outputs without alpha show the frame over black.
struct FrameBuffer {
  int width = 0, height = 0;
  std::vector<float> rgba;    // 4 floats per pixel: linear RGB + alpha (coverage)
  std::vector<float> depth;   // optional AOV, 1 float/pixel: camera-ray distance in metres, +inf for misses
  std::vector<float> normal;  // optional AOV, 3 floats/pixel: world-space shading normal
  std::vector<float> albedo;  // optional AOV, 3 floats/pixel: linear base colour
  std::vector<float> samples; // optional AOV, 1 float/pixel: samples taken (adaptive sampling)
  std::vector<float> variance; // optional AOV, 1 float/pixel: variance of the pixel's mean luminance
  // Optional AOVs, 3 floats/pixel each (RadianceResult::specular defines the split):
  // diffuse + specular = rgb's colour (to rounding); the _half ones are the same
  // split of the mean of the pixel's first spp / 2 samples (the other half is
  // 2 x full - half), for denoisers that cross-filter two independent halves.
  std::vector<float> diffuse;
  std::vector<float> specular;
  std::vector<float> diffuse_half;
  std::vector<float> specular_half;
};

}  // namespace camanim
