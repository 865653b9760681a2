#include "camanim/denoise/feature_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "camanim/anim/camera_track.hpp"
#include "camanim/base/errors.hpp"
#include "camanim/image/linear_image.hpp"

namespace camanim::denoise {

namespace fs = std::filesystem;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

glm::vec3 vec3_at(const std::vector<float>& values, std::size_t p) {
  return {values[3 * p], values[3 * p + 1], values[3 * p + 2]};
}

// Variance of the luminance over the 3x3 neighbourhood of each pixel, for frames
// without a variance AOV: an overestimate where the image has detail, which the
// feature weights keep from blurring it.
std::vector<float> neighbourhood_variance(const FeatureFrame& frame) {
  std::vector<float> result(frame.pixels(), 0.0f);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      float sum = 0.0f, squares = 0.0f;
      int count = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = std::clamp(x + dx, 0, frame.width - 1), qy = std::clamp(y + dy, 0, frame.height - 1);
          const float l = luminance(frame.irradiance[static_cast<std::size_t>(qy * frame.width + qx)]);
          sum += l;
          squares += l * l;
          ++count;
        }
      const float mean = sum / static_cast<float>(count);
      result[static_cast<std::size_t>(y * frame.width + x)] = std::max(0.0f, squares / static_cast<float>(count) - mean * mean);
    }
  return result;
}

std::vector<double> parse_numbers(const std::string& text) {
  std::vector<double> numbers;
  const char* cursor = text.c_str();
  while (*cursor != '\0') {
    if (*cursor == '[' || *cursor == ']' || *cursor == ',' || *cursor == ' ') {
      ++cursor;
      continue;
    }
    char* end = nullptr;
    const double value = std::strtod(cursor, &end);
    if (end == cursor) return {};
    numbers.push_back(value);
    cursor = end;
  }
  return numbers;
}

}  // namespace

float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

FeatureFrame make_feature_frame(const FrameBuffer& buffer, const FrameCamera& camera, bool transparent,
                                const std::string& source) {
  const std::size_t pixels = static_cast<std::size_t>(buffer.width) * static_cast<std::size_t>(buffer.height);
  const auto require = [&](const std::vector<float>& values, std::size_t per_pixel, const char* name) {
    if (values.size() != pixels * per_pixel)
      throw InputError(located_message(source, name,
                                       "missing: render with --aov denoise into an EXR frame (docs/denoise.md)"));
  };
  require(buffer.depth, 1, "depth");
  require(buffer.normal, 3, "normal");
  require(buffer.albedo, 3, "albedo");

  FeatureFrame frame;
  frame.width = buffer.width;
  frame.height = buffer.height;
  frame.camera = camera;
  frame.transparent = transparent;
  frame.irradiance.resize(pixels);
  frame.alpha.resize(pixels);
  frame.depth.resize(pixels);
  frame.normal.resize(pixels);
  frame.albedo.resize(pixels);
  frame.factor.resize(pixels);
  const bool has_variance = buffer.variance.size() == pixels;
  if (has_variance) frame.variance.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    const float depth = buffer.depth[p];
    // EXR frames store misses as +inf; 0 is what a sanitised NaN became.
    frame.depth[p] = std::isfinite(depth) && depth > 0.0f ? depth : kInfinity;
    const glm::vec3 n = vec3_at(buffer.normal, p);
    const float length = glm::length(n);
    frame.normal[p] = length > 0.0f ? n / length : glm::vec3(0.0f);
    frame.albedo[p] = vec3_at(buffer.albedo, p);
    frame.factor[p] = frame.surface(p) ? glm::max(frame.albedo[p], glm::vec3(kMinAlbedo)) : glm::vec3(1.0f);
    const float alpha = buffer.rgba[4 * p + 3];
    frame.alpha[p] = alpha;
    // Unassociate where alpha output left partial coverage; an opaque frame has alpha 0 or 1.
    const float unassociate = transparent && alpha > 0.0f && alpha < 1.0f ? 1.0f / alpha : 1.0f;
    const glm::vec3 colour(buffer.rgba[4 * p], buffer.rgba[4 * p + 1], buffer.rgba[4 * p + 2]);
    frame.irradiance[p] = colour * unassociate / frame.factor[p];
    if (has_variance) {
      const float scale = unassociate / luminance(frame.factor[p]);
      frame.variance[p] = buffer.variance[p] * scale * scale;
    }
  }
  if (!has_variance) frame.variance = neighbourhood_variance(frame);
  return frame;
}

LuminanceMoments neighbourhood_luminance(const FeatureFrame& frame, const std::vector<glm::vec3>& values, int x, int y,
                                         bool include_centre) {
  float sum = 0.0f, squares = 0.0f;
  int count = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if ((!include_centre && dx == 0 && dy == 0) || qx < 0 || qy < 0 || qx >= frame.width || qy >= frame.height) continue;
      const auto q = static_cast<std::size_t>(qy * frame.width + qx);
      if (!frame.surface(q)) continue;
      const float l = luminance(values[q]);
      sum += l;
      squares += l * l;
      ++count;
    }
  if (count == 0) return {};
  const float mean = sum / static_cast<float>(count);
  return {mean, std::max(0.0f, squares / static_cast<float>(count) - mean * mean), count};
}

std::size_t clamp_fireflies(FeatureFrame& frame, float k) {
  return clamp_fireflies(frame, frame.irradiance, &frame.variance, k);
}

