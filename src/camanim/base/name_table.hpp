// Lookups in the enum-to-name tables that sit next to each enum (kEndConditions,
// kIntegrators, ...): one implementation for every parser and --help text.
#pragma once

#include <optional>
#include <string_view>

namespace camanim {

// The name of `value` in `table` (entries with .value and .name), or "?".
template <class Table, class Value>
constexpr std::string_view name_in(const Table& table, Value value) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  return "?";
}

// The value named `name` in `table`, or nullopt.
template <class Table>
constexpr auto value_in(const Table& table, std::string_view name) -> std::optional<decltype(table[0].value)> {
  for (const auto& entry : table)
    if (entry.name == name) return entry.value;
  return std::nullopt;
}

}  // namespace camanim
