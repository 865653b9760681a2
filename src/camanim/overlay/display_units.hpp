// The length unit an overlay labels lengths and speeds with. glTF scenes are in
// metres by the specification, but many are modelled in millimetres or
// inches; `preview --units` names the scene's unit, and every length, speed
// and scale bar is then shown in it (never converted: the numbers stay the
// scene's own, only the unit is the user's).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace camanim {

struct LengthUnit {
  std::string_view name;  // as shown: "m", "mm"
  double metres = 1.0;    // one unit in metres
};

inline constexpr std::array<LengthUnit, 7> kLengthUnits{{
    {"m", 1.0}, {"mm", 0.001}, {"cm", 0.01}, {"km", 1000.0}, {"in", 0.0254}, {"ft", 0.3048}, {"units", 0.0},
}};

inline constexpr LengthUnit kMetres = kLengthUnits[0];

// The unit named `name` ("m", "mm", "cm", "km", "in", "ft", or "units" for
// unitless scenes), or nullopt.
std::optional<LengthUnit> parse_length_unit(std::string_view name);

// "57.3 m", "2400 mm": `value` in scene units with `decimals` decimals.
std::string format_length(double value, int decimals, const LengthUnit& unit);
// "m/s", "mm/s".
std::string speed_unit(const LengthUnit& unit);

// The round length (1, 2 or 5 times a power of ten) nearest below `at_most`
// (> 0), for scale bars.
double round_length_below(double at_most);

}  // namespace camanim