std::size_t clamp_fireflies(const FeatureFrame& frame, std::vector<glm::vec3>& values, std::vector<float>* variance, float k) {
  if (!(k > 0.0f)) return 0;
  const std::vector<glm::vec3> original = values;
  std::size_t clamped = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const auto p = static_cast<std::size_t>(y * frame.width + x);
      if (!frame.surface(p)) continue;
      const LuminanceMoments around = neighbourhood_luminance(frame, original, x, y, false);
      if (around.count < 3) continue;
      const float bound = around.mean + k * std::sqrt(around.variance);
      const float l = luminance(original[p]);
      if (!(l > bound) || !(bound > 0.0f)) continue;
      const float scale = bound / l;
      values[p] = original[p] * scale;
      if (variance) (*variance)[p] *= scale * scale;
      ++clamped;
    }
  return clamped;
}

FrameBuffer remodulate(const FeatureFrame& frame, const std::vector<glm::vec3>& irradiance, const FrameBuffer& original) {
  FrameBuffer result = original;
  for (std::size_t p = 0; p < frame.pixels(); ++p) {
    const float alpha = frame.alpha[p];
    const float associate = frame.transparent && alpha > 0.0f && alpha < 1.0f ? alpha : 1.0f;
    const glm::vec3 colour = irradiance[p] * frame.factor[p] * associate;
    for (int c = 0; c < 3; ++c) result.rgba[4 * p + static_cast<std::size_t>(c)] = colour[c];
  }
  return result;
}

FrameCamera camera_from_metadata(const FrameMetadata& metadata, int width, int height) {
  CameraPose pose;
  pose.position = {metadata.position[0], metadata.position[1], metadata.position[2]};
  const auto& q = metadata.rotation_xyzw;
  pose.rotation = glm::normalize(Quat(q[3], q[0], q[1], q[2]));
  pose.vfov_degrees = metadata.vfov_degrees;
  return make_frame_camera(pose, width, height);
}

StoredFrame read_stored_frame(const fs::path& file) {
  const LinearImage image = read_linear_image(file);
  const std::string source = file.string();
  StoredFrame stored;
  FrameBuffer& buffer = stored.buffer;
  buffer.width = image.width;
  buffer.height = image.height;
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const auto channel = [&](const std::string& name) -> int {
    const auto found = std::find(image.channel_names.begin(), image.channel_names.end(), name);
    return found == image.channel_names.end() ? -1 : static_cast<int>(found - image.channel_names.begin());
  };
  // Copies the named channels into `values` (per_pixel floats); false when any is absent.
  const auto copy = [&](std::vector<float>& values, std::initializer_list<const char*> names) {
    std::vector<int> indices;
    for (const char* name : names) {
      const int index = channel(name);
      if (index < 0) return false;
      indices.push_back(index);
    }
    values.resize(pixels * indices.size());
    for (std::size_t p = 0; p < pixels; ++p)
      for (std::size_t c = 0; c < indices.size(); ++c)
        values[p * indices.size() + c] =
            image.pixels[p * static_cast<std::size_t>(image.channels) + static_cast<std::size_t>(indices[c])];
    return true;
  };
  std::vector<float> rgb;
  if (!copy(rgb, {"R", "G", "B"})) throw InputError(located_message(source, "R, G, B", "missing colour channels"));
  std::vector<float> alpha;
  const bool has_alpha = copy(alpha, {"A"});
  stored.transparent = has_alpha;
  buffer.rgba.resize(pixels * 4);
  for (std::size_t p = 0; p < pixels; ++p) {
    for (std::size_t c = 0; c < 3; ++c) buffer.rgba[4 * p + c] = rgb[3 * p + c];
    buffer.rgba[4 * p + 3] = has_alpha ? alpha[p] : 1.0f;
  }
  copy(buffer.depth, {"Z"});
  copy(buffer.normal, {"N.X", "N.Y", "N.Z"});
  copy(buffer.albedo, {"albedo.R", "albedo.G", "albedo.B"});
  copy(buffer.variance, {"variance"});
  copy(buffer.samples, {"samples"});
  copy(buffer.diffuse, {"diffuse.R", "diffuse.G", "diffuse.B"});
  copy(buffer.specular, {"specular.R", "specular.G", "specular.B"});
  copy(buffer.diffuse_half, {"diffuse_half.R", "diffuse_half.G", "diffuse_half.B"});
  copy(buffer.specular_half, {"specular_half.R", "specular_half.G", "specular_half.B"});

  const auto header = read_frame_metadata(file);
  const auto numbers = [&](const char* key, std::size_t count) {
    const auto found = header.find(key);
    const std::vector<double> values = found == header.end() ? std::vector<double>{} : parse_numbers(found->second);
    if (values.size() != count)
      throw InputError(located_message(source, key, "missing or malformed camera pose in the header (not a camanim frame?)"));
    return values;
  };
  const std::vector<double> position = numbers("camanim:position", 3);
  const std::vector<double> rotation = numbers("camanim:rotation", 4);
  const std::vector<double> vfov = numbers("camanim:vfov", 1);
  const std::vector<double> frame_number = numbers("camanim:frame", 1);
  FrameMetadata& metadata = stored.metadata;
  std::copy(position.begin(), position.end(), metadata.position.begin());
  std::copy(rotation.begin(), rotation.end(), metadata.rotation_xyzw.begin());
  metadata.vfov_degrees = vfov[0];
  metadata.frame = static_cast<int>(frame_number[0]);
  if (const auto time = header.find("camanim:time"); time != header.end()) metadata.time = std::strtod(time->second.c_str(), nullptr);
  if (const auto settings = header.find("camanim:settings"); settings != header.end()) metadata.settings = settings->second;
  if (const auto fingerprint = header.find("camanim:fingerprint"); fingerprint != header.end())
    metadata.fingerprint = fingerprint->second;
  return stored;
}

}  // namespace camanim::denoise
