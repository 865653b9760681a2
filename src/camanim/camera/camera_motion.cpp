#include "camanim/camera/camera_motion.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "camanim/camera/look_at.hpp"

namespace camanim {

namespace {

Quat rotation_of(const FrameCamera& camera) {
  // Columns: camera +X, +Y, +Z (= -forward) in world space.
  return glm::normalize(glm::quat_cast(glm::dmat3(camera.right, camera.up, -camera.forward)));
}

// Where the table's error is measured inside each interval: the error of
// linear interpolation peaks near the middle, the quarters catch asymmetry.
constexpr std::array<double, 3> kProbes{0.25, 0.5, 0.75};

}  // namespace

double camera_difference_pixels(const FrameCamera& a, const FrameCamera& b) {
  const double tan_half = std::max(a.tan_half_vfov, b.tan_half_vfov);
  const double focal = 0.5 * a.height / tan_half;  // pixels per unit of film
  const double corner2 = tan_half * tan_half * (1.0 + a.aspect() * a.aspect());
  // A turn by angle d moves an image point at film radius r by about focal * d * (1 + r^2).
  const double dot = std::min(1.0, std::abs(glm::dot(rotation_of(a), rotation_of(b))));
  const double turn = 2.0 * std::acos(dot) * focal * (1.0 + corner2);
  // A shift s moves a point at depth z by focal * s / z.
  const double shift = glm::length(a.origin - b.origin) * focal / kMotionErrorDepth;
  // A zoom scales the image about its centre: the corner moves the most.
  const double zoom = std::abs(a.tan_half_vfov - b.tan_half_vfov) / tan_half * 0.5 * a.height * std::sqrt(1.0 + a.aspect() * a.aspect());
  // A lens offset r bends a ray by r * |1/focus - 1/z|: the changes of r and of 1/focus.
  const double inverse_focus_a = a.aperture_radius > 0.0 ? 1.0 / a.focus_distance : 0.0;
  const double inverse_focus_b = b.aperture_radius > 0.0 ? 1.0 / b.focus_distance : 0.0;
  const double lens = focal * (std::abs(a.aperture_radius - b.aperture_radius) *
                                   (std::max(inverse_focus_a, inverse_focus_b) + 1.0 / kMotionErrorDepth) +
                               std::max(a.aperture_radius, b.aperture_radius) * std::abs(inverse_focus_a - inverse_focus_b));
  return turn + shift + zoom + lens;
}

CameraMotion::CameraMotion(const ShutterSettings& shutter, Exact exact) : shutter_(shutter), exact_(std::move(exact)) {
  for (int intervals = kMinMotionTable;; intervals *= 2) {
    // Doubling keeps every node: only the new ones in between are evaluated.
    std::vector<FrameCamera> nodes(static_cast<std::size_t>(intervals) + 1);
    for (int k = 0; k <= intervals; ++k)
      nodes[static_cast<std::size_t>(k)] =
          k % 2 == 0 && !nodes_.empty() ? nodes_[static_cast<std::size_t>(k / 2)] : exact_(static_cast<double>(k) / intervals);
    nodes_ = std::move(nodes);
    rotations_.assign(nodes_.size(), Quat{});
    for (std::size_t k = 0; k < nodes_.size(); ++k)
      rotations_[k] = k == 0 ? rotation_of(nodes_[k]) : align_hemisphere(rotations_[k - 1], rotation_of(nodes_[k]));
    measured_error_ = 0.0;
    for (int k = 0; k < intervals; ++k)
      for (const double probe : kProbes) {
        const double w = (k + probe) / intervals;
        measured_error_ = std::max(measured_error_, camera_difference_pixels(interpolate(w), exact_(w)));
      }
    if (measured_error_ <= kMaxMotionErrorPixels) return;
    if (intervals >= kMaxMotionTable) break;
  }
  exact_only_ = true;
}

FrameCamera CameraMotion::interpolate(double window_fraction) const {
  const int intervals = static_cast<int>(nodes_.size()) - 1;
  const double position = std::clamp(window_fraction, 0.0, 1.0) * intervals;
  const int k = std::min(intervals - 1, static_cast<int>(position));
  const double u = position - k;
  const FrameCamera& a = nodes_[static_cast<std::size_t>(k)];
  const FrameCamera& b = nodes_[static_cast<std::size_t>(k) + 1];
  FrameCamera camera = a;
  // Neighbouring nodes differ by a small turn: normalised lerp is within
  // O(angle^3) of slerp, and the measured error includes it.
  const Quat rotation = glm::normalize(rotations_[static_cast<std::size_t>(k)] * (1.0 - u) + rotations_[static_cast<std::size_t>(k) + 1] * u);
  camera.origin = a.origin + (b.origin - a.origin) * u;
  camera.right = camera_right(rotation);
  camera.up = camera_up(rotation);
  camera.forward = camera_forward(rotation);
  camera.tan_half_vfov = a.tan_half_vfov + (b.tan_half_vfov - a.tan_half_vfov) * u;
  camera.half_height = a.half_height + (b.half_height - a.half_height) * u;
  camera.aperture_radius = a.aperture_radius + (b.aperture_radius - a.aperture_radius) * u;
  camera.focus_distance = a.focus_distance + (b.focus_distance - a.focus_distance) * u;
  return camera;
}

FrameCamera CameraMotion::camera_at(double window_fraction) const {
  if (exact_only_) return exact_(std::clamp(window_fraction, 0.0, 1.0));
  return interpolate(window_fraction);
}

}  // namespace camanim
