// The thin lens over a shot: focus distance and aperture at any track time,
// each on its own monotone spline (anim/monotone_spline.hpp) through the keys
// that give a value, the path-level value where none does; or the focus
// following the look_at target. Monotone rather than Catmull-Rom: a focus
// pull must settle on its key, not pass it, and a radius must stay >= 0.
#pragma once

#include <optional>
#include <vector>

#include "camanim/anim/camera_track.hpp"
#include "camanim/path/path_file.hpp"

namespace camanim {

struct LensState {
  double aperture_radius = 0.0;  // metres; 0 = pinhole
  // Metres along the view axis. For focus "auto" the keyed (or path) value,
  // which the renderer replaces by the depth at the image centre.
  double focus_distance = 0.0;
};

// The focus distance used when "auto" finds no surface at the image centre and
// the path gives none: far enough to count as infinity for any lens.
inline constexpr double kAutoFocusMissMetres = 1e4;

class LensTrack {
 public:
  explicit LensTrack(const CameraPath& path);

  // The lens at track time t for the camera pose there.
  LensState at(double t, const CameraPose& pose) const;
  // The depth of the look_at target along the pose's view axis (focus "look_at");
  // <= 0 when the target is behind the camera.
  double target_depth(double t, const CameraPose& pose) const;

 private:
  struct Channel {
    double constant = 0.0;
    std::vector<CubicSegment<double>> segments;  // empty: constant
    double at(double t) const;
  };
  FocusMode focus_;
  Channel focus_distance_;
  Channel aperture_;            // aperture_radius, or f_stop when f_stop_
  bool f_stop_ = false;
  std::vector<CubicSegment<glm::dvec3>> targets_;  // focus "look_at"
};

}  // namespace camanim
