// Plant + controller + reference, integrated with CVODE, with events at every mode change.
//
// A stepping API for interactive use: advance_to(t) emits samples at the output rate;
// changes made between calls take effect from the current simulated time on.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/sim/grazing_watch.hpp"
#include "core/sim/sample.hpp"
#include "core/solve/cvode_integrator.hpp"

namespace smarm {

/// CVODE's work over a run (summed over its integrators and restarts), and the simulator's.
struct SolverStats : IntegratorCounters {
  long events = 0;    ///< Root events (mode changes) handled.
  long restarts = 0;  ///< Integrator restarts (events, breakpoints, live changes).
  long warnings = 0;  ///< CVODE warnings.
};

/// The integrator's settings of a scenario's solver settings.
IntegratorSettings integrator_settings(const SolverSettings& s);

/// A run stopped on request (Simulator::set_stop_flag) before reaching its target.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(double t_s) : std::runtime_error("interrupted"), t_s_(t_s) {}
  double t_s() const { return t_s_; }

 private:
  double t_s_;
};

class Simulator {
 public:
  /// Validates the scenario (ScenarioError) and sets up the initial state at t = 0.
  explicit Simulator(const Scenario& scenario);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Integrates to t_s (not before the current time) and appends the samples with times
  /// k / output_rate_hz in (last emitted, t_s]; time_s() is then t_s. Throws SolverError,
  /// or Interrupted when the stop flag is raised.
  void advance_to(double t_s, std::vector<Sample>& out);
  /// Runs from the current time to the scenario's duration and returns the new samples, the
  /// last of them at the duration even when it is not on the output grid. `progress`, if
  /// given, hears the simulated time a hundred times along the way.
  std::vector<Sample> run_to_end(const std::function<void(double t_s)>& progress = {});
  /// The same run, each sample handed to `sink` as it is made and then dropped: constant
  /// memory whatever the run's length (in blocks of kStreamBlock samples ending on the
  /// output grid, as run_to_end() does, so the samples are the same bits). Returns the
  /// number of samples. When the run fails (SolverError, Interrupted), `sink` has had every
  /// sample made before the failure when the error is thrown.
  std::size_t stream_to_end(const std::function<void(const Sample&)>& sink,
                            const std::function<void(double t_s)>& progress = {});
  static constexpr std::size_t kStreamBlock = 4096;

  double time_s() const;
  /// The state now, as a sample (need not be on the output grid).
  Sample current_sample() const;
  const Scenario& scenario() const;
  SolverStats stats() const;
  /// The near-grazings since t = 0 (docs/model.md §10): each turn of a switching function of
  /// the branch rule within a hair of zero, found at the solver's steps.
  const GrazingLog& grazings() const;

  /// The system the solver integrates, at the current time and modes (docs/model.md §3.8,
  /// §4.7), for the tests that hold its Jacobian to differences: the integrated state now
  /// (the plant's seven numbers, then the law's states), the right-hand side f at a state y
  /// of that size, and ∂f/∂y there, column-major (false, J untouched, where the law has no
  /// partials and the solver uses differences).
  std::vector<double> solver_state() const;
  void solver_rhs(std::span<const double> y, std::span<double> f);
  bool solver_jacobian(std::span<const double> y, std::span<double> J);

  /// Back to t = 0 and the initial state, keeping the current settings.
  void reset();
  /// A flag (owned by the caller, may be null) that advance_to() checks between solver
  /// calls: when it is raised, advance_to() throws Interrupted at a consistent state.
  void set_stop_flag(const std::atomic<bool>* stop);

  // Live changes, effective from time_s() on. Each validates first and throws ScenarioError
  // (naming the key) without changing anything when the new value is not usable.
  void set_plant_parameters(const PlantParameters& p);
  /// New controller settings. The same type keeps its state and takes the new parameters;
  /// another type starts from a state that makes its first command the voltage applied now
  /// (a bumpless switch; a law without state starts from its law).
  void set_controller(const ControllerSettings& c);
  /// New voltage limits or anti-windup time for the actuator.
  void set_actuator(const ActuatorSettings& a);
  void set_reference(const std::optional<SignalSpec>& reference);
  void set_solver(const SolverSettings& s);
  void set_output_rate(double output_rate_hz);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smarm
