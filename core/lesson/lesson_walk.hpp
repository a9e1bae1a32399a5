// A lesson carried out on the core Simulator step by step as the window carries it out
// (ui/window/lesson_runner.hpp) when nobody touches a control: a step that loads starts a
// new run, its assignments applied before it starts; a step that does not load applies its
// assignments live where the step before left the run; then it runs to its run_to_s. Each
// step's expectations are checked on the samples of the step. This is how a lesson's claims
// are tested without a window (and how a teacher can check a lesson of their own).
#pragma once

#include <vector>

#include "core/lesson/lesson.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

struct LessonStepRun {
  double from_s = 0.0;  ///< Where the step took the run from …
  double to_s = 0.0;    ///< … and to.
  /// The run's samples of the step: t in [from_s, to_s], the last at or before to_s.
  std::vector<Sample> samples;
  std::vector<Expectation::Outcome> outcomes;  ///< One per expectation, in order.
};

/// Carries out every step of `lesson` (throws ScenarioError or SolverError as the run
/// would fail in the window).
std::vector<LessonStepRun> walk_lesson(const Lesson& lesson);

}  // namespace smarm
