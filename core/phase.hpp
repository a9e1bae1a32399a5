// Phase transformation of the SMA wire (paper eq. 7–8) with branch memory (model-spec §2).
//
// The martensite fraction ξ follows the heating branch (eq. 7) or the cooling branch (eq. 8)
// only while that branch asks for a smaller ξ when heating, a larger ξ when cooling; otherwise
// ξ holds. ξ_M and ξ_A (the branch scale factors) are reset at a reversal only when the phase
// that just ended actually changed ξ. docs/model.md, "Phase transformation", derives why this
// keeps ξ continuous, gives eq. (7)–(8) exactly for reversals outside the ranges and has
// return-point memory.
#pragma once

#include "core/parameters.hpp"

namespace smarm {

enum class Direction { heating, cooling };

/// ξ on one branch with its partial derivatives (zero outside the transformation range).
struct BranchValue {
  double xi = 0.0;
  double dxi_dT = 0.0;      ///< 1/K
  double dxi_dsigma = 0.0;  ///< 1/Pa
};

/// Eq. (7): heating branch, ξ = ξ_M/2 {cos[a_A (T − A_s) + b_A σ] + 1}, clamped outside
/// A_s + σ/C_A ≤ T ≤ A_f + σ/C_A (ξ_M below, 0 above).
BranchValue xi_heating(const PlantParameters& p, double xi_M, double T_C, double sigma_Pa);

/// Eq. (8): cooling branch, ξ = (1 − ξ_A)/2 cos[a_M (T − M_f) + b_M σ] + (1 + ξ_A)/2, clamped
/// outside M_f + σ/C_M ≤ T ≤ M_s + σ/C_M (1 below, ξ_A above).
BranchValue xi_cooling(const PlantParameters& p, double xi_A, double T_C, double sigma_Pa);

/// Stress-shifted temperature x = T − σ/C of a branch: both formulas depend on T and σ only
/// through it, and they are monotonic (decreasing) in it.
double shifted_temperature_C(const PlantParameters& p, Direction d, double T_C, double sigma_Pa);

/// The discrete memory of the phase model.
struct PhaseMemory {
  Direction direction = Direction::heating;
  bool following = false;  ///< ξ follows the branch of `direction` (else it holds xi_hold).
  double xi_hold = 1.0;    ///< ξ while holding.
  double xi_M = 1.0;       ///< Scale of the heating branch (ξ when the current heating began).
  double xi_A = 0.0;       ///< Scale of the cooling branch (ξ when the current cooling began).
  double xi_phase_start = 1.0;  ///< ξ when the current phase (direction) began.
  /// ξ relaxes towards its branch, which asks for a smaller (heating) or larger (cooling) ξ
  /// than it has: the stress moved the shifted temperature past the take-over point while
  /// the other branch was active. ξ is then a state of its own; see reconcile().
  bool catching_up = false;
};

/// Time constant with which ξ catches up with its branch, s: fast against the arm (about
/// 1 s) and the wire's heating (about 4 s), so the catch-up acts as the jump a fixed-step
/// model would make, but ξ stays continuous and the stress follows through eq. (9).
inline constexpr double kCatchUpTime_s = 0.01;
/// The catch-up aims this far past the branch so that it ends in finite time.
inline constexpr double kCatchUpOvershoot = 1e-4;

/// ξ and its partials for the given memory: the branch while following, else the held value.
/// (While catching up ξ is a state of its own; this returns the held value then.)
BranchValue martensite_fraction(const PlantParameters& p, const PhaseMemory& m, double T_C,
                                double sigma_Pa);
/// The value of the current direction's branch at (T, σ), whatever the mode.
BranchValue branch_value(const PlantParameters& p, const PhaseMemory& m, double T_C,
                         double sigma_Pa);

/// Shifted temperature at which the holding branch takes over: heating follows once
/// x ≥ threshold, cooling once x ≤ threshold. ±infinity when it never can (ξ already at the
/// branch's end).
double activation_threshold_C(const PlantParameters& p, const PhaseMemory& m);

/// Far end of the current branch's range in shifted temperature (A_f heating, M_f cooling),
/// where dξ/dT has a corner.
double range_end_C(const PlantParameters& p, Direction d);

/// Switches the memory to direction `d` at fraction `xi_now` (no-op if already there).
void reverse(PhaseMemory& m, Direction d, double xi_now);

/// Starts a catch-up when a holding branch finds the shifted temperature already past its
/// take-over point (the stress moved x while the other branch was active, or the parameters
/// changed): following the branch at once would make ξ jump.
void reconcile(const PlantParameters& p, PhaseMemory& m, double T_C, double sigma_Pa);

/// Rate of ξ while catching up, 1/s: towards the branch value, slightly beyond it.
double catch_up_rate(const PlantParameters& p, const PhaseMemory& m, double xi, double T_C,
                     double sigma_Pa);

/// Drives a PhaseMemory through a sequence of (T, σ) points, as slowly as one likes: the
/// quasi-static form of the same rules the simulator applies with root events (a catch-up
/// is instantaneous here).
class QuasiStaticPhase {
 public:
  QuasiStaticPhase(const PlantParameters& p, double T0_C, PhaseMemory m = {});
  /// Moves to (T, σ) and returns ξ there. The direction is the sign of the temperature change
  /// (unchanged when T does not change).
  double step(double T_C, double sigma_Pa);
  double xi() const { return xi_; }
  const PhaseMemory& memory() const { return m_; }

 private:
  PlantParameters p_;
  PhaseMemory m_;
  double T_prev_C_;
  double xi_;
};

}  // namespace smarm
