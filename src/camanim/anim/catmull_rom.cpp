#include "camanim/anim/catmull_rom.hpp"

namespace camanim {

std::string_view to_string(EndCondition ends) {
  for (const EndConditionInfo& info : kEndConditions)
    if (info.value == ends) return info.name;
  return "?";
}

std::optional<EndCondition> parse_end_condition(std::string_view name) {
  for (const EndConditionInfo& info : kEndConditions)
    if (info.name == name) return info.value;
  return std::nullopt;
}

int min_key_count(EndCondition ends) { return ends == EndCondition::phantom ? 4 : 2; }

}  // namespace camanim
