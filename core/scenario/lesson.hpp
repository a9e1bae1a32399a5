// Lessons (docs/lessons.md): a title and steps a teacher walks through with Next and Back.
// Each step has text (HTML: the paper's equations with sub- and superscripts) and may load a
// preset or a scenario, set keys of the scenario live, run to a time and pause there, and
// highlight one control. A lesson is a JSON file, or Markdown with a front matter (the
// steps' text then is Markdown); the built-in ones are in resources/lessons.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scenario/scenario.hpp"

namespace smarm {

struct LessonStep {
  std::string text;                      ///< HTML.
  std::optional<std::string> preset;     ///< Loads this preset (a new run) …
  std::optional<Scenario> scenario;      ///< … or this scenario.
  std::vector<std::string> set;          ///< "KEY=VALUE" assignments, applied live, in order.
  std::optional<double> run_to_s;        ///< Runs (at the chosen speed) to this time, pauses.
  std::optional<std::string> highlight;  ///< A scenario key whose control is marked.
  std::optional<std::string> open;       ///< A window to open: "model" (Help ▸ Model).
};

struct Lesson {
  std::string title;
  std::string summary;
  std::vector<LessonStep> steps;
  bool markdown = false;  ///< The steps' text is Markdown (inline HTML allowed), not HTML.
};

/// Reads and checks a lesson: every key known, a preset that exists, assignments that apply
/// to the scenario the step runs, times within it. Throws ScenarioError naming the step and
/// key ("lesson.json: steps[2].set[0]: …").
Lesson lesson_from_json(const nlohmann::json& doc, const std::string& source);
/// Reads a Markdown lesson (docs/lessons.md): a front matter of `title:` and `summary:`
/// between `---` lines, then steps separated by `---` lines, each opening with `key: value`
/// lines (preset, scenario, set, run_to_s, highlight) before its text. A `scenario:` names
/// a scenario file, relative to `folder`. Checked as lesson_from_json() checks; a malformed
/// line is named by its number ("lesson.md:7: …").
Lesson lesson_from_markdown(const std::string& text, const std::string& source,
                            const std::filesystem::path& folder = {});
/// A .md file is read as Markdown, anything else as JSON.
Lesson load_lesson_file(const std::filesystem::path& path);

/// The scenario `base` with a step's assignments applied (throws ScenarioError).
Scenario apply_assignments(const Scenario& base, const std::vector<std::string>& set,
                           const std::string& where);

}  // namespace smarm
