// Runs the Simulator on its own thread. The GUI never touches the simulator: it calls the
// slots below through queued connections (QMetaObject::invokeMethod), which Qt delivers on
// the worker thread between two integration chunks, so every change applies at a step
// boundary from the current simulated time. Samples travel back through a SampleBuffer.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <limits>
#include <memory>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/sim/run_journal.hpp"
#include "core/sim/simulator.hpp"
#include "ui/session/sample_buffer.hpp"

namespace smarm::ui {

/// What the status bar shows; sent after every chunk.
struct WorkerStatus {
  double sim_time_s = 0.0;
  double achieved_factor = 0.0;  ///< Simulated seconds per wall second, recent average.
  double requested_factor = 1.0;
  long solver_steps = 0;
  bool running = false;
  /// How many set_running() calls the worker had taken when it sent this: a status sent
  /// before it took the window's latest Run or Pause does not say whether it runs.
  long running_requests = 0;
};

class SimulationWorker : public QObject {
  Q_OBJECT

 public:
  /// `buffer` must outlive the worker. Throws ScenarioError for an invalid scenario.
  SimulationWorker(const Scenario& scenario, SampleBuffer* buffer, QObject* parent = nullptr);
  ~SimulationWorker() override;

  /// The scenario as the simulator has it now (call on the worker thread, or when stopped).
  const Scenario& scenario() const;
  /// Where the compared controllers' samples go (Compare mode): one buffer each, at most
  /// kMaxCompared − 1, owned by the caller. Call before the thread starts.
  void set_comparison_buffers(std::vector<SampleBuffer*> buffers);

  // Sessions (docs/sessions.md); call on the worker thread (SimulationThread::call).
  /// The run since it started: its first settings and every live change at its time.
  const RunJournal& journal() const { return journal_; }
  /// Whether the run has had more than kMaxLiveChanges changes (the journal stopped there).
  bool journal_full() const { return journal_full_; }
  double time_s() const { return sim_->time_s(); }
  /// The settings now run, with the compare list in Compare mode.
  Scenario settings() const { return current(); }
  /// Starts the journal's run again from t = 0 (`restarted`), paused; false (with the
  /// reason in `refusal` and `rejected`) when its settings are refused. replay_until() then
  /// runs it on.
  bool begin_replay(const RunJournal& journal, QString* refusal = nullptr);
  /// Runs the replayed run to t_s as fast as it can, applying each of its changes when it
  /// reaches the change's time (no `applied`: the window restores the session's markers).
  void replay_until(double t_s);

 public slots:
  void start_timer();  ///< Call once on the worker thread.
  void set_running(bool running);
  void set_speed(double factor);  ///< 0.1× … 100× real time.
  /// Off (the default): running stops at the scenario's duration_s, with `reached_end`.
  void set_run_past_end(bool on) { run_past_end_ = on; }
  /// Running pauses at t_s (a lesson's "run to"), with `stopped_at`; NaN: no such stop.
  void set_stop_at(double t_s) { stop_at_s_ = t_s; }
  void step_once(double dt_s);  ///< Advances by dt_s while paused.
  void reset();
  void run_until(double t_s);  ///< As fast as it can, then pauses (screenshots, tests).
  void load_scenario(const smarm::Scenario& scenario);
  void set_plant_parameters(const smarm::PlantParameters& p);
  void set_reference(const smarm::SignalSpec& reference);
  /// Same type: new gains, the state carries on; another type: a bumpless switch.
  void set_controller(const smarm::ControllerSettings& c);
  void set_actuator(const smarm::ActuatorSettings& a);
  /// Applies the settings of `s` (controller, actuator, plant, reference) live, from the current
  /// time, as one change: one `applied` signal (an undo or redo of the window).
  void apply_settings(const smarm::Scenario& s);
  /// Compare mode: these controllers run beside the scenario's own, each on an identical
  /// plant with the identical reference, in lock step; all restart at t = 0. Empty: back to
  /// one run (the scenario's goes on). `colours`: each entry's colour slot, the scenario's own
  /// first (Scenario::compare_colours; empty or of another length: 0, 1, 2, … in order).
  void set_comparison(const std::vector<smarm::ControllerSettings>& others,
                      const std::vector<int>& colours = {});
  /// A compared controller's settings, live (index into the list of set_comparison()).
  void set_compared_controller(int index, const smarm::ControllerSettings& c);

