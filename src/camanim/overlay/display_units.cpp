#include "camanim/overlay/display_units.hpp"

#include <cmath>

#include "camanim/overlay/path_overlay.hpp"

namespace camanim {

std::optional<LengthUnit> parse_length_unit(std::string_view name) {
  for (const LengthUnit& unit : kLengthUnits)
    if (unit.name == name) return unit;
  return std::nullopt;
}

std::string format_length(double value, int decimals, const LengthUnit& unit) {
  return format_fixed(value, decimals) + " " + std::string(unit.name);
}

std::string speed_unit(const LengthUnit& unit) { return std::string(unit.name) + "/s"; }

double round_length_below(double at_most) {
  const double decade = std::pow(10.0, std::floor(std::log10(at_most)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * decade <= at_most * (1.0 + 1e-12)) return step * decade;
  return decade;
}

}  // namespace camanim
