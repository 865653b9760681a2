#include "camanim/denoise/split_frame.hpp"

namespace camanim::denoise {

namespace {

glm::vec3 vec3_at(const std::vector<float>& values, std::size_t p) {
  return {values[3 * p], values[3 * p + 1], values[3 * p + 2]};
}

}  // namespace

// Smoothed over the 3x3 pixels of the same kind: one pixel's two halves give a
// single degree of freedom.
std::vector<float> half_variance(const FeatureFrame& frame, const HalfSignal& signal) {
  const std::size_t pixels = frame.pixels();
  std::vector<float> raw(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    const float d = luminance(signal.a[p]) - luminance(signal.b[p]);
    raw[p] = 0.5f * d * d;
  }
  std::vector<float> smoothed(pixels, 0.0f);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const auto p = static_cast<std::size_t>(y * frame.width + x);
      float sum = 0.0f;
      int count = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = x + dx, qy = y + dy;
          if (qx < 0 || qy < 0 || qx >= frame.width || qy >= frame.height) continue;
          const auto q = static_cast<std::size_t>(qy * frame.width + qx);
          if (frame.surface(q) != frame.surface(p)) continue;
          sum += raw[q];
          ++count;
        }
      smoothed[p] = sum / static_cast<float>(count);
    }
  return smoothed;
}

std::vector<glm::vec3> HalfSignal::mean() const {
  std::vector<glm::vec3> result(a.size());
  for (std::size_t p = 0; p < a.size(); ++p) result[p] = 0.5f * (a[p] + b[p]);
  return result;
}

bool has_split_aovs(const FrameBuffer& buffer) {
  const std::size_t values = static_cast<std::size_t>(buffer.width) * static_cast<std::size_t>(buffer.height) * 3;
  return buffer.diffuse.size() == values && buffer.specular.size() == values && buffer.diffuse_half.size() == values &&
         buffer.specular_half.size() == values;
}

SplitFrame make_split_frame(const FeatureFrame& frame, const FrameBuffer& buffer, float firefly_sigma) {
  const std::size_t pixels = frame.pixels();
  SplitFrame split;
  for (HalfSignal* signal : {&split.diffuse, &split.specular}) {
    signal->a.resize(pixels);
    signal->b.resize(pixels);
  }
  for (std::size_t p = 0; p < pixels; ++p) {
    const float alpha = frame.alpha[p];
    const float unassociate = frame.transparent && alpha > 0.0f && alpha < 1.0f ? 1.0f / alpha : 1.0f;
    const glm::vec3 diffuse_scale = unassociate / frame.factor[p];
    const glm::vec3 diffuse = vec3_at(buffer.diffuse, p), diffuse_half = vec3_at(buffer.diffuse_half, p);
    const glm::vec3 specular = vec3_at(buffer.specular, p), specular_half = vec3_at(buffer.specular_half, p);
    split.diffuse.a[p] = diffuse_half * diffuse_scale;
    split.diffuse.b[p] = glm::max(2.0f * diffuse - diffuse_half, glm::vec3(0.0f)) * diffuse_scale;
    split.specular.a[p] = specular_half * unassociate;
    split.specular.b[p] = glm::max(2.0f * specular - specular_half, glm::vec3(0.0f)) * unassociate;
  }
  for (HalfSignal* signal : {&split.diffuse, &split.specular}) {
    // Clamp each half against its own neighbourhood, then measure the halves' spread.
    clamp_fireflies(frame, signal->a, nullptr, firefly_sigma);
    clamp_fireflies(frame, signal->b, nullptr, firefly_sigma);
    signal->variance = half_variance(frame, *signal);
  }
  return split;
}

FrameBuffer remodulate_split(const FeatureFrame& frame, const std::vector<glm::vec3>& diffuse,
                             const std::vector<glm::vec3>& specular, const FrameBuffer& original) {
  FrameBuffer result = original;
  for (std::size_t p = 0; p < frame.pixels(); ++p) {
    const float alpha = frame.alpha[p];
    const float associate = frame.transparent && alpha > 0.0f && alpha < 1.0f ? alpha : 1.0f;
    const glm::vec3 colour = (diffuse[p] * frame.factor[p] + specular[p]) * associate;
    for (int c = 0; c < 3; ++c) result.rgba[4 * p + static_cast<std::size_t>(c)] = colour[c];
  }
  return result;
}

}  // namespace camanim::denoise
