// The JSON reader kit: a key given twice and a number no double holds are refused with the
// key path and the line and column; ordinary syntax errors say where too; good text parses
// to what nlohmann would give.
#include "sailcone/config/json_reader.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace sailcone::config {
namespace {

std::string parse_error_of(std::string_view text) {
  try {
    (void)parse_json_text(text, "config", "c.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(JsonReader, DuplicateKeysAreRefusedWithTheirPlace) {
  EXPECT_EQ(parse_error_of("{\"a\": {\"b\": 1,\n  \"b\": 2}}"),
            "config: a.b: the key is given twice; a JSON object takes each key once ('c.json' line 2, column 6)");
  // The same key in two different objects is fine.
  EXPECT_EQ(parse_error_of("{\"a\": {\"b\": 1}, \"c\": {\"b\": 2}}"), "no error");
}

TEST(JsonReader, OverflowingNumbersNameTheirKeyPath) {
  EXPECT_EQ(parse_error_of("{\"x\": [1, {\"y\": [0, 1e400]}]}"),
            "config: x[1].y[1]: the number 1e400 is outside the range of a double (magnitude at most about 1.8e308) "
            "('c.json' line 1, column 21)");
  EXPECT_EQ(parse_error_of("{\"x\": -1e309}").rfind("config: x: the number -1e309 is outside the range of a double", 0),
            0u);
}

TEST(JsonReader, SyntaxErrorsAndGoodText) {
  EXPECT_NE(parse_error_of("{\"a\": }")
                .find("'c.json' is not valid JSON: [json.exception.parse_error.101] parse error at line 1, column 7"),
            std::string::npos)
      << parse_error_of("{\"a\": }");
  const std::string good = "{\"a\": [1, 2.5, \"s\", null, true, {\"b\": -3}], \"c\": {}}";
  EXPECT_EQ(parse_json_text(good, "config", "c.json"), nlohmann::json::parse(good));
}

}  // namespace
}  // namespace sailcone::config
