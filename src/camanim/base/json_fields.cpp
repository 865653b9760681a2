#include "camanim/base/json_fields.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/text.hpp"

namespace camanim {

int json_nesting_depth(std::string_view text, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;  // the escaped character cannot end the string
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
  return deepest;
}

namespace {

// nlohmann's messages start with "[json.exception.parse_error.101] "; keep the rest.
std::string without_exception_tag(const std::string& what) {
  if (const auto end = what.find("] "); what.rfind("[json.exception", 0) == 0 && end != std::string::npos)
    return what.substr(end + 2);
  return what;
}

}  // namespace

Json parse_json_text(std::string_view text, const std::string& source, int max_depth) {
  if (const int depth = json_nesting_depth(text, max_depth); depth > max_depth)
    throw InputError(located_message(source, "", "invalid JSON: nested more than " + std::to_string(max_depth) +
                                                     " levels deep"));
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(located_message(source, "", "invalid JSON: " + first_line(without_exception_tag(e.what()))));
  } catch (const Json::out_of_range& e) {
    // nlohmann reports numbers beyond double range here, without a position.
    throw InputError(located_message(source, "", "invalid JSON: " + without_exception_tag(e.what()) +
                                                     " (numbers must be finite)"));
  }
}

const char* json_type_name(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

JsonObject::JsonObject(const Json& value, std::string file, std::string item, std::span<const std::string_view> known_fields,
                       bool allow_dollar_keys)
    : value_(&value), file_(std::move(file)), item_(std::move(item)) {
  if (!value.is_object()) fail("", std::string("expected an object, got ") + json_type_name(value));
  for (const auto& [key, field_value] : value.items()) {
    (void)field_value;
    if (allow_dollar_keys && key.rfind('$', 0) == 0) continue;
    if (std::find(known_fields.begin(), known_fields.end(), key) != known_fields.end()) continue;
    std::string problem = "unknown field '" + key + "'";
    const std::string suggestion = closest_match(key, known_fields);
    if (!suggestion.empty()) problem += " (did you mean '" + suggestion + "'?)";
    fail("", problem);
  }
}

bool JsonObject::has(std::string_view field) const { return value_->contains(field); }

const Json& JsonObject::at(std::string_view field) const { return value_->at(field); }

std::string JsonObject::item(std::string_view field) const {
  if (field.empty()) return item_;
  return item_.empty() ? std::string(field) : item_ + "." + std::string(field);
}

void JsonObject::fail(std::string_view field, const std::string& problem) const {
  throw InputError(located_message(file_, item(field), problem));
}

double JsonObject::number(std::string_view field) const {
  const Json& value = at(field);
  if (!value.is_number()) fail(field, std::string("expected a number, got ") + json_type_name(value));
  const double number = value.get<double>();
  if (!std::isfinite(number)) fail(field, "must be a finite number");
  return number;
}

std::string JsonObject::string(std::string_view field) const {
  const Json& value = at(field);
  if (!value.is_string()) fail(field, std::string("expected a string, got ") + json_type_name(value));
  return value.get<std::string>();
}

void JsonObject::read_numbers(std::string_view field, double* out, std::size_t count) const {
  const Json& value = at(field);
  const std::string expected = "expected an array of " + std::to_string(count) + " numbers";
  if (!value.is_array()) fail(field, expected + ", got " + json_type_name(value));
  if (value.size() != count) fail(field, expected + ", got " + std::to_string(value.size()) + " elements");
  for (std::size_t i = 0; i < count; ++i) {
    if (!value[i].is_number()) fail(field, expected + ", element " + std::to_string(i) + " is " + json_type_name(value[i]));
    out[i] = value[i].get<double>();
    if (!std::isfinite(out[i])) fail(field, "element " + std::to_string(i) + " is not a finite number");
  }
}

glm::dvec3 JsonObject::vec3(std::string_view field) const {
  const auto v = numbers<3>(field);
  return {v[0], v[1], v[2]};
}

std::array<int, 2> JsonObject::image_size(std::string_view field, int max_extent) const {
  const auto size = numbers<2>(field);
  for (const double extent : size)
    if (!(extent >= 1.0 && extent <= max_extent && extent == std::floor(extent)))
      fail(field, "expected [width, height] as whole numbers in 1.." + std::to_string(max_extent));
  return {static_cast<int>(size[0]), static_cast<int>(size[1])};
}

double JsonObject::number_or(std::string_view field, double fallback, double low, double high) const {
  if (!has(field)) return fallback;
  const double x = number(field);
  if (!(x >= low && x <= high))
    fail(field, "must be in [" + format_double(low) + ", " + format_double(high) + "], got " + format_double(x));
  return x;
}

double JsonObject::number_or_infinity(std::string_view field, double fallback, double low) const {
  if (has(field) && at(field).is_string()) {
    if (at(field).get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
    fail(field, "expected a number or \"inf\", got the string '" + at(field).get<std::string>() + "'");
  }
  return number_or(field, fallback, low);
}

int JsonObject::integer_or(std::string_view field, int fallback, int low, int high) const {
  if (!has(field)) return fallback;
  const Json& value = at(field);
  if (!value.is_number_integer())
    fail(field, "expected an integer, got " + (value.is_number() ? value.dump() : std::string(json_type_name(value))));
  if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(high))
    fail(field, "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], got " + value.dump());
  const long long x = value.get<long long>();
  if (x < low || x > high)
    fail(field, "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], got " + std::to_string(x));
  return static_cast<int>(x);
}

std::uint64_t JsonObject::unsigned_or(std::string_view field, std::uint64_t fallback) const {
  if (!has(field)) return fallback;
  const Json& value = at(field);
  if (!value.is_number_unsigned()) fail(field, std::string("expected a non-negative integer, got ") + json_type_name(value));
  return value.get<std::uint64_t>();
}

std::string JsonObject::string_or(std::string_view field, const std::string& fallback) const {
  return has(field) ? string(field) : fallback;
}

bool JsonObject::boolean_or(std::string_view field, bool fallback) const {
  if (!has(field)) return fallback;
  const Json& value = at(field);
  if (!value.is_boolean()) fail(field, std::string("expected true or false, got ") + json_type_name(value));
  return value.get<bool>();
}

JsonObject JsonObject::object(std::string_view field, std::initializer_list<std::string_view> known_fields) const {
  return JsonObject(at(field), file_, item(field), known_fields);
}

}  // namespace camanim
