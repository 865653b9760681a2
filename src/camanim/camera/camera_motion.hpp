// A frame's camera over its exposure: the camera at every instant of the
// shutter window, for motion blur. The poses come from the path's splines (the
// caller's `exact` function), never from interpolating between frame poses.
// Evaluating the splines per camera sample would cost more than some
// integrators' whole sample, so the window is tabulated at evenly spaced
// sub-times and interpolated between them; the table is refined until the
// interpolation measurably stays within kMaxMotionErrorPixels of the exact
// camera, and when even the finest table does not, every sample is exact.
#pragma once

#include <functional>
#include <vector>

#include "camanim/anim/quat_math.hpp"
#include "camanim/camera/frame_camera.hpp"
#include "camanim/camera/shutter.hpp"

namespace camanim {

// The largest image-space error the table may add, in pixels, measured for
// scene points at least kMotionErrorDepth metres in front of the camera.
inline constexpr double kMaxMotionErrorPixels = 0.01;
inline constexpr double kMotionErrorDepth = 0.1;
inline constexpr int kMinMotionTable = 8;      // intervals of the first table tried
inline constexpr int kMaxMotionTable = 4096;   // intervals of the finest table tried

// An upper estimate of how far, in pixels, any scene point at least
// kMotionErrorDepth in front of the camera moves on the image between cameras
// `a` and `b` (same resolution): rotation, translation, field of view and lens.
double camera_difference_pixels(const FrameCamera& a, const FrameCamera& b);

class CameraMotion {
 public:
  // The exact camera at a fraction w in [0, 1] of the shutter window; called
  // from many threads at once when the table falls back to exact evaluation.
  using Exact = std::function<FrameCamera(double window_fraction)>;

  CameraMotion(const ShutterSettings& shutter, Exact exact);

  const ShutterSettings& shutter() const { return shutter_; }
  // The fraction of the window at which a camera sample is taken (see ShutterSettings).
  double window_fraction(double u, double row) const { return shutter_.window_fraction(u, row); }
  // The camera at window fraction w: interpolated in the table, or exact.
  FrameCamera camera_at(double window_fraction) const;

  // Intervals of the table in use; 0 when every sample is evaluated exactly.
  int table_intervals() const { return exact_only_ ? 0 : static_cast<int>(nodes_.size()) - 1; }
  // The largest difference measured between the table and the exact cameras, in pixels.
  double measured_error_pixels() const { return measured_error_; }
  // The cameras the table was built from (the finest tried when exact): a
  // frame's motion, bit for bit, for its fingerprint.
  const std::vector<FrameCamera>& nodes() const { return nodes_; }

 private:
  FrameCamera interpolate(double window_fraction) const;

  ShutterSettings shutter_;
  Exact exact_;
  std::vector<FrameCamera> nodes_;
  std::vector<Quat> rotations_;  // of each node, hemisphere-aligned with the previous
  bool exact_only_ = false;
  double measured_error_ = 0.0;
};

}  // namespace camanim
