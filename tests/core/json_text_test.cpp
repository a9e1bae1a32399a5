// The one reader of JSON text (scenarios, presets, lessons, --set values): a key given twice
// and a number beyond a double are refused naming the line, the column and the key, and a
// stranger's key is quoted escaped and short, never cut at a NUL byte.
#include "core/scenario/json_text.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/lesson/lesson.hpp"
#include "core/scenario/scenario.hpp"

namespace smarm {
namespace {

using nlohmann::json;

// The error of `f`, as "where|key|reason".
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.where() + "|" + e.key() + "|" + e.reason();
  }
  return "no error";
}

std::string parse_error(const std::string& text) {
  return error_of([&] { parse_json_text(text, "s.json"); });
}

TEST(JsonText, AKeyGivenTwiceInOneObjectIsRefusedWhereItIsGivenAgain) {
  // nlohmann alone keeps the last: the file would run with T_amb = 30 °C, silently.
  EXPECT_EQ(json::parse(R"({"T_amb_C": 20, "T_amb_C": 30})")["T_amb_C"], 30);
  EXPECT_EQ(parse_error("{\n  \"plant\": {\n    \"T_amb_C\": 20,\n    \"T_amb_C\": 30\n  }\n}"),
            "s.json:4:5|plant.T_amb_C|given twice in one object (first on line 3): only one "
            "of them could count");
  EXPECT_EQ(parse_error(R"({"duration_s": 1, "duration_s": 2})"),
            "s.json:1:19|duration_s|given twice in one object (first on line 1): only one of "
            "them could count");
  // In an object in an array, named by its index; a quote inside the key does not move the
  // column off the key's own opening quote.
  const std::string in_array =
      parse_error(R"({"compare": [{"type": "pid"}, {"type": "pid", "type": "adaptive"}]})");
  EXPECT_TRUE(in_array.starts_with("s.json:1:47|compare[1].type|given twice")) << in_array;
  const std::string quoted = parse_error(R"({"a\"b": 1, "a\"b": 2})");
  EXPECT_TRUE(quoted.starts_with("s.json:1:13|a\"b|given twice")) << quoted;
}

TEST(JsonText, TheSameKeyInDifferentObjectsIsNoDuplicate) {
  const json doc = parse_json_text(
      R"({"a": {"x": 1, "y": [{"x": 2}, {"x": 3}]}, "b": {"x": 4}, "x": [1, 1]})", "s.json");
  EXPECT_EQ(doc, json::parse(doc.dump()));
  EXPECT_EQ(doc["a"]["y"][1]["x"], 3);
  EXPECT_EQ(doc["b"]["x"], 4);
  EXPECT_EQ(doc["x"], json::array({1, 1}));
  // What nlohmann reads, read the same.
  for (const char* text : {"3", "\"s\"", "null", "[]", "{}", "[[[]]]", "{\"a\": {\"b\": {}}}",
                           "[1.5, -2, 18446744073709551615, true, \"\\u00fc\"]"}) {
    EXPECT_EQ(parse_json_text(text, "s.json"), json::parse(text)) << text;
  }
}

TEST(JsonText, ANumberBeyondADoubleNamesItsKeyLineAndColumn) {
  EXPECT_EQ(parse_error("{\n  \"plant\": {\n    \"T_amb_C\": 1e309\n  }\n}"),
            "s.json:3:16|plant.T_amb_C|number out of range: 1e309 is beyond a double (about "
            "±1.8e308)");
  EXPECT_EQ(parse_error(R"({"reference": {"points": [[0, 0], [1, -1e400]]}})"),
            "s.json:1:39|reference.points[1][1]|number out of range: -1e400 is beyond a double "
            "(about ±1.8e308)");
  EXPECT_EQ(parse_error("1e999"),
            "s.json:1:1||number out of range: 1e999 is beyond a double "
            "(about ±1.8e308)");
}

TEST(JsonText, SyntaxErrorsKeepTheirLineAndColumnAndQuoteLittle) {
  const std::string e = parse_error("{\n  \"duration_s\": 10,\n  \"plant\": {,}\n}");
  EXPECT_TRUE(e.starts_with("s.json:3:13||malformed JSON: syntax error")) << e;
  // An unterminated string of a megabyte: the message shows its last few bytes only.
  const std::string long_error = parse_error("{\"name\": \"" + std::string(1 << 20, 'x'));
  EXPECT_LT(long_error.size(), 200u) << long_error.substr(0, 300);
  EXPECT_NE(long_error.find("malformed JSON"), std::string::npos);
}

// A key holding a NUL byte: shown escaped, and the message goes on after it.
TEST(JsonText, AKeyWithANulByteIsShownEscapedAndWhole) {
  try {
    scenario_from_json(parse_json_text(R"({"plant": {"T_amb_\u0000evil": 1}})", "n.json"),
                       "n.json");
    FAIL();
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(std::strlen(e.what()), what.size()) << "no NUL inside the message";
    EXPECT_EQ(what, "n.json: plant.T_amb_\\x00evil: unknown key");
    EXPECT_EQ(e.key(), std::string("plant.T_amb_\0evil", 17)) << "the key itself, as given";
  }
}

// At most a few dozen bytes of a stranger's text: a megabyte-long key or type name.
TEST(JsonText, MessagesQuoteAtMostAFewDozenBytesOfAKeyOrAName) {
  const std::string huge(1 << 20, 'k');
  for (const std::string& text :
       {R"({"plant": {")" + huge + R"(": 1}})", R"({"controller": {"type": ")" + huge + R"("}})",
        R"({"reference": {"type": ")" + huge + R"("}})",
        R"({"plant": {"branch_rule": ")" + huge + R"("}})"}) {
    try {
      scenario_from_json(parse_json_text(text, "h.json"), "h.json");
      FAIL();
    } catch (const ScenarioError& e) {
      EXPECT_LT(std::strlen(e.what()), 300u) << std::string(e.what()).substr(0, 300);
      EXPECT_NE(std::string(e.what()).find("kkkk…"), std::string::npos)
          << std::string(e.what()).substr(0, 300);
    }
  }
}

// Every reader of JSON goes through it: a --set value, a lesson file.
TEST(JsonText, OverridesAndLessonsRefuseDuplicateKeysToo) {
  json doc = json::object();
  EXPECT_EQ(error_of([&] { apply_override(doc, R"(plant={"T_amb_C": 1, "T_amb_C": 2})"); }),
            R"(--set plant={"T_amb_C": 1, "T_amb_C": 2}|plant.T_amb_C|given twice in one )"
            "object (first on line 1): only one of them could count");
  const auto file = std::filesystem::temp_directory_path() / "smarm_json_text_lesson.json";
  std::ofstream(file) << "{\"title\": \"a\",\n \"title\": \"b\", \"steps\": [{\"text\": \"x\"}]}";
  EXPECT_EQ(error_of([&] { load_lesson_file(file); }),
            file.string() +
                ":2:2|title|given twice in one object (first on line 1): only one "
                "of them could count");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace smarm