 signals:
  void status(const smarm::ui::WorkerStatus& status);
  /// The solver failed: the run is paused, the message says when and why.
  void failed(const QString& message);
  /// A change was refused (it names the key); nothing changed.
  void rejected(const QString& message);
  /// The simulator was rebuilt or reset: the GUI should forget the samples it has.
  void restarted(const smarm::Scenario& scenario);
  /// Running reached the scenario's duration and stopped there. `running_requests`: the
  /// set_running() calls taken by then (WorkerStatus::running_requests): a window that has
  /// asked again since knows this stop is overtaken by its later Run or Pause.
  void reached_end(double t_s, long running_requests);
  /// Running reached the time set_stop_at() asked for, and paused there (`running_requests`
  /// as for reached_end).
  void stopped_at(double t_s, long running_requests);
  /// A change was applied (gains, parameters, reference): what the simulator now runs.
  void applied(const smarm::Scenario& scenario, double t_s);
  /// The times of the run's near-grazings so far (docs/model.md §10: Simulator::grazings(),
  /// the first kMaxListedGrazings), s: sent before a status when they changed, and empty when
  /// a new run starts.
  void grazed(const std::vector<double>& times_s);

 private:
  void tick();
  void advance(double target_s);
  void emit_status();
  /// `grazed` when the run's listed grazings are not the ones last sent.
  void emit_grazings();
  /// Pauses and reports a failure (with the simulated time for a solver failure).
  void pause_on(const std::exception& e);
  /// Applies a live change (apply_change) from the current time and journals it; `applied`
  /// unless it is refused (`rejected`). Returns whether the settings changed.
  bool apply(LiveChange change, bool announce = true);
  /// The simulator and companions on `scenario`, at t = 0; false (with `rejected`, and the
  /// reason in `refusal`) if refused.
  bool load(const Scenario& scenario, QString* refusal = nullptr);
  /// A new run starts its journal from the settings now.
  void start_journal();

  /// The settings now run, with the compare list (the scenario's own controller first) in
  /// Compare mode: what `restarted` and `applied` report.
  Scenario current() const;
  /// Whether the comparison stays valid with `candidate`'s settings; emits `rejected` if not.
  bool comparison_accepts(const Scenario& candidate);
  /// Replaces the companions by `others` on `base`, the runs in `colours` (as set_comparison();
  /// nothing changes on failure, `rejected`, and the reason in `refusal` when given).
  bool build_companions(const Scenario& base, const std::vector<ControllerSettings>& others,
                        const std::vector<int>& colours, QString* refusal = nullptr);
  /// Runs the companions up to the main simulator's time, in lock step.
  void advance_companions();
  void restart_companions();

  std::unique_ptr<Simulator> sim_;
  bool run_past_end_ = false;
  double stop_at_s_ = std::numeric_limits<double>::quiet_NaN();
  SampleBuffer* buffer_;
  std::vector<SampleBuffer*> compare_buffers_;
  std::vector<std::unique_ptr<Simulator>> companions_;
  std::vector<int> colours_;  ///< Compare mode: each run's colour slot, the own run's first.
  QTimer* timer_ = nullptr;
  QElapsedTimer wall_;
  double last_wall_s_ = 0.0;
  double speed_ = 1.0;
  bool running_ = false;
  long running_requests_ = 0;  ///< set_running() calls taken.
  std::vector<double> grazings_sent_;
  double achieved_ = 0.0;
  std::vector<Sample> scratch_;
  RunJournal journal_;
  bool journal_full_ = false;
  std::vector<LiveChange> to_replay_;  ///< The changes replay_until() has still to apply.
  std::size_t replayed_ = 0;
};

}  // namespace smarm::ui

Q_DECLARE_METATYPE(smarm::ui::WorkerStatus)
Q_DECLARE_METATYPE(smarm::Scenario)
Q_DECLARE_METATYPE(smarm::ActuatorSettings)
Q_DECLARE_METATYPE(smarm::PlantParameters)
Q_DECLARE_METATYPE(smarm::SignalSpec)
Q_DECLARE_METATYPE(smarm::ControllerSettings)
Q_DECLARE_METATYPE(std::vector<smarm::ControllerSettings>)
Q_DECLARE_METATYPE(std::vector<double>)
