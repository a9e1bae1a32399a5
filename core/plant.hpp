// The SMA-actuated arm as a hybrid dynamical system (model-spec §2).
//
// Continuous state: wire temperature, wire stress, joint angle and rate. Discrete state
// (modes): the phase memory, whether the wire is slack, and end-stop contact. Inside a mode
// the right-hand side is smooth; the simulator finds mode changes as roots of the switching
// functions and calls on_switch() there (docs/model.md, "Events").
#pragma once

#include <span>

#include "core/parameters.hpp"
#include "core/phase.hpp"

namespace smarm {

/// Continuous plant state, SI (°C for temperature).
struct PlantState {
  double T_C = 25.0;
  double sigma_Pa = 0.0;
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
  /// Martensite fraction as integrated. The plant's ξ is algebraic (eq. 7–8 or the held
  /// value) except while catching up; Plant::sync() keeps this equal to it otherwise.
  double xi = 1.0;
};

enum class Contact { none, lower, upper };

/// Discrete plant state.
struct PlantModes {
  PhaseMemory phase;
  /// dT/dt has turned against phase.direction at turn_T_C; the reversal takes effect once T
  /// has moved kReversalHysteresis_K past the turning point (docs/model.md, "Reversals").
  bool reversal_pending = false;
  double turn_T_C = 0.0;
  bool slack = false;  ///< σ is held at 0: a wire cannot push.
  Contact contact = Contact::none;
};

/// How far T must move back past a turning point before the branch reverses, K. Far below
/// any measurable temperature change, it keeps the closed loop from sliding along dT/dt = 0
/// with a branch reversal at every rounding error.
inline constexpr double kReversalHysteresis_K = 1e-3;

/// Time derivatives and the quantities computed on the way to them.
struct PlantRates {
  double dT_C_per_s = 0.0;
  double dsigma_Pa_per_s = 0.0;
  double dtheta_rad_per_s = 0.0;
  double domega_rad_per_s2 = 0.0;
  double xi = 0.0;  ///< Martensite fraction.
  double dxi_per_s = 0.0;
  double c_p_eff_J_per_kgK = 0.0;
  double wire_torque_Nm = 0.0;
  double stop_torque_Nm = 0.0;
};

class Plant {
 public:
  /// Number of switching functions (see switching_functions()).
  static constexpr int kNumSwitches = 7;

  /// Starts in the initial state of model-spec §2: T = T_amb, σ = 0, θ = 0, ω = 0, ξ = 1,
  /// heating branch with ξ_M = 1, ξ_A = 0.
  explicit Plant(const PlantParameters& p);

  const PlantParameters& parameters() const { return p_; }
  const PlantModes& modes() const { return modes_; }
  PlantState initial_state() const;
  /// Back to the initial modes.
  void reset();

  /// Replaces the parameters at state x under voltage V, keeping ξ continuous.
  void set_parameters(const PlantParameters& p, const PlantState& x, double voltage_V);

  double martensite_fraction(const PlantState& x) const;
  PlantRates rates(const PlantState& x, double voltage_V) const;

  /// g[0] net heating power (dT/dt turning), g[1] branch take-over or release, g[2] the far
  /// end of the branch's range, g[3] a pending reversal confirmed, g[4] slack/taut, g[5]
  /// lower stop, g[6] upper stop.
  void switching_functions(const PlantState& x, double voltage_V, std::span<double> g) const;
  /// Switch `index` crossed zero going up (direction > 0) or down (< 0). May project x
  /// (σ onto 0 when the wire goes slack).
  void on_switch(int index, int direction, PlantState& x, double voltage_V);
  /// Chooses modes consistent with x and V from the current ones: at the start, after a
  /// discontinuity of the input, after a parameter change. May project x as on_switch().
  void settle_modes(PlantState& x, double voltage_V);

 private:
  PlantRates rates_in(const PlantModes& m, const PlantState& x, double voltage_V) const;
  double shifted_rate(const PlantModes& m, const PlantState& x, double voltage_V) const;
  void settle_phase(PlantState& x, double voltage_V);
  void sync(PlantState& x) const;
  void settle_slack(PlantState& x, double voltage_V);
  void note_turning(double q_W, double T_C);
  void stop_following(const PlantState& x);

  PlantParameters p_;
  PlantModes modes_;
};

}  // namespace smarm
