#include "camanim/anim/catmull_rom.hpp"

#include "camanim/base/name_table.hpp"

namespace camanim {

std::string_view to_string(EndCondition ends) { return name_in(kEndConditions, ends); }

std::optional<EndCondition> parse_end_condition(std::string_view name) { return value_in(kEndConditions, name); }

int min_key_count(EndCondition ends) { return ends == EndCondition::phantom ? 4 : 2; }

}  // namespace camanim
