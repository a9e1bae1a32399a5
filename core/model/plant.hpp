// The SMA-actuated arm as a hybrid dynamical system (docs/model.md §3).
//
// Continuous state: wire temperature, wire stress, joint angle and rate. Discrete state
// (modes): the phase memory, whether the wire is slack, and end-stop contact. Inside a mode
// the right-hand side is smooth; the simulator finds mode changes as roots of the switching
// functions and calls on_events() there (docs/model.md §6). Every discrete decision is made
// from quantities computed with ξ held, so a decision never depends on itself.
#pragma once

#include <array>
#include <limits>
#include <span>

#include "core/model/parameters.hpp"
#include "core/model/phase.hpp"

namespace smarm {

/// Continuous plant state, SI (°C for temperature).
struct PlantState {
  double T_C = 25.0;
  double sigma_Pa = 0.0;
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
  double xi = 1.0;        ///< Martensite fraction: algebraic, set by the plant's modes.
  double latent_J = 0.0;  ///< Latent heat released so far, ∫ ΔH(σ) V_w dξ (negative: absorbed).
};

/// The switching functions, each a root the simulator locates (docs/model.md §6).
enum class Switch {
  heating_drive,      ///< The wire turns to heating / from it (by the branch rule).
  cooling_drive,      ///< … to cooling / from it.
  heating_rate,       ///< dx_A/dt: the heating branch turns back (release).
  cooling_rate,       ///< dx_M/dt: the cooling branch turns back.
  heating_take_over,  ///< x_A reaches the heating branch's take-over point while holding.
  cooling_take_over,  ///< x_M reaches the cooling branch's take-over point while holding.
  heating_end,        ///< x_A reaches A_f while following: ξ = 0.
  cooling_end,        ///< x_M reaches M_f while following: ξ = 1.
  slack,              ///< σ reaches 0 (taut) / the taut stress rate turns positive (slack).
  lower_stop,         ///< θ − θ_min.
  upper_stop,         ///< θ − θ_max.
  /// While a heating jump is held back: how far (K) its landing would be past the cooling
  /// branch's take-over point (docs/model.md §3.3); the jump is made where it reaches 0.
  heating_landing,
  cooling_landing,  ///< … a cooling jump's landing past the heating branch's take-over point.
};
inline constexpr int kNumSwitches = 13;

enum class Contact { none, lower, upper };

/// Discrete plant state.
struct PlantModes {
  PhaseMemory phase;
  /// Holding with the heating (cooling) branch past its take-over point while the wire is
  /// not heating (cooling): it jumps there as soon as it is.
  bool pending_heating = false;
  bool pending_cooling = false;
  /// The heating (cooling) branch is pending and driven, but its jump would land past the
  /// other branch's take-over point, where the next turn of the wire would undo it: it is
  /// held back, ξ holding, until the landing's margin reaches zero (docs/model.md §3.3).
  bool held_back_heating = false;
  bool held_back_cooling = false;
  bool slack = false;  ///< σ is held at 0: a wire cannot push.
  Contact contact = Contact::none;
  /// The direction (±1) in which each drive and rate switching function last crossed zero.
  std::array<int, kNumSwitches> last_crossing{};
};

/// Time derivatives and the quantities computed on the way to them.
struct PlantRates {
  double dT_C_per_s = 0.0;
  double dsigma_Pa_per_s = 0.0;
  double dtheta_rad_per_s = 0.0;
  double domega_rad_per_s2 = 0.0;
  double xi = 0.0;  ///< Martensite fraction.
  double dxi_per_s = 0.0;
  double latent_W = 0.0;  ///< ΔH(σ) V_w dξ/dt: latent heat released (absorbed when < 0).
  double wire_torque_Nm = 0.0;
  double stop_torque_Nm = 0.0;
};

/// The partial derivatives of the plant's rates at fixed modes, for the solver's Jacobian
/// (docs/model.md §3.8). Rows: dT/dt (K/s), dσ/dt (Pa/s), dω/dt (rad/s²) and the latent power
/// ΔH(σ) V_w dξ/dt (W); columns: T (°C), σ (Pa), θ (rad), ω (rad/s) and the applied voltage V
/// (V). dθ/dt = ω needs no row.
struct PlantRatePartials {
  enum Row { dT, dsigma, domega, latent, kRows };
  enum Column { T, sigma, theta, omega, voltage, kColumns };
  std::array<std::array<double, kColumns>, kRows> d{};
  double operator()(Row r, Column c) const { return d[r][c]; }
};

/// How near the phase is to a decision a hair could tip (docs/model.md §10): the switching
/// functions of the branch rule that apply now, each NaN where it does not.
struct GrazingGaps {
  /// The drive of each branch (§3.2, the net heat input under the paper's rule) over the size
  /// of the terms it is the balance of, while that branch follows or is pending: its sign
  /// decides a release or a jump.
  double heating_drive = std::numeric_limits<double>::quiet_NaN();
  double cooling_drive = std::numeric_limits<double>::quiet_NaN();
  /// x − x* of each branch that is not pending, while ξ holds, K: reaching zero makes the
  /// branch follow, or pending.
  double heating_take_over_K = std::numeric_limits<double>::quiet_NaN();
  double cooling_take_over_K = std::numeric_limits<double>::quiet_NaN();
};

class Plant {
 public:
  static constexpr int kNumSwitches = smarm::kNumSwitches;

