// One rendered frame as the denoiser sees it: colour demodulated by the first-hit
// albedo, its variance, the guide features and the exact camera of the frame.
#pragma once

#include <algorithm>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/image/frame_buffer.hpp"
#include "camanim/image/frame_output.hpp"

namespace camanim::denoise {

// Albedo below this is raised to it before dividing, so black surfaces do not
// turn their noise into huge irradiance values (the remodulation undoes it).
inline constexpr float kMinAlbedo = 0.02f;

// Row 0 at the top, like FrameBuffer. Pixels whose camera ray missed (depth
// +inf) keep their colour undivided (demodulation factor 1).
struct FeatureFrame {
  int width = 0, height = 0;
  std::vector<glm::vec3> irradiance;  // unassociated colour / demodulation factor
  std::vector<float> variance;        // of the irradiance's luminance, per pixel
  std::vector<float> alpha;           // coverage
  bool transparent = false;           // colour was associated with alpha
  std::vector<float> depth;           // camera-ray distance, metres; +inf = miss
  std::vector<glm::vec3> normal;      // world-space shading normal (unit or 0)
  std::vector<glm::vec3> albedo;      // first-hit base colour
  std::vector<glm::vec3> factor;      // demodulation factor per pixel
  FrameCamera camera;                 // pinhole camera of the stored pose

  std::size_t pixels() const { return irradiance.size(); }
  bool surface(std::size_t p) const { return depth[p] < 1e30f; }
};

// The denoiser's view of `buffer`, which must hold depth, normal and albedo (the
// variance AOV is optional: without it the variance is estimated from each
// pixel's 3x3 neighbourhood). `camera` is the frame's camera (resolution of the
// buffer). `transparent`: the background is transparent, so colour is associated
// with alpha and is unassociated before filtering; otherwise alpha is left alone
// (colour at edges already mixes in the background). Throws InputError naming
// `source` and the missing AOV.
FeatureFrame make_feature_frame(const FrameBuffer& buffer, const FrameCamera& camera, bool transparent,
                                const std::string& source);

// Luminance mean and variance (E[l^2] - mean^2, at least 0) of `values` over
// the surface pixels of (x, y)'s 3x3 neighbourhood, the centre itself only when
// include_centre; count is how many pixels took part (mean and variance are 0 if none).
struct LuminanceMoments {
  float mean = 0.0f;
  float variance = 0.0f;
  int count = 0;
};
LuminanceMoments neighbourhood_luminance(const FeatureFrame& frame, const std::vector<glm::vec3>& values, int x, int y,
                                         bool include_centre);

// Fireflies: a surface pixel whose luminance is above mean + k * deviation of
// its (up to) eight neighbours' luminance is scaled down to that bound, and its
// variance with it. A single-pixel spike is far likelier a rare path than
// detail, and left alone it survives any edge-stopping filter, since no
// neighbour resembles it. k <= 0 leaves the frame alone. Returns the pixels clamped.
std::size_t clamp_fireflies(FeatureFrame& frame, float k);
// The same on any per-pixel `values` over `frame`'s surfaces; their `variance`
// is scaled with them unless it is null (a caller that measures it afresh).
std::size_t clamp_fireflies(const FeatureFrame& frame, std::vector<glm::vec3>& values, std::vector<float>* variance, float k);

// Remodulates `irradiance` (one value per pixel of `frame`) into a FrameBuffer with
// associated alpha; the AOVs of `original` are carried over unchanged.
FrameBuffer remodulate(const FeatureFrame& frame, const std::vector<glm::vec3>& irradiance, const FrameBuffer& original);

// The pinhole camera of a stored pose (docs/output.md metadata), `width` x `height`.
FrameCamera camera_from_metadata(const FrameMetadata& metadata, int width, int height);

// A frame file written by `camanim render` as EXR with the denoise AOVs, and its
// header. Throws InputError naming the file: unreadable, a channel missing, no pose.
struct StoredFrame {
  FrameBuffer buffer;
  FrameMetadata metadata;
  bool transparent = false;  // the file has an alpha channel (render --aov alpha)
};
StoredFrame read_stored_frame(const std::filesystem::path& file);

float luminance(const glm::vec3& c);

// How far apart two demodulation factors are: max over channels of |a - b| / max(a, b).
// Relative, because light that does not scale with albedo (specular, ambient
// occlusion) moved between pixels is scaled by the ratio of their factors.
inline float factor_difference(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = glm::abs(a - b) / glm::max(glm::max(a, b), glm::vec3(1e-6f));
  return std::max(d.x, std::max(d.y, d.z));
}

}  // namespace camanim::denoise
