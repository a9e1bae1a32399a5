// Phase transformation of the SMA wire (paper eq. 7–8) with branch memory (docs/model.md
// §3.2).
//
// ξ follows the heating branch (eq. 7) or the cooling branch (eq. 8) only while that branch
// asks for a smaller ξ when heating, a larger ξ when cooling; otherwise ξ holds. A branch's
// scale (ξ_M for heating, ξ_A for cooling) is reset to the present ξ when it takes over
// after the *other* branch was the last to change ξ: the paper's "ξ when heating (cooling)
// began", counted only over phases that moved ξ. This gives eq. (7)–(8) exactly for
// reversals outside the ranges, keeps ξ continuous and in [0, 1], and has return-point
// memory, without following the direction through phases in which nothing transforms.
#pragma once

#include <optional>

#include "core/model/parameters.hpp"

namespace smarm {

enum class Direction { heating, cooling };

/// ξ on one branch with its partial derivatives (zero outside the transformation range).
struct BranchValue {
  double xi = 0.0;
  double dxi_dT = 0.0;      ///< 1/K
  double dxi_dsigma = 0.0;  ///< 1/Pa
  /// The second partial derivatives, for the solver's Jacobian (docs/model.md §3.8): 1/K²,
  /// 1/(K Pa), 1/Pa².
  double d2xi_dT2 = 0.0;
  double d2xi_dTdsigma = 0.0;
  double d2xi_dsigma2 = 0.0;
};

/// Eq. (7): heating branch, ξ = ξ_M/2 {cos[a_A (T − A_s) + b_A σ] + 1}, clamped outside
/// A_s + σ/C_A ≤ T ≤ A_f + σ/C_A (ξ_M below, 0 above).
BranchValue xi_heating(const PlantParameters& p, double xi_M, double T_C, double sigma_Pa);

/// Eq. (8): cooling branch, ξ = (1 − ξ_A)/2 cos[a_M (T − M_f) + b_M σ] + (1 + ξ_A)/2, clamped
/// outside M_f + σ/C_M ≤ T ≤ M_s + σ/C_M (1 below, ξ_A above).
BranchValue xi_cooling(const PlantParameters& p, double xi_A, double T_C, double sigma_Pa);

/// How far stress σ moves branch `d`'s transformation range up in temperature, K: σ/C_A
/// heating, σ/C_M cooling (docs/model.md §3.2).
double stress_shift_K(const PlantParameters& p, Direction d, double sigma_Pa);

/// Stress-shifted temperature x = T − σ/C of a branch (C_A heating, C_M cooling): both
/// formulas depend on T and σ only through it, and decrease monotonically in it.
double shifted_temperature_C(const PlantParameters& p, Direction d, double T_C, double sigma_Pa);

/// The branch's value at (T, σ) for a given scale (ξ_M heating, ξ_A cooling).
BranchValue branch_value(const PlantParameters& p, Direction d, double scale, double T_C,
                         double sigma_Pa);

/// The shifted temperature at which branch `d` with `scale` meets `xi`: heating follows once
/// x ≥ it, cooling once x ≤ it. ±infinity when it never can (ξ already at the branch's end).
double take_over_C(const PlantParameters& p, Direction d, double scale, double xi);

/// Far end of a branch's range in shifted temperature (A_f heating, M_f cooling).
double range_end_C(const PlantParameters& p, Direction d);

/// The discrete memory of the phase model.
struct PhaseMemory {
  bool following = false;
  Direction branch = Direction::heating;  ///< The branch ξ follows, while following.
  double xi = 1.0;                        ///< ξ while holding (the held value).
  double xi_M = 1.0;                      ///< Scale of the heating branch.
  double xi_A = 0.0;                      ///< Scale of the cooling branch.
  /// The branch that last changed ξ; none at the start.
  std::optional<Direction> last_moved;

  /// The scale branch `d` has if it takes over now: its own, or the present ξ when the other
  /// branch moved last (the reset of the paper's ξ_M, ξ_A at the start of a phase).
  double scale(Direction d) const;
  /// Branch `d` starts to change ξ (follow or jump): its scale is fixed as scale(d).
  void start(Direction d);
  /// ξ holds at `xi_now` from here on.
  void hold(double xi_now);
};

/// ξ for the memory at (T, σ): the followed branch, or the held value.
BranchValue martensite_fraction(const PlantParameters& p, const PhaseMemory& m, double T_C,
                                double sigma_Pa);

/// The take-over point of branch `d` for the memory as it holds now.
double take_over_C(const PlantParameters& p, const PhaseMemory& m, Direction d);

/// Drives a PhaseMemory through a sequence of (T, σ) points, as slowly as one likes: the
/// quasi-static form of the rules the simulator applies with root events, under the
/// temperature rule (the direction is the sign of the temperature change).
class QuasiStaticPhase {
 public:
  QuasiStaticPhase(const PlantParameters& p, double T0_C, PhaseMemory m = {});
  /// Moves to (T, σ) and returns ξ there.
  double step(double T_C, double sigma_Pa);
  double xi() const { return m_.xi; }
  const PhaseMemory& memory() const { return m_; }

 private:
  PlantParameters p_;
  PhaseMemory m_;
  double T_prev_C_;
};

}  // namespace smarm
