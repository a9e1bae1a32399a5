// Lessons (docs/lessons.md): the built-in ones read and check, and a bad lesson is refused
// with the step and key that is wrong.
#include "core/lesson.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

namespace smarm {
namespace {

using nlohmann::json;

std::string error_of(const std::string& text) {
  try {
    lesson_from_json(json::parse(text), "l.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Lesson, TheBuiltInLessonsReadAndCheck) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SMARM_LESSONS_DIR)) {
    const Lesson l = load_lesson_file(entry.path());
    EXPECT_FALSE(l.title.empty()) << entry.path();
    EXPECT_GE(l.steps.size(), 3u) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(Lesson, ABadLessonNamesTheStepAndTheKey) {
  EXPECT_EQ(error_of(R"({"title": "t", "steps": []})"),
            "l.json: steps: a list of at least one step is required");
  EXPECT_EQ(error_of(R"({"title": "t", "steps": [{"text": "x"}]})"),
            "l.json: steps[0]: the first step must load a preset or a scenario");
  EXPECT_EQ(error_of(R"({"title": "t", "steps": [{"text": "x", "preset": "step", "wait": 1}]})"),
            "l.json: steps[0].wait: unknown key (a step takes text, preset, scenario, set, "
            "run_to_s, highlight)");
  EXPECT_NE(error_of(R"({"title": "t", "steps": [{"text": "x", "preset": "nope"}]})")
                .find("steps[0].preset"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"title": "t", "steps": [{"text": "x", "preset": "step",
                          "set": ["controller.KK=1"]}]})")
                .find("controller.KK"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"title": "t", "steps": [{"text": "x", "preset": "step", "run_to_s": 30},
                                                  {"text": "y", "run_to_s": 20}]})"),
            "l.json: steps[1].run_to_s: must be later than the step before leaves the run (30 s) "
            "and within it (60 s)");
}

TEST(Lesson, AssignmentsApplyInOrder) {
  const Lesson l =
      lesson_from_json(json::parse(R"({"title": "t", "steps": [{"text": "x", "preset": "step",
                      "set": ["controller.K=5", "controller.K=6", "plant.T_amb_C=30"]}]})"),
                       "l.json");
  Scenario s = apply_assignments(Scenario{}, l.steps[0].set, "here");
  EXPECT_EQ(s.controller["K"], 6.0);
  EXPECT_EQ(s.plant.T_amb_C, 30.0);
}

}  // namespace
}  // namespace smarm
