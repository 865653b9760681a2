// A shot sampled densely for drawing: positions, times and speeds along the
// path, when the camera passes each key, and the colour scale of the path.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "camanim/image/canvas.hpp"
#include "camanim/path/path_file.hpp"
#include "camanim/sequence/shot.hpp"

namespace camanim {

enum class ColourBy { speed, time };

struct ColourByInfo {
  ColourBy value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<ColourByInfo, 2> kColourBy{{
    {ColourBy::speed, "speed", "path colour shows the camera's speed in scene units per second (the default)"},
    {ColourBy::time, "time", "path colour shows the shot time in seconds"},
}};

std::optional<ColourBy> parse_colour_by(std::string_view name);

struct PlotSample {
  double shot_time = 0.0;  // seconds from the shot's first frame
  glm::dvec3 position{0.0};
  double speed = 0.0;  // scene units per second
};

// When the shot passes a key (keys outside the sampled span, e.g. phantom ends, are left out).
struct KeyPass {
  int key = 0;             // index in the path file's keyframes
  double shot_time = 0.0;  // seconds from frame 0
  glm::dvec3 position{0.0};
};

struct PathPlot {
  std::vector<PlotSample> samples;  // increasing shot_time, first at 0, last at the shot's end
  std::vector<KeyPass> keys;
  double duration = 0.0;    // seconds
  double length = 0.0;      // scene units, along the sampled polyline
  double max_speed = 0.0;   // scene units per second
  bool degenerate = false;  // the camera never moves: the path is one point
};

// Samples shot times [begin, end] (seconds from frame 0, clamped to the shot)
// at `samples_per_second` (at least 2 samples), with the keys passed in it.
PathPlot plot_path(const CameraPath& path, const Shot& shot, double samples_per_second = 60.0,
                   double begin = 0.0, double end = -1.0);

// The shot time (from frame 0) at which the track reaches `track_time`,
// inverting the shot clock by bisection (it is monotonic). Clamped to the shot.
double shot_time_of(const Shot& shot, double track_time);

// A colour scale for values in [0, 1]: blue, cyan, green, yellow, red; bright
// and saturated so the path reads over a rendered scene.
Colour scale_colour(double value);

// The value in [0, 1] that colours sample i.
double colour_value(const PathPlot& plot, std::size_t i, ColourBy by);

}  // namespace camanim
