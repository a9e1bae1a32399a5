// The plant alone, driven by a voltage that changes between calls: the model twin beside a
// rig (fed the voltage the rig reports) and the plant inside the rig simulator (fed the
// voltage the PC commands). The project's Simulator with an open-loop program held constant
// between set_voltage() calls (core/control/open_loop_controller.hpp), so that the twin is
// the same model, to the solver's tolerance, as every other run.
#pragma once

#include <memory>

#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

class Simulator;

class VoltageDrivenPlant {
 public:
  /// The scenario's plant and solver at rest at t = 0 with 0 V (its controller and reference
  /// are not used). Throws ScenarioError when the scenario is not valid.
  explicit VoltageDrivenPlant(const Scenario& scenario);
  ~VoltageDrivenPlant();
  VoltageDrivenPlant(VoltageDrivenPlant&&) noexcept;
  VoltageDrivenPlant& operator=(VoltageDrivenPlant&&) noexcept;

  /// Integrates to t_s (not before time_s()) with the voltage held, and returns the state
  /// there (the Sample's θ, T, ξ, σ, …; its voltage_V is the one held). Throws SolverError.
  Sample advance_to(double t_s);
  /// The voltage from time_s() on, V (clamped to the scenario's actuator limits, as the
  /// Simulator applies a program).
  void set_voltage(double volts);
  double voltage_V() const { return volts_; }
  double time_s() const;

 private:
  std::unique_ptr<Simulator> sim_;
  double volts_ = 0.0;
};

}  // namespace smarm
