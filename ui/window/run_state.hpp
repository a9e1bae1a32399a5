// Whether the run runs, as the window shows it: the Run and Pause the window asks of the
// simulation's worker, the worker's status, and its reports of where it stopped (Simulation ▸
// Pause at…, a lesson step's end, the scenario's duration), shown on the toolbar, in the
// status bar's readouts and on its message line.
#pragma once

#include <QObject>
#include <QString>
#include <optional>

#include "ui/session/simulation_worker.hpp"

class QStatusBar;

namespace smarm::ui {

class RunReadouts;
class RunToolbar;
class SimulationThread;

class RunState : public QObject {
  Q_OBJECT

 public:
  /// What it asks and where it shows it (all must outlive it).
  struct Parts {
    SimulationThread& sim;
    RunToolbar& toolbar;
    RunReadouts& readouts;
    QStatusBar& status_bar;
  };
  /// Listens to the worker's status, stopped_at and reached_end reports.
  explicit RunState(Parts parts, QObject* parent = nullptr);

  /// Asks the worker to run or pause; the toolbar shows it at once.
  void set_running(bool running);
  /// Whether the run runs: as the window last asked, until the worker reports a stop.
  bool running() const { return status_.running; }
  /// The worker's latest status, running as running() says.
  const WorkerStatus& status() const { return status_; }
  /// From now on the toolbar and the readouts show the run running at `factor`× whatever it
  /// does (a headless recording driven by MainWindow::run_until()).
  void show_as_running(double factor);
  /// The worker pauses at t_s rounded to the output grid of `output_rate_hz`, so that the
  /// sample there is the last drawn. False with the reason (nothing asked) when that time is
  /// not a number of seconds after the run's time now.
  bool pause_at(double t_s, double output_rate_hz, QString* error = nullptr);
  /// The time pause_at() asked for and the run has not reached yet.
  std::optional<double> pause_requested() const { return pause_at_; }
  /// A new run has started: it has reached neither its end nor a pause, and a message line
  /// saying so is cleared.
  void restarted();

 signals:
  /// The worker paused at t_s, s, where it was asked to stop (Pause at… or a lesson step's
  /// end), and no Run or Pause asked since has overtaken it. Emitted before the status line
  /// says where it paused.
  void stopped_at(double t_s);

 private:
  /// The worker stopped running when it had taken `requests` Run/Pause requests: shows it
  /// paused and true, or false when a later request overtook it.
  bool worker_stopped(long requests);
  void show_status(const WorkerStatus& st);
  void on_stopped_at(double t_s, long requests);
  void on_reached_end(double t_s, long requests);

  Parts parts_;
  WorkerStatus status_;
  std::optional<double> shown_running_;  ///< show_as_running()'s factor, if set.
  std::optional<double> pause_at_;       ///< pause_at()'s time, until reached.
  QString run_state_message_;            ///< The status line a run's end or pause showed.
  long running_requests_ = 0;            ///< set_running() calls posted to the worker.
};

}  // namespace smarm::ui
