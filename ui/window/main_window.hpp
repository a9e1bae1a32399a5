// The workbench window: the 3D arm and the hysteresis plot, the stacked live plots, the
// control dock, a toolbar to run, pause, step, reset and set the speed, and a status bar.
// The window lays out its parts and wires them together; each job is a class of its own
// (docs/architecture.md, "The window's parts").
#pragma once

#include <QMainWindow>
#include <memory>
#include <optional>

#include "core/lesson/lesson.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/run_history.hpp"
#include "core/study/compare.hpp"
#include "ui/media/recorder.hpp"
#include "ui/media/recording_control.hpp"
#include "ui/plots/figure.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/session/change_log.hpp"
#include "ui/session/pinned_runs.hpp"
#include "ui/session/run_histories.hpp"
#include "ui/session/scenario_file.hpp"
#include "ui/session/settings_undo.hpp"
#include "ui/session/simulation_thread.hpp"
#include "ui/window/help_text.hpp"
#include "ui/window/lesson_runner.hpp"
#include "ui/window/replay_view.hpp"
#include "ui/window/run_readouts.hpp"
#include "ui/window/run_state.hpp"
#include "ui/window/run_toolbar.hpp"
#include "ui/window/settings_dock.hpp"
#include "ui/window/window_menus.hpp"

class QSplitter;
class QTimer;

namespace smarm {
struct Session;
}

