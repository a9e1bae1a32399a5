// The strict JSON object reader of scenarios and lessons: what it accepts, and the one-line
// error it gives for everything else.
#include "core/scenario/strict_reader.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "core/lesson/lesson.hpp"

namespace smarm {
namespace {

using nlohmann::json;

// The error of `read`, as "key|reason".
std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.where(), "src");
    return e.key() + "|" + e.reason();
  }
  return "no error";
}

TEST(StrictReader, ReadsTheKeysAskedForAndLeavesTheRest) {
  const json doc = json::parse(R"({"x": 2.5, "n": 1e5, "on": true, "s": "ü"})");
  const std::string source = "src";
  StrictReader r(doc, "sec", source);
  double x = 0.0;
  double missing = 7.0;
  long n = 0;
  bool on = false;
  std::string s;
  r.number("x", x);
  r.number("missing", missing);
  r.integer("n", n, 1, 1'000'000);
  r.boolean("on", on);
  r.string("s", s);
  EXPECT_EQ(x, 2.5);
  EXPECT_EQ(missing, 7.0);
  EXPECT_EQ(n, 100000);
  EXPECT_TRUE(on);
  EXPECT_EQ(s, "ü");
  EXPECT_EQ(r.asked(), "x, missing, n, on, s");
  EXPECT_NO_THROW(r.finish());
}

TEST(StrictReader, RefusesWithTheDottedKey) {
  const std::string source = "src";
  auto read = [&](const char* text, auto step) {
    return error_of([&] {
      const json doc = json::parse(text);
      StrictReader r(doc, "sec", source);
      step(r);
    });
  };
  EXPECT_EQ(read(R"([1])", [](StrictReader&) {}), "sec|must be an object, got an array");
  EXPECT_EQ(read(R"({"a": 1, "b": 2})",
                 [](StrictReader& r) {
                   r.find("a");
                   r.finish();
                 }),
            "sec.b|unknown key");
  EXPECT_EQ(read(R"({"a": "x"})",
                 [](StrictReader& r) {
                   double v = 0.0;
                   r.number("a", v);
                 }),
            "sec.a|must be a number, got a string");
  EXPECT_EQ(read(R"({"a": 2.5})",
                 [](StrictReader& r) {
                   long v = 0;
                   r.integer("a", v, 1, 9);
                 }),
            "sec.a|must be a whole number from 1 to 9 (got 2.5)");
  EXPECT_EQ(read(R"({"a": 18446744073709551615})",
                 [](StrictReader& r) {
                   long v = 0;
                   r.integer("a", v, 1, 9);
                 }),
            "sec.a|must be a whole number from 1 to 9 (got 18446744073709551615)");
  EXPECT_EQ(read(R"({"a": 1})",
                 [](StrictReader& r) {
                   bool v = false;
                   r.boolean("a", v);
                 }),
            "sec.a|must be true or false, got a number");
  // A document built in memory (an override's value) may hold any bytes.
  EXPECT_EQ(error_of([&] {
              const json doc = {{"a", "ok \xff"}};
              StrictReader r(doc, "sec", source);
              std::string v;
              r.string("a", v);
            }),
            "sec.a|is not valid UTF-8 text (byte 4)");
}

TEST(StrictReader, AnotherReasonForANonObjectOrAnUnknownKey) {
  const std::string source = "src";
  EXPECT_EQ(error_of([&] { StrictReader r(json(3), "", source, "a lesson is a JSON object"); }),
            "|a lesson is a JSON object");
  const json doc = json::parse(R"({"text": "t", "zz": 1})");
  EXPECT_EQ(error_of([&] {
              StrictReader r(doc, "steps[0]", source);
              r.find("text");
              r.find("preset");
              r.finish("unknown key (a step takes " + r.asked() + ")");
            }),
            "steps[0].zz|unknown key (a step takes text, preset)");
}

// Lessons read through the same reader: the step's list of keys is the ones it takes.
TEST(StrictReader, LessonsRefuseUnknownKeysBeforeAnythingElse) {
  try {
    lesson_from_json(json::parse(R"({"title": 1, "extra": 2})"), "l.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "l.json: extra: unknown key");
  }
  try {
    lesson_from_json(json::parse(R"({"title": "t", "steps": [{"txt": "a"}]})"), "l.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "l.json: steps[0].txt: unknown key (a step takes text, preset, scenario, set, "
              "run_to_s, highlight, pin, expect, open)");
  }
}

}  // namespace
}  // namespace smarm
