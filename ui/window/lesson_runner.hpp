// Help ▸ Lessons, a step at a time (docs/lessons.md): the lesson open, the step it is at, and
// carrying a step out on the simulation: loading the step's run, applying its settings,
// running to where it stops. Going back rebuilds the step's end from its run's start.
#pragma once

#include <QObject>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/lesson.hpp"
#include "core/scenario/scenario.hpp"

class QDockWidget;

namespace smarm::ui {

class LessonPanel;
class SimulationThread;

class LessonRunner : public QObject {
  Q_OBJECT

 public:
  /// Steps run on `sim`, from `current` (the settings the simulation runs now, kept up to
  /// date by the window); `panel` shows them in `dock`, and its Next, Back and Close step.
  LessonRunner(SimulationThread& sim, const Scenario& current, LessonPanel* panel,
               QDockWidget* dock, QObject* parent = nullptr);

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

  const std::optional<Lesson>& lesson() const { return lesson_; }
  std::size_t step() const { return step_; }

 signals:
  /// A step begins: the simulation pauses (and what the step before said is done).
  void step_started();
  /// A step that runs to a time: the simulation runs (and pauses there on its own).
  void run_requested();
  /// The control of a scenario key to mark (nothing: none, and no tab to show).
  void highlight_requested(const std::optional<std::string>& key);
  /// The step opens a window: "model" (Help ▸ Model).
  void open_requested(const std::string& window);
  /// The step's settings were refused: nothing of it was carried out.
  void refused(const QString& message);

 private:
  /// Carries out step i: from the current state when `live`, else rebuilt from its run's start.
  void enter(std::size_t i, bool live);

  SimulationThread& sim_;
  const Scenario& current_;
  LessonPanel* panel_;
  QDockWidget* dock_;
  std::optional<Lesson> lesson_;
  std::size_t step_ = 0;
};

}  // namespace smarm::ui