namespace smarm::ui {

class ArmView;
class CompareDock;
class CompareView;
class ControlDock;
class FileCommands;
class HistoryScrubber;
class LessonPanel;
class ModelView;
class ParameterEditor;
class Presentation;
class RigControl;
class RunExport;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// How a window opens.
  struct StartUp {
    bool running = true;  ///< Running from the start (else paused at t = 0).
    /// The last window's size, layout and presentation (View ▸ Show, text size) put back, and
    /// this one's kept when it closes (docs/sessions.md). False for the headless --screenshot and
    /// --record, whose pictures must neither depend on the last interactive window nor change the
    /// next one's.
    bool remembered_layout = true;
  };
  /// Opens on the scenario, running unless `start_running` is false.
  explicit MainWindow(const Scenario& scenario, bool start_running = true,
                      QWidget* parent = nullptr);
  MainWindow(const Scenario& scenario, StartUp start_up, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Runs the simulation to t_s as fast as it can (blocking), pauses, and draws the result.
  void run_until(double t_s);
  /// The whole window as a picture, with the 3D view's overlay.
  QImage render_window();
  /// A part of the window as a picture (what a recording shows).
  QImage render_part(RecordPart part);
  /// Whether that part is on screen (View ▸ Show can hide the 3D view or the plots).
  bool shows(RecordPart part) const;

  // Recordings (docs/recording.md): File ▸ Record video, the toolbar's Record.
  /// Starts recording; false with the reason (nothing started) when it cannot.
  bool start_recording(const RecordingRequest& request, QString* error = nullptr);
  /// Stops and saves; false with the reason (no file left) when it cannot.
  bool stop_recording(QString* error = nullptr);
  bool recording() const { return recording_->active(); }
  QAction* record_action() const { return recording_->action(); }
  /// Moves everything the simulation has produced into the plots and the 3D view now.
  void drain_samples();

  // For tests and scripting.
  const Scenario& scenario() const { return scenario_; }
  const RunHistory& history() const { return runs_.own(); }
  ControlDock* control_dock() const { return settings_->controls(); }
  CompareDock* compare_dock() const { return settings_->compare(); }
  QAction* compare_action() const { return menus_->compare(); }
  ParameterEditor* parameter_editor() const { return settings_->parameters(); }
  PlotPanel* plot_panel() const { return plots_; }
  ArmView* arm_view() const { return arm_; }
  QAction* run_action() const { return toolbar_->run(); }
  QAction* reset_action() const { return toolbar_->reset(); }
  QAction* run_past_end_action() const { return menus_->run_past_end(); }
  bool running() const { return run_->running(); }
  const WorkerStatus& status() const { return run_->status(); }
  /// The simulation's worker (on its own thread; its signals reach the window queued).
  SimulationWorker* worker() const { return sim_.worker(); }
  double frames_per_second() const { return readouts_->frames_per_second(); }
  /// Why the simulation last paused on a failure (solver, memory); empty when it has not
  /// since the run started.
  const QString& last_failure() const { return failure_; }
  /// Sizes and places the window inside `available` (a screen's available geometry).
  void fit_to(const QRect& available);
  /// View ▸ Show and Text and line size: "both", "plots" or "scene", and a text scale 1 … 2.5
  /// (remembered, unless the window opened without the remembered layout).
  void set_presentation(const QString& parts, double text_scale);
  const QString& shown_parts() const { return shown_parts_; }
  double text_scale() const;
  /// View ▸ Show settings (F9): the settings dock, which collapses at large text.
  QAction* show_settings_action() const;
  /// Sets the speed factor as the toolbar slider would.
  void set_speed(double factor);
  /// From now on the window looks as it does while running at `factor`× (the toolbar's
  /// Pause, the status bar's speed) though run_until() drives it: a headless recording shows
  /// a running workbench, not a paused one.
  void show_as_running(double factor);
  void set_plot_window(double seconds);
  /// The run's live changes as marked on the plots ("K 10 → 5" at t).
  const std::vector<ChangeMarker>& change_markers() const { return changes_.markers(); }
  /// Number of changes the simulation has applied since start (tests wait on it).
  int applied_changes() const { return applied_changes_; }
  /// Number of times the simulation restarted (reset, opened scenario).
  int restarts() const { return restarts_; }

  // Files. Each returns false with the reason in `error` (and changes nothing) on failure.
  bool open_scenario(const QString& path, QString* error = nullptr);
  bool save_scenario(const QString& path, QString* error = nullptr);
  /// The run (or only the visible time range) with the scenario beside it (OUT.scenario.json).
  bool export_csv(const QString& path, bool visible_only, QString* error = nullptr);
  bool export_figure(const QString& path, const FigureOptions& options, QString* error = nullptr);
  /// The whole run in options.layout: the same pixels as `smarm run --layout … --size …`.
  bool export_run_figure(const QString& path, const FigureOptions& options,
                         QString* error = nullptr);
  /// The scenario differs from the one last opened or saved.
  bool modified() const;

  // Sessions (docs/sessions.md): File ▸ Save session… and Open session….
  /// Writes the scenario and the run so far (its live changes at their times, markers,
  /// pinned runs, compare list, view) into one file, whole or not at all.
  bool save_session(const QString& path, QString* error = nullptr);
  /// Re-simulates a session's run to its saved time (blocking) and shows it there, paused,
  /// as it was shown: Run continues it exactly. On a refusal nothing changes.
  bool open_session(const QString& path, QString* error = nullptr);
  /// Simulation ▸ Pause at…: the run pauses at t_s rounded to the output grid (its sample
  /// there is the last drawn). False with the reason when that is not after the run's time.
  bool pause_at(double t_s, QString* error = nullptr);
  /// The time Pause at… asked for and the run has not reached yet.
  std::optional<double> pause_requested() const { return run_->pause_requested(); }
  const PinnedRuns& pinned() const { return pinned_; }
  const QString& current_file() const;

  // History: scrub through the run so far, replay a log, pin runs as overlays.
  void scrub_to(double t_s);
  void resume_live();
  std::optional<double> cursor() const { return cursor_; }
  bool open_replay(const QString& csv_path, QString* error = nullptr);
  /// Shows `log` as a replay, paused at its start (with the model fitted to it beside it,
  /// File ▸ Fit to a log…); Run goes back to the simulation.
  void show_replay(ReplayLog log);
  /// The model fitted to the log shown; null when none.
  std::shared_ptr<const RunHistory> fitted_run() const { return runs_.fitted(); }
  void set_replay_playing(bool playing);
  bool replaying() const { return replay_->active(); }
  void pin_overlay();
  void clear_overlays();

  // Compare mode (docs/model.md §4.5): the scenario's controller and up to three others in
  // lock step, each on its own identical plant; adding, removing, starting or stopping
  // restarts every run at t = 0.
  bool comparing() const { return scenario_.compare.size() >= kMinCompared; }
  /// Starts comparing the scenario's controller with `others` (empty: stop comparing), each
  /// entry in its colour slot of `colours`, the scenario's own first (empty: in order).
  void set_comparison(const std::vector<ControllerSettings>& others,
                      const std::vector<int>& colours = {});
  /// The run of controller i + 2 of the comparison (i < compare list size − 1).
  const RunHistory& compared_history(std::size_t i) const { return runs_.companion(i); }

  // A rig in the loop (docs/rig.md): Rig ▸ Connect…, its run on the rig beside the model.
  /// The Rig menu's commands, its status and its last stop's reason.
  RigControl* rig() const { return rig_; }
  /// The plots and the 3D view show a rig's run (measured, model, their difference), live
  /// while connected and after it stopped, until Run goes back to the simulation.
  bool showing_rig() const { return runs_.showing_rig(); }
  /// The rig's model twin and measured − model (null while no rig's run is shown).
  std::shared_ptr<const RunHistory> rig_model() const { return runs_.fitted(); }
  std::shared_ptr<const RunHistory> rig_difference() const { return runs_.difference(); }

  /// Help ▸ Keyboard shortcuts: every menu action's, from the menus.
  QString shortcuts_text() const;
  /// Help ▸ Model (docs/model.md §3.7): opens the equations with their present values, or
  /// brings them to the front.
  void show_model();
  ModelView* model_view() const { return model_view_; }
  QAction* model_action() const { return menus_->model(); }

  // Lessons (docs/lessons.md): Help ▸ Lessons, a step at a time.
  void open_lesson(const Lesson& lesson);
  void lesson_next();
  void lesson_back();
  void close_lesson();
  const std::optional<Lesson>& lesson() const { return lessons_->lesson(); }
  std::size_t lesson_step() const { return lessons_->step(); }
  LessonPanel* lesson_panel() const { return lesson_panel_; }
  /// The claims of the lesson's step as they came out at its end (empty until then).
  const std::vector<Expectation::Outcome>& lesson_checks() const { return lessons_->outcomes(); }
  /// The built-in lessons, from the program's resources.
  static std::vector<Lesson> builtin_lessons();

  /// Undoes the last change of settings (gains, reference, plant, controller) or the last
  /// preset or scenario opened (which restarts the run on the settings before it).
  void undo();
  void redo();
  bool can_undo() const;

 public slots:
  void set_running(bool running);
  void reset_run();
  void load_preset(const QString& name);

 private:
  void build_layout();
  /// The toolbar, the menus and the status bar.
  void build_bars();
  /// The settings dock's edits go to the simulation (SettingsRequests) and its limits to the
  /// plots and the arm.
  void wire_settings();
  /// The simulation's reports come to the window.
  void wire_simulation();
  void on_frame();
  void on_restarted(const Scenario& s);
  void on_applied(const Scenario& s, double t_s);
  void on_failed(const QString& message);
  void on_rejected(const QString& message);
  void show_scenario(const Scenario& s);
  /// The plots draw the runs of the compare list; entering Compare mode shows its tab.
  void update_compared_plots();
  void update_title();
  void update_arm();
  void update_scrubber();
  void leave_replay();
  /// The Rig menu and its reports (main_window_rig.cpp).
  void build_rig();
  /// A run on the rig started: the simulation pauses, the plots and the arm show the rig.
  void on_rig_started();
  /// The run on the rig ended (`alert`: why, when it stopped by itself).
  void on_rig_ended(const QString& alert);
  /// Back from a rig's run to the simulation's.
  void leave_rig();
  /// The session of the run now (the journal and time from the worker); throws
  /// std::runtime_error when the run cannot be saved as one.
  Session session();
  /// Shows an opened session's run, re-simulated and now at `now`'s settings, as it was.
  void show_session(const Session& s, const Scenario& now);
  /// The change markers of the run shown: the simulation's, or the replayed log's.
  const std::vector<ChangeMarker>& shown_changes() const;
  void closeEvent(QCloseEvent* e) override;

  Scenario scenario_;  ///< The settings the simulation runs, as it last reported them.
  SimulationThread sim_;
  RunHistories runs_;
  QString failure_;  ///< The last failure of the running simulation, if any.
  int applied_changes_ = 0;
  int restarts_ = 0;
  ScenarioFile* file_ = nullptr;  ///< Where the settings came from or went to.
  SettingsUndo* undo_ = nullptr;  ///< Undo and redo of applied changes.
  ChangeLog changes_;             ///< The run's live changes, marked on the plots.
  std::vector<double> grazings_;  ///< The run's near-grazings' times, s, marked on the plots.
  PinnedRuns pinned_;
  std::optional<double> cursor_;  ///< The time looked back at (nothing: live).
  QString shown_parts_ = "both";
  bool remembered_layout_ = true;

  ArmView* arm_ = nullptr;
  PlotPanel* plots_ = nullptr;
  QWidget* scene_side_ = nullptr;  ///< The 3D view and the X–Y plot.
  QWidget* plot_side_ = nullptr;   ///< The time plots and the history.
  QSplitter* centre_ = nullptr;    ///< The scene side beside the plot side.
  HistoryScrubber* scrubber_ = nullptr;
  SettingsDock* settings_ = nullptr;
  Presentation* presentation_ = nullptr;  ///< The text size, and the layout that follows it.
  LessonPanel* lesson_panel_ = nullptr;
  LessonRunner* lessons_ = nullptr;
  ModelView* model_view_ = nullptr;
  RecordingControl* recording_ = nullptr;
  RunToolbar* toolbar_ = nullptr;
  WindowMenus* menus_ = nullptr;
  std::unique_ptr<RunReadouts> readouts_;
  std::unique_ptr<RunState> run_;  ///< Run and Pause, and where the worker stopped.
  std::unique_ptr<FileCommands> files_;
  std::unique_ptr<RunExport> export_;
  std::unique_ptr<ReplayView> replay_;  ///< The CSV log being replayed, if any.
  std::unique_ptr<CompareView> compare_view_;
  RigControl* rig_ = nullptr;
  QTimer* frame_timer_ = nullptr;
};

}  // namespace smarm::ui
