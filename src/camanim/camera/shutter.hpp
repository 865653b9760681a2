// The shutter: how long a frame is exposed, where the exposure sits around the
// frame's time, how its light is weighted over the opening, and how rows are
// read out (rolling shutter). Times are in frame intervals (1 / fps seconds).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace camanim {

// Where the opening sits around the frame's time (as Blender's motion blur position).
enum class ShutterPosition { start, center, end };

struct ShutterPositionInfo {
  ShutterPosition value;
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<ShutterPositionInfo, 3> kShutterPositions{{
    {ShutterPosition::start, "start", "the exposure opens at the frame's time"},
    {ShutterPosition::center, "center", "the exposure is centred on the frame's time (the default)"},
    {ShutterPosition::end, "end", "the exposure closes at the frame's time"},
}};

std::string_view to_string(ShutterPosition position);
std::optional<ShutterPosition> parse_shutter_position(std::string_view name);

// How the light of an opening is weighted over its duration: a piecewise-linear
// density through `weights` at evenly spaced times from opening to closing
// (box = {1, 1}, triangle = {0, 1, 0}); sample times invert its CDF exactly.
class ShutterCurve {
 public:
  ShutterCurve() : ShutterCurve(std::vector<double>{1.0, 1.0}) {}
  // Requires at least two finite weights >= 0 with a positive sum (parse_shutter_curve checks).
  explicit ShutterCurve(std::vector<double> weights);

  // The time within the opening, in [0, 1], of a uniform number u in [0, 1).
  double sample(double u) const;
  const std::vector<double>& weights() const { return weights_; }
  bool is_box() const;
  // "box", "triangle" or the weights, comma separated (for the settings text).
  std::string name() const;

 private:
  std::vector<double> weights_;
  std::vector<double> cdf_;  // at each weight's time, normalised to end at 1
};

// "box", "triangle" or a comma-separated list of at least two weights >= 0 with
// a positive sum; nullopt with `problem` set otherwise.
std::optional<ShutterCurve> parse_shutter_curve(std::string_view text, std::string& problem);

struct ShutterSettings {
  double open = 0.0;     // fraction of the frame interval the shutter is open (0.5 = 180 degrees); 0 = an instant
  ShutterPosition position = ShutterPosition::center;
  ShutterCurve curve;
  double rolling = 0.0;  // fraction of the frame interval over which rows open, top row first; 0 = global shutter

  bool active() const { return open > 0.0 || rolling > 0.0; }
  // Frame intervals from the top row opening to the bottom row closing.
  double window() const { return open + rolling; }
  // Where the window starts, in frame intervals relative to the frame's time.
  double window_start() const;
  // The time of a camera sample as a fraction of the window, in [0, 1]:
  // rolling * row + open * curve(u), over window(). `row` is the sample's
  // height on the film, 0 at the top edge and 1 at the bottom (clamped).
  double window_fraction(double u, double row) const;
};

// The shutter as "key=value" text, empty when inactive (so frames without a
// shutter keep the settings text they always had).
std::string describe_shutter(const ShutterSettings& shutter);

}  // namespace camanim
