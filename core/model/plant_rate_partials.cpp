// The plant's rates differentiated at fixed modes: the plant's part of the solver's Jacobian
// (docs/model.md §3.8). Each mode's rates are Plant::rates_in's; the derivatives follow the
// same three cases (ξ held, following slack, following taut).
#include <cmath>

#include "core/base/units.hpp"
#include "core/model/plant.hpp"
#include "core/model/taut_balance.hpp"
#include "core/model/thermal.hpp"

namespace smarm {

PlantRatePartials Plant::rate_partials(const PlantState& x, double voltage_V) const {
  using P = PlantRatePartials;
  constexpr int kVars = P::kColumns;
  PlantRatePartials out;
  auto& d = out.d;
  const PlantModes& m = modes_;
  const BranchValue br = smarm::martensite_fraction(p_, m.phase, x.T_C, x.sigma_Pa);
  const double mc = p_.wire_mass_kg() * p_.c_p_J_per_kgK;
  const double q = net_heating_power_W(p_, voltage_V, x.T_C);  // eq. (1)
  // ∂q/∂v for v = T, σ, θ, ω, V.
  const std::array<double, kVars> q_v{net_heating_power_dT_W_per_K(p_, x.T_C), 0.0, 0.0, 0.0,
                                      2.0 * voltage_V / p_.wire_resistance_ohm()};
  const double eps_rate = -p_.coupler_radius_m * x.omega_rad_s / p_.wire_length_m;  // eq. (11)
  const std::array<double, kVars> eps_rate_v{0.0, 0.0, 0.0, -p_.coupler_radius_m / p_.wire_length_m,
                                             0.0};
  const double dE = p_.E_M_Pa - p_.E_A_Pa;
  const double E = br.xi * p_.E_M_Pa + (1.0 - br.xi) * p_.E_A_Pa;  // eq. (10)
  const double Theta = p_.Theta_Pa_per_K;
  // ξ's derivatives ∂ξ/∂v, and those of ∂ξ/∂T and ∂ξ/∂σ (zero while ξ holds).
  const std::array<double, kVars> xi_v{br.dxi_dT, br.dxi_dsigma, 0.0, 0.0, 0.0};
  const std::array<double, kVars> xiT_v{br.d2xi_dT2, br.d2xi_dTdsigma, 0.0, 0.0, 0.0};
  const std::array<double, kVars> xis_v{br.d2xi_dTdsigma, br.d2xi_dsigma2, 0.0, 0.0, 0.0};
  double dT = 0.0, dsigma = 0.0;
  std::array<double, kVars> dT_v{}, dsigma_v{};
  double L = 0.0;
  std::array<double, kVars> L_v{};
  if (p_.latent_heat) {
    L = latent_heat_J(m.slack ? 0.0 : x.sigma_Pa);
    if (!m.slack) {
      // Eq. (6): ΔH(σ) V_w is affine in σ.
      const double T0_K = 0.5 * (p_.M_s_C + p_.A_s_C) + units::kKelvinOffset;
      L_v[P::sigma] = p_.latent_heat_J_per_m3 * 0.5 *
                      (1.0 / p_.C_M_Pa_per_K + 1.0 / p_.C_A_Pa_per_K) / T0_K * p_.wire_area_m2 *
                      p_.wire_length_m;
    }
  }
  if (!m.phase.following) {
    dT = q / mc;
    for (int v = 0; v < kVars; ++v) dT_v[v] = q_v[v] / mc;
    if (!m.slack) {  // eq. (9), ξ held: σ̇ = E ε̇ + Θ Ṫ
      dsigma = E * eps_rate + Theta * dT;
      for (int v = 0; v < kVars; ++v) dsigma_v[v] = E * eps_rate_v[v] + Theta * dT_v[v];
    }
  } else if (m.slack) {
    // Ṫ = q / (m c − L ξ_T), σ held at 0.
    const double D = mc - L * br.dxi_dT;
    dT = q / D;
    for (int v = 0; v < kVars; ++v) {
      const double D_v = -(L_v[v] * br.dxi_dT + L * xiT_v[v]);
      dT_v[v] = (q_v[v] - dT * D_v) / D;
    }
  } else {
    // A z = b with z = (Ṫ, σ̇) (docs/model.md §3.4); ∂z/∂v = A⁻¹ (∂b/∂v − ∂A/∂v z).
    const double Omega = -E * p_.eps_L;
    const auto [a11, a12, a21, a22, b2, det] = taut_balance(mc, L, Omega, Theta, E, eps_rate, br);
    dT = (q * a22 - a12 * b2) / det;
    dsigma = (a11 * b2 - a21 * q) / det;
    for (int v = 0; v < kVars; ++v) {
      const double E_v = dE * xi_v[v];
      const double Omega_v = -E_v * p_.eps_L;
      const double a11_v = -(L_v[v] * br.dxi_dT + L * xiT_v[v]);
      const double a12_v = -(L_v[v] * br.dxi_dsigma + L * xis_v[v]);
      const double a21_v = -(Omega_v * br.dxi_dT + Omega * xiT_v[v]);
      const double a22_v = -(Omega_v * br.dxi_dsigma + Omega * xis_v[v]);
      const double r1 = q_v[v] - (a11_v * dT + a12_v * dsigma);
      const double r2 = E_v * eps_rate + E * eps_rate_v[v] - (a21_v * dT + a22_v * dsigma);
      dT_v[v] = (r1 * a22 - a12 * r2) / det;
      dsigma_v[v] = (a11 * r2 - a21 * r1) / det;
    }
  }
  // ξ̇ = ξ_T Ṫ + ξ_σ σ̇ and the latent power L ξ̇.
  const double dxi = br.dxi_dT * dT + br.dxi_dsigma * dsigma;
  for (int v = 0; v < kVars; ++v) {
    const double dxi_v =
        xiT_v[v] * dT + xis_v[v] * dsigma + br.dxi_dT * dT_v[v] + br.dxi_dsigma * dsigma_v[v];
    d[P::dT][v] = dT_v[v];
    d[P::dsigma][v] = dsigma_v[v];
    d[P::latent][v] = L_v[v] * dxi + L * dxi_v;
  }

  // Eq. (12)–(13): J ω̇ = A r max(σ, 0) − k_s θ − (b_s + c) ω − m g L/2 sin θ + τ_stop.
  const double J = p_.inertia_kgm2();
  double stop_theta = 0.0, stop_omega = 0.0;  // ∂τ_stop/∂θ, ∂τ_stop/∂ω where the stop pushes
  if (m.contact == Contact::lower) {
    const double push = p_.stop_stiffness_Nm_per_rad * (p_.theta_min_rad - x.theta_rad) -
                        p_.stop_damping_Nms_per_rad * x.omega_rad_s;
    if (push > 0.0)
      stop_theta = -p_.stop_stiffness_Nm_per_rad, stop_omega = -p_.stop_damping_Nms_per_rad;
  } else if (m.contact == Contact::upper) {
    const double push = p_.stop_stiffness_Nm_per_rad * (x.theta_rad - p_.theta_max_rad) +
                        p_.stop_damping_Nms_per_rad * x.omega_rad_s;
    if (push > 0.0)
      stop_theta = -p_.stop_stiffness_Nm_per_rad, stop_omega = -p_.stop_damping_Nms_per_rad;
  }
  d[P::domega][P::sigma] = x.sigma_Pa > 0.0 ? p_.wire_area_m2 * p_.coupler_radius_m / J : 0.0;
  d[P::domega][P::theta] =
      (-p_.k_s_Nm_per_rad -
       p_.link_mass_kg * p_.gravity_m_per_s2 * 0.5 * p_.link_length_m * std::cos(x.theta_rad) +
       stop_theta) /
      J;
  d[P::domega][P::omega] = (-(p_.b_s_Nms_per_rad + p_.c_Nms_per_rad) + stop_omega) / J;
  return out;
}

}  // namespace smarm
