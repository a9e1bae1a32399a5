// Lessons (docs/lessons.md): a title and steps a teacher walks through with Next and Back.
// Each step has text (HTML: the paper's equations with sub- and superscripts) and may load a
// preset or a scenario, set keys of the scenario live, run to a time and pause there, and
// highlight one control. A lesson is a JSON file; the built-in ones are in resources/lessons.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scenario.hpp"

namespace smarm {

struct LessonStep {
  std::string text;                      ///< HTML.
  std::optional<std::string> preset;     ///< Loads this preset (a new run) …
  std::optional<Scenario> scenario;      ///< … or this scenario.
  std::vector<std::string> set;          ///< "KEY=VALUE" assignments, applied live, in order.
  std::optional<double> run_to_s;        ///< Runs (at the chosen speed) to this time, pauses.
  std::optional<std::string> highlight;  ///< A scenario key whose control is marked.
};

struct Lesson {
  std::string title;
  std::string summary;
  std::vector<LessonStep> steps;
};

/// Reads and checks a lesson: every key known, a preset that exists, assignments that apply
/// to the scenario the step runs, times within it. Throws ScenarioError naming the step and
/// key ("lesson.json: steps[2].set[0]: …").
Lesson lesson_from_json(const nlohmann::json& doc, const std::string& source);
Lesson load_lesson_file(const std::filesystem::path& path);

/// The scenario `base` with a step's assignments applied (throws ScenarioError).
Scenario apply_assignments(const Scenario& base, const std::vector<std::string>& set,
                           const std::string& where);

}  // namespace smarm
