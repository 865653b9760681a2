// Reading camanim's JSON files (paths, manifests, sidecars): parsing with a
// nesting limit, and typed field access whose errors name "file: item.field".
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>

namespace camanim {

using Json = nlohmann::json;

// Deeper nesting than camanim's own files ever use; checked before parsing.
inline constexpr int kMaxJsonDepth = 64;

// The depth of the deepest array or object in `text` (0 for a scalar), found by
// one non-recursive scan that skips strings; stops counting past `limit`.
int json_nesting_depth(std::string_view text, int limit);

// Parses `text` after checking its nesting depth (a recursive parser must never
// see 100,000 nested brackets). Throws InputError "source: invalid JSON: ...".
Json parse_json_text(std::string_view text, const std::string& source, int max_depth = kMaxJsonDepth);

// "a number", "an array", ...: the JSON type of `value` for messages.
const char* json_type_name(const Json& value);

// One JSON object of a file. Construction checks that the value is an object
// whose keys are all in `known_fields` (unknown keys fail with a "did you mean"
// suggestion; keys starting with '$' are allowed when `allow_dollar_keys`).
// Every failure throws InputError "file: item.field: problem".
class JsonObject {
 public:
  JsonObject(const Json& value, std::string file, std::string item, std::span<const std::string_view> known_fields,
             bool allow_dollar_keys = false);
  JsonObject(const Json& value, std::string file, std::string item, std::initializer_list<std::string_view> known_fields,
             bool allow_dollar_keys = false)
      : JsonObject(value, std::move(file), std::move(item), std::span(known_fields.begin(), known_fields.size()),
                   allow_dollar_keys) {}

  // Present (a null value counts, and then fails the type check).
  bool has(std::string_view field) const;
  const Json& at(std::string_view field) const;
  [[noreturn]] void fail(std::string_view field, const std::string& problem) const;
  // "item.field" (or "field" at the top level).
  std::string item(std::string_view field) const;
  const std::string& file() const { return file_; }

  // Required fields; each checks the type and, for numbers, finiteness.
  double number(std::string_view field) const;
  std::string string(std::string_view field) const;
  template <std::size_t N>
  std::array<double, N> numbers(std::string_view field) const {
    std::array<double, N> out{};
    read_numbers(field, out.data(), N);
    return out;
  }
  glm::dvec3 vec3(std::string_view field) const;
  // [width, height]: two whole numbers in [1, max_extent].
  std::array<int, 2> image_size(std::string_view field, int max_extent) const;

  // Optional fields with a fallback; numbers must lie in [low, high].
  double number_or(std::string_view field, double fallback, double low = -std::numeric_limits<double>::max(),
                   double high = std::numeric_limits<double>::max()) const;
  // As number_or, also accepting the string "inf" for +infinity (thresholds).
  double number_or_infinity(std::string_view field, double fallback, double low) const;
  int integer_or(std::string_view field, int fallback, int low, int high) const;
  std::uint64_t unsigned_or(std::string_view field, std::uint64_t fallback) const;
  std::string string_or(std::string_view field, const std::string& fallback) const;
  bool boolean_or(std::string_view field, bool fallback) const;

  // The object in `field` (which must be one), with its own known fields.
  JsonObject object(std::string_view field, std::initializer_list<std::string_view> known_fields) const;

 private:
  void read_numbers(std::string_view field, double* out, std::size_t count) const;

  const Json* value_;
  std::string file_;
  std::string item_;
};

}  // namespace camanim
