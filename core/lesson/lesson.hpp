// Lessons (docs/lessons.md): a title and steps a teacher walks through with Next and Back.
// Each step has text (HTML: the paper's equations with sub- and superscripts) and may load a
// preset or a scenario, set keys of the scenario live, run to a time and pause there,
// highlight one control, pin the run so far as an overlay, and make claims about the run
// at its end (expectations) that the panel checks. A lesson is a JSON file, or Markdown with
// a front matter (the steps' text then is Markdown); the built-in ones are in
// resources/lessons.
//
// A lesson is untrusted input (teachers share them): everything about it is bounded, so that
// opening any lesson that is accepted takes well under a second, and every refusal is one
// line naming the file, the step or line, and the key, quoting at most a few dozen
// characters.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/lesson/lesson_expectation.hpp"
#include "core/scenario/scenario.hpp"

namespace smarm {

/// What a lesson may hold, at most (a refusal names the limit).
inline constexpr std::size_t kMaxLessonBytes = 1u << 20;          ///< The lesson file.
inline constexpr std::size_t kMaxLessonSteps = 100;               ///< Steps.
inline constexpr std::size_t kMaxLessonTitleBytes = 200;          ///< The title.
inline constexpr std::size_t kMaxLessonSummaryBytes = 1000;       ///< The summary.
inline constexpr std::size_t kMaxStepAssignments = 32;            ///< `set` entries of a step.
inline constexpr std::size_t kMaxStepExpectations = 8;            ///< `expect` entries.
inline constexpr std::size_t kMaxLessonScenarioBytes = 2u << 20;  ///< Scenario files, in all.

struct LessonStep {
  std::string text;                      ///< As written: HTML, or Markdown in a Markdown lesson.
  std::string html;                      ///< The text as shown: checked HTML (lesson_text.hpp).
  std::optional<std::string> preset;     ///< Loads this preset (a new run) …
  std::optional<Scenario> scenario;      ///< … or this scenario.
  std::vector<std::string> set;          ///< "KEY=VALUE" assignments, applied live, in order.
  std::optional<double> run_to_s;        ///< Runs (at the chosen speed) to this time, pauses.
  std::optional<std::string> highlight;  ///< A scenario key whose control is marked.
  bool pin = false;                 ///< First pins the run so far as an overlay (the window's Pin).
  std::vector<Expectation> expect;  ///< Claims about the run where the step ends.
  std::optional<std::string> open;  ///< A window to open: "model" (Help ▸ Model).

  bool loads() const { return preset || scenario; }
  bool operator==(const LessonStep&) const = default;
};

struct Lesson {
  std::string title;
  std::string summary;
  std::vector<LessonStep> steps;
  bool markdown = false;  ///< The steps' text is Markdown (inline HTML allowed), not HTML.
  /// Where its images are: the file's folder ("" for text not read from a file, whose images
  /// are never shown; ":/lessons" for the built-in ones).
  std::string folder;
};

/// Reads and checks a lesson: every key known, a preset that exists, assignments that apply
/// to the scenario the step runs, times within it, expectations that parse and name columns
/// the step's run has, a text within the limits. Throws ScenarioError naming the step and
/// key ("lesson.json: steps[2].set[0]: …"). The steps' text is HTML, or Markdown when
/// `markdown` (a Markdown lesson's steps, read into JSON by lesson_from_markdown()).
Lesson lesson_from_json(const nlohmann::json& doc, const std::string& source,
                        bool markdown = false);
/// Reads a Markdown lesson (docs/lessons.md): an optional UTF-8 byte order mark, a front
/// matter of `title:` and `summary:` between `---` lines, then steps separated by `---`
/// lines, each opening with `key: value` lines (preset, scenario, set, run_to_s, highlight,
/// pin, expect, open) before its text. A `scenario:` names a scenario file, relative to
/// `folder`. Checked as lesson_from_json() checks; a malformed line is named by its number
/// ("lesson.md:7: …").
Lesson lesson_from_markdown(const std::string& text, const std::string& source,
                            const std::filesystem::path& folder = {});
/// Reads a lesson file: a regular file (a pipe or a device is refused before anything is
/// read) of at most kMaxLessonBytes; a .md file as Markdown, anything else as JSON. The
/// lesson's folder is the file's.
Lesson load_lesson_file(const std::filesystem::path& path);

/// The lesson as a JSON lesson: lesson_from_json() of it has the same steps (a Markdown
/// lesson's text stays Markdown, so only the steps compare equal).
nlohmann::json lesson_to_json(const Lesson& lesson);

/// The scenario `base` with a step's assignments applied (throws ScenarioError).
Scenario apply_assignments(const Scenario& base, const std::vector<std::string>& set,
                           const std::string& where);

/// The times step i takes the run from and to (s): from 0 when it loads, else from where the
/// step before left it; to its run_to_s, or where it started.
std::pair<double, double> step_span(const Lesson& lesson, std::size_t i);

/// The keys a step may highlight on the run `running`: "controller." and each parameter of
/// its controller, the voltage limits, the ambient temperature, latent heat, the reference.
std::vector<std::string> highlight_keys(const Scenario& running);

}  // namespace smarm
