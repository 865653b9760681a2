// The one JSON reader of camanim's own files: nesting checked before parsing,
// one wording for type, range and unknown-field errors, each naming file and item.
#include <catch2/catch.hpp>

#include <chrono>

#include <nlohmann/json.hpp>

#include "camanim/base/errors.hpp"
#include "camanim/base/json_fields.hpp"

using namespace camanim;
using Catch::Matchers::Contains;

TEST_CASE("json: nesting depth is found without recursion, strings skipped", "[unit]") {
  CHECK(json_nesting_depth("1", 10) == 0);
  CHECK(json_nesting_depth(R"({"a": [1, {"b": []}]})", 10) == 4);
  CHECK(json_nesting_depth(R"(["[[[[", "\"[["])", 10) == 1);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto start = std::chrono::steady_clock::now();
  CHECK(json_nesting_depth(deep, 64) == 65);  // stops counting past the limit
  CHECK_THROWS_WITH(parse_json_text(deep, "deep.json"), Contains("deep.json: invalid JSON: nested more than 64 levels deep"));
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
}

TEST_CASE("json: parse errors are one line naming the file", "[unit]") {
  try {
    parse_json_text("{\"a\": 1,\n}", "bad.json");
    FAIL("no error");
  } catch (const InputError& e) {
    const std::string message = e.what();
    CHECK(message.rfind("bad.json: invalid JSON: ", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("json: fields are read with located, consistent messages", "[unit]") {
  const Json value = Json::parse(R"({"fps": "24", "spp": 2.5, "size": [1, 2], "on": 1, "limit": "inf", "$schema": "x"})");
  CHECK_THROWS_WITH(JsonObject(Json::parse(R"({"fps": 1, "spp": 2})"), "f.json", "cases[0]", {"fps"}),
                    Contains("f.json: cases[0]: unknown field 'spp'"));
  CHECK_THROWS_WITH(JsonObject(value, "f.json", "", {"fps", "spp", "size", "on", "limit", "sizes"}),
                    Contains("unknown field '$schema'"));
  const JsonObject r(value, "f.json", "cases[0]", {"fps", "spp", "size", "on", "limit"}, true);
  CHECK_THROWS_WITH(r.number("fps"), Contains("f.json: cases[0].fps: expected a number, got a string"));
  CHECK_THROWS_WITH(r.integer_or("spp", 1, 1, 64), Contains("cases[0].spp: expected an integer, got 2.5"));
  CHECK_THROWS_WITH(r.numbers<3>("size"), Contains("cases[0].size: expected an array of 3 numbers, got 2 elements"));
  CHECK_THROWS_WITH(r.boolean_or("on", false), Contains("cases[0].on: expected true or false, got a number"));
  CHECK(r.number_or_infinity("limit", 0.0, 0.0) == std::numeric_limits<double>::infinity());
  CHECK(r.number_or("missing", 7.0) == 7.0);
  CHECK(r.numbers<2>("size")[1] == 2.0);
  const Json ranged = Json::parse(R"({"x": 5})");
  CHECK_THROWS_WITH(JsonObject(ranged, "f.json", "", {"x"}).number_or("x", 0.0, 0.0, 1.0),
                    Contains("f.json: x: must be in [0, 1], got 5"));
  CHECK_THROWS_WITH(JsonObject(ranged, "f.json", "", {"y"}), Contains("unknown field 'x'"));
  CHECK_THROWS_WITH(JsonObject(Json::parse("[1]"), "f.json", "keys[2]", {"x"}), Contains("f.json: keys[2]: expected an object, got an array"));
}

TEST_CASE("json: unknown fields get a suggestion", "[unit]") {
  const Json value = Json::parse(R"({"postion": [0, 0, 0]})");
  CHECK_THROWS_WITH(JsonObject(value, "p.json", "keyframes[0]", {"time", "position"}),
                    Contains("p.json: keyframes[0]: unknown field 'postion' (did you mean 'position'?)"));
}
