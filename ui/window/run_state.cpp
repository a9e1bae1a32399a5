#include "ui/window/run_state.hpp"

#include <QStatusBar>
#include <algorithm>
#include <cmath>

#include "ui/session/simulation_thread.hpp"
#include "ui/window/run_readouts.hpp"
#include "ui/window/run_toolbar.hpp"

namespace smarm::ui {

RunState::RunState(Parts parts, QObject* parent) : QObject(parent), parts_(parts) {
  SimulationWorker* worker = parts_.sim.worker();
  connect(worker, &SimulationWorker::status, this, &RunState::show_status);
  connect(worker, &SimulationWorker::stopped_at, this, &RunState::on_stopped_at);
  connect(worker, &SimulationWorker::reached_end, this, &RunState::on_reached_end);
}

void RunState::set_running(bool running) {
  parts_.toolbar.show_running(running || shown_running_.has_value());
  status_.running = running;
  ++running_requests_;
  parts_.sim.post([running](SimulationWorker& w) { w.set_running(running); });
}

void RunState::show_as_running(double factor) {
  shown_running_ = factor;
  parts_.toolbar.show_running(true);
}

bool RunState::pause_at(double t_s, double output_rate_hz, QString* error) {
  // On the output grid, so the sample at that time is the last one drawn.
  const double t = std::round(t_s * output_rate_hz) / output_rate_hz;
  QString why;
  if (!std::isfinite(t_s) || t_s < 0.0) {
    why = "the time must be a number of seconds, 0 or more";
  } else if (t <= status_.sim_time_s) {
    why = QString("t = %1 s is not after the run's time now, %2 s")
              .arg(t, 0, 'g', 9)
              .arg(status_.sim_time_s, 0, 'g', 9);
  }
  if (!why.isEmpty()) {
    if (error) *error = why;
    return false;
  }
  pause_at_ = t;
  parts_.sim.post([t](SimulationWorker& w) { w.set_stop_at(t); });
  parts_.status_bar.showMessage(QString("The run pauses at t = %1 s%2")
                                    .arg(t, 0, 'g', 9)
                                    .arg(status_.running ? "" : " (press Run)"),
                                8000);
  return true;
}

void RunState::restarted() {
  if (!run_state_message_.isEmpty() && parts_.status_bar.currentMessage() == run_state_message_)
    parts_.status_bar.clearMessage();
  run_state_message_.clear();
}

void RunState::show_status(const WorkerStatus& st) {
  // Sent before the worker took the latest Run or Pause: whether it runs is what the
  // window asked, not what the status says.
  const bool asked = status_.running;
  status_ = st;
  if (st.running_requests < running_requests_) status_.running = asked;
  if (!shown_running_) {
    parts_.readouts.show(status_);
    return;
  }
  WorkerStatus shown = status_;
  shown.running = true;
  shown.achieved_factor = shown.requested_factor = *shown_running_;
  parts_.readouts.show(shown);
}

bool RunState::worker_stopped(long requests) {
  // Overtaken: the window asked to run or pause after the worker stopped (a lesson's Next as
  // the step's run ends). That later request is what holds; pausing now would stop the run it
  // started, and the stop's time belongs to the step before.
  if (requests < running_requests_) return false;
  parts_.toolbar.show_running(shown_running_.has_value());
  status_.running = false;
  return true;
}

void RunState::on_stopped_at(double t_s, long requests) {
  if (!worker_stopped(requests)) return;
  emit stopped_at(t_s);
  const bool asked = pause_at_ && std::abs(t_s - *pause_at_) <= 1e-9 * std::max(1.0, t_s);
  pause_at_.reset();
  run_state_message_ =
      asked ? QString("Paused at t = %1 s, as Simulation ▸ Pause at… asked").arg(t_s, 0, 'g', 9)
            : QString("Paused at t = %1 s, where the lesson's step ends").arg(t_s, 0, 'g', 6);
  parts_.status_bar.showMessage(run_state_message_, 8000);
}

void RunState::on_reached_end(double t_s, long requests) {
  if (!worker_stopped(requests)) return;
  run_state_message_ = QString(
                           "The run has reached its duration, %1 s: Reset to run it again, or "
                           "tick Simulation ▸ Run past the end")
                           .arg(t_s, 0, 'g', 6);
  parts_.status_bar.showMessage(run_state_message_, 10000);
}

}  // namespace smarm::ui
