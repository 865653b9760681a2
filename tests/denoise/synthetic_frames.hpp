// Synthetic feature frames with a known answer for the denoise tests: a wall
// at z = -6 with smoothly varying irradiance, and optionally a board at z = -3
// in front of part of it, seen by a pinhole camera at `position` looking down -Z.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "camanim/camera/frame_camera.hpp"
#include "camanim/denoise/feature_frame.hpp"
#include "support/lcg.hpp"

namespace camanim::testing {

inline constexpr float kBoardIrradiance = 2.0f;

inline float wall_irradiance(const glm::dvec3& point) {
  return static_cast<float>(0.5 + 0.25 * std::sin(point.x * 1.5) * std::cos(point.y * 1.1));
}

// `noise` is the standard deviation added to each pixel (variance set to match),
// drawn from `seed`.
inline denoise::FeatureFrame synthetic_frame(int width, int height, glm::dvec3 position, bool board, float noise,
                                             std::uint64_t seed) {
  CameraPose pose;
  pose.position = position;
  pose.vfov_degrees = 50.0;
  denoise::FeatureFrame frame;
  frame.width = width;
  frame.height = height;
  frame.camera = make_frame_camera(pose, width, height);
  const std::size_t pixels = static_cast<std::size_t>(width * height);
  frame.irradiance.resize(pixels);
  frame.variance.assign(pixels, noise * noise);
  frame.alpha.assign(pixels, 1.0f);
  frame.depth.resize(pixels);
  frame.normal.assign(pixels, glm::vec3(0, 0, 1));
  frame.albedo.resize(pixels);
  frame.factor.resize(pixels);
  Lcg rng{seed};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y * width + x);
      const Ray ray = generate_ray(frame.camera, {x + 0.5, y + 0.5});
      const double to_board = (ray.origin.z + 3.0) / -ray.direction.z;
      const glm::dvec3 on_board = ray.origin + ray.direction * to_board;
      const bool hits_board = board && on_board.x > -0.4 && on_board.x < 0.4;
      const double t = hits_board ? to_board : (ray.origin.z + 6.0) / -ray.direction.z;
      const glm::dvec3 point = ray.origin + ray.direction * t;
      frame.depth[p] = static_cast<float>(t);
      frame.albedo[p] = hits_board ? glm::vec3(0.8f, 0.2f, 0.2f) : glm::vec3(0.6f);
      frame.factor[p] = frame.albedo[p];
      const float truth = hits_board ? kBoardIrradiance : wall_irradiance(point);
      frame.irradiance[p] = glm::vec3(truth + noise * static_cast<float>(rng.gaussian()));
    }
  return frame;
}

// Mean |filtered - truth| of the red channel over the pixels next to a depth
// edge (the board's silhouette), and how many such pixels there are.
struct EdgeError {
  double mean = 0.0;
  int pixels = 0;
};
inline EdgeError depth_edge_error(const denoise::FeatureFrame& truth, const std::vector<glm::vec3>& filtered) {
  EdgeError result;
  double sum = 0.0;
  for (int y = 0; y < truth.height; ++y)
    for (int x = 1; x + 1 < truth.width; ++x) {
      const auto p = static_cast<std::size_t>(y * truth.width + x);
      if (std::abs(truth.depth[p] - truth.depth[p - 1]) <= 1.0f && std::abs(truth.depth[p] - truth.depth[p + 1]) <= 1.0f) continue;
      sum += std::abs(filtered[p].x - truth.irradiance[p].x);
      ++result.pixels;
    }
  result.mean = result.pixels > 0 ? sum / result.pixels : 0.0;
  return result;
}

inline double mean_squared_error(const std::vector<glm::vec3>& values, const std::vector<glm::vec3>& truth) {
  double sum = 0.0;
  for (std::size_t p = 0; p < values.size(); ++p) sum += static_cast<double>(glm::dot(values[p] - truth[p], values[p] - truth[p])) / 3.0;
  return sum / static_cast<double>(values.size());
}

}  // namespace camanim::testing
