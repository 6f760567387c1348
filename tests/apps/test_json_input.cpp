// Strict JSON reading (apps/json_input.hpp): the same value as nlohmann::json::parse on valid
// text; a duplicate key named with its path, a number out of the range of a double with its
// line, an unknown key (checked against the writer's example) with its path; a folder refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/json_input.hpp"
#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"

using discern::apps::checkKeysLike;
using discern::apps::parseJsonText;
using nlohmann::json;

namespace {

std::string errorOf(const std::string& text) {
  try {
    parseJsonText(text, "t.json");
  } catch (const discern::core::InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("json input: valid text gives nlohmann's value", "[apps][json]") {
  for (const std::string text :
       {std::string(R"({"a": [1, 2.5, -3e-2, {"b": null, "c": [true, false]}], "d": "\u00e9\n", "e": {}})"),
        std::string(R"([[], [[1]], {"x": {"y": {"z": 18446744073709551615}}}, -9223372036854775808])"),
        std::string("  \"text\" "), std::string("1e308"), std::string("{\"a\": 1e-400}")}) {
    INFO(text);
    CHECK(parseJsonText(text, "t.json") == json::parse(text));
  }
}

TEST_CASE("json input: duplicate keys are named with their path", "[apps][json]") {
  CHECK_THAT(errorOf(R"({"a": 1, "a": 2})"), Catch::Contains("t.json: field 'a': duplicate key"));
  CHECK_THAT(errorOf(R"({"models": [{"n": 1}, {"regions": [{"S": 1, "beta": 2, "S": 3}]}]})"),
             Catch::Contains("field 'models[1].regions[0].S': duplicate key"));
  // The same key in two objects is fine.
  CHECK(errorOf(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 3}, {"k": 4}]})") == "accepted");
}

TEST_CASE("json input: numbers out of range and syntax errors give the line", "[apps][json]") {
  CHECK_THAT(errorOf("{\n \"a\": 1,\n \"b\": 1e400\n}"),
             Catch::StartsWith("t.json:3:") && Catch::Contains("out of the range of a double"));
  CHECK_THAT(errorOf("[\n-1e999]"), Catch::StartsWith("t.json:2:"));
  CHECK_THAT(errorOf("{\n\n \"a\": [1,, 2]\n}"), Catch::StartsWith("t.json:3:") && Catch::Contains("not valid JSON"));
  CHECK_THAT(errorOf("{} x"), Catch::Contains("not valid JSON"));
}

TEST_CASE("json input: unknown keys against the writer's example", "[apps][json]") {
  const json schema = json::parse(R"({"format": "f", "models": [{"name": "m", "W": {"lo": [], "hi": []}}]})");
  auto error = [&](const std::string& text) {
    try {
      checkKeysLike(json::parse(text), schema, "m.json");
    } catch (const discern::core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(error(R"({"models": [{"name": "a"}, {"name": "b", "W": {"lo": [1], "hi": [2]}}]})") == "accepted");
  CHECK_THAT(error(R"({"formats": "f"})"), Catch::Contains("m.json: field 'formats': unknown field") &&
                                               Catch::Contains("format, models"));
  CHECK_THAT(error(R"({"models": [{"name": "a"}, {"name": "b", "W": {"lo": [1], "high": [2]}}]})"),
             Catch::Contains("field 'models[1].W.high': unknown field"));
}

TEST_CASE("json input: a folder or a missing file is named", "[apps][json]") {
  const discern::test::TempDir dir("json_input_dir");
  std::filesystem::create_directories(dir.path());
  CHECK_THROWS_WITH(discern::apps::readJsonFile(dir.path()), Catch::Contains(dir.path()) && Catch::Contains("directory"));
  CHECK_THROWS_WITH(discern::apps::readJsonFile(dir.path() + "/none.json"), Catch::Contains("none.json"));
}
