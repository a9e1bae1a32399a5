// Help ▸ Lessons, a step at a time (docs/lessons.md): the lesson open, the step it is at, and
// carrying a step out on the simulation: pinning the run so far, loading the step's run,
// applying its settings, running to where it stops, and checking its claims there. Going
// back rebuilds the step's end from its run's start. A lesson's own settings are not the
// user's edits: they do not mark the scenario modified.
#pragma once

#include <QObject>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/lesson/lesson.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/run_history.hpp"

class QDockWidget;

namespace smarm::ui {

class LessonPanel;
class ScenarioFile;
class SimulationThread;

class LessonRunner : public QObject {
  Q_OBJECT

 public:
  /// Steps run on `sim`, from `current` (the settings the simulation runs now, kept up to
  /// date by the window); what a lesson loads or sets counts as `file`'s saved settings;
  /// `history` gives the run with every sample the simulation has made (drained).
  /// `panel` shows the steps in `dock`, and its Next, Back and Close step.
  LessonRunner(SimulationThread& sim, const Scenario& current, ScenarioFile& file,
               std::function<const RunHistory&()> history, LessonPanel* panel, QDockWidget* dock,
               QObject* parent = nullptr);

  /// The lessons that come with the workbench, from the program's resources.
  static std::vector<Lesson> builtin();

  /// Shows the lesson and carries out its first step.
  void open(const Lesson& lesson);
  /// The next step, from where the simulation is now.
  void next();
  /// The step before, rebuilt as fast as it runs from the start of its run.
  void back();
  /// Closes the lesson: no highlight, no stop time.
  void close();
  /// The simulation paused at t_s where a step asked it to: the step's claims are checked.
  void reached(double t_s);

  const std::optional<Lesson>& lesson() const { return lesson_; }
  std::size_t step() const { return step_; }
  /// The step's claims as they came out at its end (empty until then).
  const std::vector<Expectation::Outcome>& outcomes() const { return outcomes_; }

 signals:
  /// A step begins: the simulation pauses (and what the step before said is done).
  void step_started();
  /// A step that runs to a time: the simulation runs (and pauses there on its own).
  void run_requested();
  /// The control of a scenario key to mark (nothing: none, and no tab to show).
  void highlight_requested(const std::optional<std::string>& key);
  /// A step that pins: the run so far becomes an overlay (the earlier ones go).
  void pin_requested();
  /// Back to before a step that pinned: its overlay goes.
  void unpin_requested();
  /// The step opens a window: "model" (Help ▸ Model).
  void open_requested(const std::string& window);
  /// The step's settings were refused: nothing of it was carried out.
  void refused(const QString& message);

 private:
  /// Carries out step i: from the current state when `live`, else rebuilt from its run's start.
  void enter(std::size_t i, bool live);
  /// The step's claims on the run as it is now.
  void check();
  void load(const Scenario& s);
  void apply(const Scenario& s, const std::vector<std::string>& set);

  SimulationThread& sim_;
  const Scenario& current_;
  ScenarioFile& file_;
  std::function<const RunHistory&()> history_;
  LessonPanel* panel_;
  QDockWidget* dock_;
  std::optional<Lesson> lesson_;
  std::size_t step_ = 0;
  unsigned entered_ = 0;  ///< Counts steps entered: a check queued for an older one is dropped.
  std::vector<Expectation::Outcome> outcomes_;
};

}  // namespace smarm::ui