  /// Starts in the initial state of docs/model.md §3: T = T_amb, σ = 0, θ = 0 (or on the
  /// nearer stop), ω = 0, ξ = 1, holding with ξ_M = 1, ξ_A = 0.
  explicit Plant(const PlantParameters& p);

  const PlantParameters& parameters() const { return p_; }
  const PlantModes& modes() const { return modes_; }
  PlantState initial_state() const;
  /// Back to the initial modes.
  void reset();

  /// Replaces the parameters at state x under voltage V. ξ holds where it is; where the new
  /// parameters put a branch past its take-over point, ξ jumps there (x changes).
  void set_parameters(const PlantParameters& p, PlantState& x, double voltage_V);

  double martensite_fraction(const PlantState& x) const;
  PlantRates rates(const PlantState& x, double voltage_V) const;
  /// ∂rates/∂(T, σ, θ, ω, V) at x under V with the present modes (docs/model.md §3.8). Where
  /// a rate has a corner at x (σ = 0 of a slack wire, a stop's push at 0) it is the derivative
  /// on the side the rate's own formula takes there.
  PlantRatePartials rate_partials(const PlantState& x, double voltage_V) const;

  /// The values of the switching functions (constant 1 where a function does not apply).
  void switching_functions(const PlantState& x, double voltage_V, std::span<double> g) const;
  /// Where x sits exactly at a take-over point (its function in `g`, from
  /// switching_functions(), is exactly 0) and moves back to the side the modes were decided
  /// for, puts it on that side: a graze at the rounding level, not a crossing. CVODE takes
  /// an exact zero for a root, except for a function it waits on, exactly zero where it
  /// (re)started; the simulator leaves those as they are.
  void side_exact_zeros(const PlantState& x, double voltage_V, std::span<double> g) const;
  /// Some switching functions crossed zero: `crossed[i]` is +1 (upwards), −1 (downwards) or
  /// 0 for each Switch. Updates every mode at x under V (the input after the event) and may
  /// move x: σ onto 0 when the wire goes slack, (ξ, T, σ) to a branch when ξ jumps.
  void on_events(std::span<const int> crossed, PlantState& x, double voltage_V);
  /// Chooses modes consistent with x and V from the current ones: at the start, after a
  /// discontinuity of the input, after a parameter change. May move x as on_events().
  void settle_modes(PlantState& x, double voltage_V);

  /// How far, relative to the terms it balances, a drive or branch rate that has crossed zero
  /// must come back before it counts as crossing again (`solver.switch_hysteresis`).
  void set_switch_hysteresis(double relative) { switch_hysteresis_ = relative; }

  /// The gaps at x under V with the present modes (for the simulator's GrazingWatch).
  GrazingGaps grazing_gaps(const PlantState& x, double voltage_V) const;

  /// ΔH(σ) V_w: the latent heat of transforming the whole wire at stress σ, J (eq. 6).
  double latent_heat_J(double sigma_Pa) const;

 private:
  struct Signs;
  /// A switching function's value and the size of the terms it is the balance of.
  struct Level {
    double value;
    double scale;
  };
  double level(Switch s, const Level& l) const;
  PlantRates rates_in(const PlantModes& m, const PlantState& x, double voltage_V) const;
  /// dT/dt and dσ/dt with ξ held: what every discrete decision is made from.
  std::pair<double, double> held_rates(const PlantState& x, double voltage_V) const;
  Level drive(Direction d, const PlantState& x, double voltage_V) const;
  Level branch_rate(Direction d, const PlantState& x, double voltage_V) const;
  Signs signs(const PlantState& x, double voltage_V, std::span<const int> crossed) const;
  void settle_phase(PlantState& x, double voltage_V, std::span<const int> crossed);
  /// Where a jump of branch `d` from x would end (docs/model.md §3.3), without making it.
  struct Landing {
    double xi, T_C, sigma_Pa, latent_J;
  };
  Landing landing(Direction d, const PlantState& x) const;
  /// How far a landing is past the other branch's take-over point, K (in shifted
  /// temperature): > 0 where the wire's next turn would undo the jump at once.
  double landing_past_K(Direction d, const Landing& l) const;
  /// Whether branch `d`'s jump to `l` is held back (the landing past the other branch).
  bool held_back(Direction d, const Landing& l, std::span<const int> crossed) const;
  void jump(Direction d, const Landing& l, PlantState& x);
  void settle_slack(PlantState& x, double voltage_V, int crossed);
  void settle_contact(const PlantState& x, double voltage_V, int lower_crossed, int upper_crossed);

  /// The take-over point of branch `d` for the present memory, take_over_C's value, kept
  /// while the memory's scale and held ξ stay (docs/model.md §3.2).
  double take_over_point(Direction d) const;
  struct TakeOverMemo {
    double scale = std::numeric_limits<double>::quiet_NaN();
    double xi = std::numeric_limits<double>::quiet_NaN();
    double point_C = 0.0;
  };

  PlantParameters p_;
  PlantModes modes_;
  mutable std::array<TakeOverMemo, 2> take_over_memo_{};
  double switch_hysteresis_ = 1e-11;
};

}  // namespace smarm
