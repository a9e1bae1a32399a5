// The simulation on a thread of its own (docs/architecture.md, Threads): the worker, the
// sample buffers it fills, and the one way the GUI reaches it, posting an edit that the
// worker applies at its next step boundary (MuJoCo's simulate applies its pending edits at
// one point the same way).
#pragma once

#include <QMetaObject>
#include <QThread>
#include <array>
#include <memory>
#include <utility>

#include "core/scenario/scenario.hpp"
#include "core/study/compare.hpp"
#include "ui/session/sample_buffer.hpp"
#include "ui/session/simulation_worker.hpp"

namespace smarm::ui {

class SimulationThread {
 public:
  /// Samples a buffer holds before it drops the oldest (the window drains them every frame).
  static constexpr std::size_t kBufferSamples = 200000;
  /// Compare mode's runs beside the scenario's own, at most.
  static constexpr std::size_t kCompanions = kMaxCompared - 1;

  /// A worker on `scenario`, not running yet: connect to its signals, then start().
  /// Throws ScenarioError for an invalid scenario.
  explicit SimulationThread(const Scenario& scenario);
  /// Deletes the worker on its own thread, then ends the thread.
  ~SimulationThread();
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  /// Starts the thread and the worker's timer.
  void start();

  /// The worker, for its signals (delivered on the GUI thread). It lives on the simulation
  /// thread: reach it only through post() or run_until().
  SimulationWorker* worker() const { return worker_; }
  /// Where the worker puts the samples of the scenario's own run.
  SampleBuffer& buffer() { return buffer_; }
  /// Where it puts those of compared controller i + 2 (Compare mode).
  SampleBuffer& companion_buffer(std::size_t i) { return *companion_buffers_.at(i); }

  /// Queues f(worker) for the simulation thread, which runs it between two integration
  /// chunks: a change applies at a step boundary, from the current simulated time.
  template <typename F>
  void post(F&& f) {
    SimulationWorker* w = worker_;
    QMetaObject::invokeMethod(
        w, [w, f = std::forward<F>(f)]() mutable { f(*w); }, Qt::QueuedConnection);
  }
  /// Runs the simulation as fast as it can to t_s, pauses it, and returns when it is there.
  void run_until(double t_s);
  /// Runs f(worker) on the simulation thread between two chunks and returns when it is done:
  /// a consistent look at the run (a session's journal and time) or a session's replay.
  template <typename F>
  void call(F&& f) {
    SimulationWorker* w = worker_;
    QMetaObject::invokeMethod(
        w, [w, &f] { f(*w); }, Qt::BlockingQueuedConnection);
  }

 private:
  SampleBuffer buffer_{kBufferSamples};
  std::array<std::unique_ptr<SampleBuffer>, kCompanions> companion_buffers_;
  QThread thread_;
  SimulationWorker* worker_ = nullptr;
};

}  // namespace smarm::ui
