// Lessons (docs/lessons.md): the built-in ones read and check, and a bad lesson is refused
// with the step and key that is wrong.
#include "core/lesson/lesson.hpp"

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
            "run_to_s, highlight, pin, expect, open)");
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

std::string markdown_error_of(const std::string& text) {
  try {
    lesson_from_markdown(text, "l.md");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

// The Markdown form reads to what the same lesson in JSON reads to, with its text kept
// as Markdown.
TEST(Lesson, AMarkdownLessonReadsAsItsJson) {
  const Lesson md = lesson_from_markdown(R"(---
title: A step
summary: The limit cycle
---

preset: step

The **step**, with M<sub>s</sub>.

Two paragraphs.
---
set: controller.K=5
set: controller.alpha=1
highlight: controller.K
run_to_s: 30

Note: gentler gains.
)",
                                         "l.md");
  const Lesson js =
      lesson_from_json(json::parse(R"({"title": "A step", "summary": "The limit cycle",
      "steps": [{"preset": "step", "text": "The **step**, with M<sub>s</sub>.\n\nTwo paragraphs."},
                {"set": ["controller.K=5", "controller.alpha=1"], "highlight": "controller.K",
                 "run_to_s": 30, "text": "Note: gentler gains."}]})"),
                       "l.json");
  EXPECT_TRUE(md.markdown);
  EXPECT_FALSE(js.markdown);
  EXPECT_EQ(md.title, js.title);
  EXPECT_EQ(md.summary, js.summary);
  ASSERT_EQ(md.steps.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(md.steps[i].text, js.steps[i].text) << i;
    EXPECT_EQ(md.steps[i].preset, js.steps[i].preset) << i;
    EXPECT_EQ(md.steps[i].set, js.steps[i].set) << i;
    EXPECT_EQ(md.steps[i].run_to_s, js.steps[i].run_to_s) << i;
    EXPECT_EQ(md.steps[i].highlight, js.steps[i].highlight) << i;
  }
}

TEST(Lesson, ABadMarkdownLessonNamesTheLine) {
  EXPECT_EQ(markdown_error_of("title: t\n"),
            "l.md:1: a Markdown lesson opens with a front matter: a line ---, title: …, a line "
            "---");
  EXPECT_EQ(markdown_error_of("---\ntitle: t\n"),
            "l.md:2: the front matter has no closing --- line");
  EXPECT_EQ(markdown_error_of("---\ntitle: t\nauthor: me\n---\n"),
            "l.md:3: the front matter takes title: and summary: lines, not \"author: me\"");
  EXPECT_EQ(markdown_error_of("---\ntitle: t\n---\npreset: step\nrun_to_s: soon\n\nx\n"),
            "l.md:5: run_to_s: \"soon\" is not seconds");
  EXPECT_EQ(markdown_error_of("---\ntitle: t\n---\npreset: step\npreset: step\n\nx\n"),
            "l.md:5: preset: given twice in the step");
  EXPECT_EQ(markdown_error_of("---\ntitle: t\n---\npreset: step\n---\n"),
            "l.md:4: a step needs text after its key lines");
  // The checks of the JSON form apply, naming the step.
  EXPECT_EQ(markdown_error_of("---\ntitle: t\n---\nSome text.\n"),
            "l.md: steps[0]: the first step must load a preset or a scenario");
  EXPECT_NE(markdown_error_of("---\ntitle: t\n---\nscenario: /nonexistent.json\n\nx\n")
                .find("l.md:4: scenario: "),
            std::string::npos);
}

// A step can open Help ▸ Model (docs/lessons.md), and only that: any other window or value
// is refused naming the step and the key.
TEST(Lesson, AStepCanOpenTheModel) {
  const Lesson js =
      lesson_from_json(json::parse(R"({"title": "t", "steps": [{"preset": "step", "text": "x"},
                                              {"open": "model", "text": "y"}]})"),
                       "l.json");
  EXPECT_FALSE(js.steps[0].open.has_value());
  EXPECT_EQ(js.steps[1].open, "model");
  const Lesson md =
      lesson_from_markdown("---\ntitle: t\n---\npreset: step\nopen: model\n\nx\n", "l.md");
  EXPECT_EQ(md.steps[0].open, "model");
  EXPECT_EQ(
      error_of(R"({"title": "t", "steps": [{"preset": "step", "open": "plots", "text": "x"}]})"),
      "l.json: steps[0].open: must be \"model\" (Help ▸ Model)");
  EXPECT_EQ(error_of(R"({"title": "t", "steps": [{"preset": "step", "open": true, "text": "x"}]})"),
            "l.json: steps[0].open: must be \"model\" (Help ▸ Model)");
  EXPECT_EQ(markdown_error_of("---\ntitle: t\n---\npreset: step\nopen: Model\n\nx\n"),
            "l.md: steps[0].open: must be \"model\" (Help ▸ Model)");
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
