// smarm.Simulator: a run stepped from Python, with live changes as the window makes them: each
// `set(KEY, VALUE)` is a LiveChange applied through the core's apply_change() at the current
// simulated time and recorded in the run's journal (core/sim/run_journal.hpp), exactly as the
// workbench's simulation worker does, so a saved session replays it to the same bits.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/sim/run_journal.hpp"
#include "core/sim/sample.hpp"
#include "core/sim/simulator.hpp"
#include "python/py_scenario.hpp"
#include "python/run_result.hpp"

namespace smarm::python {

class PySimulator {
 public:
  explicit PySimulator(const PyScenario& scenario);

  /// Integrates to t_s (s, not before the current time), the GIL released.
  void advance_to(double t_s);
  /// A live change from the current time: "controller.K", "plant.h0_W_per_m2K",
  /// "reference.period_s", "actuator.v_max_V" …, checked as `--set` checks it. ScenarioError
  /// (nothing changed) for a bad value or a key a running simulation cannot change.
  void set(const std::string& key, pybind11::handle value);

  /// The simulated time now, s.
  double time_s();
  const Scenario& scenario() const { return sim_->scenario(); }
  const RunJournal& journal() const { return journal_; }
  /// The samples so far, copied (the simulator's own grow as it runs).
  RunResult result();
  /// The run so far as a session file (docs/sessions.md) the workbench opens.
  void save_session(const std::string& path);

 private:
  /// Marks the simulator in use by a call that released the GIL, so that another Python
  /// thread's call on the same Simulator is refused (RuntimeError), not a data race.
  class InUse;
  std::atomic<bool> busy_{false};
  std::unique_ptr<Simulator> sim_;
  RunJournal journal_;
  std::vector<Sample> samples_;
};

/// Registers smarm.Simulator and smarm.replay_session().
void bind_simulator(pybind11::module_& m);

}  // namespace smarm::python
