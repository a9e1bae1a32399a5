// The heat balance and the wire's stress law of a taut wire that transforms, solved together
// for dT/dt and dσ/dt (docs/model.md §3.4), for Plant::rates_in and its derivatives
// (Plant::rate_partials) alike:
//   (m c − L ξ_T) Ṫ − L ξ_σ σ̇ = q
//   −(Ω ξ_T + Θ) Ṫ + (1 − Ω ξ_σ) σ̇ = E ε̇
#pragma once

#include "core/model/phase.hpp"

namespace smarm {

/// The 2×2 system A z = b of a taut, transforming wire: A's entries, b's second one (the
/// first is the net heating power q) and A's determinant (positive).
struct TautBalance {
  double a11, a12, a21, a22;  ///< J/K, J/Pa; 1/K·Pa, 1.
  double b2;                  ///< E ε̇, Pa/s.
  double det;
};

/// The system at heat capacity `mc` (J/K), latent heat `L` (J), Ω = −E ε_L (Pa), Θ (Pa/K),
/// modulus `E` (Pa) and strain rate `eps_rate` (1/s), on the branch `br`.
inline TautBalance taut_balance(double mc, double L, double Omega, double Theta, double E,
                                double eps_rate, const BranchValue& br) {
  TautBalance t{};
  t.a11 = mc - L * br.dxi_dT;
  t.a12 = -L * br.dxi_dsigma;
  t.a21 = -(Omega * br.dxi_dT + Theta);
  t.a22 = 1.0 - Omega * br.dxi_dsigma;
  t.b2 = E * eps_rate;
  t.det = t.a11 * t.a22 - t.a12 * t.a21;
  return t;
}

}  // namespace smarm
