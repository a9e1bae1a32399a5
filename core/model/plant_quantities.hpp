// The quantities the plant's equations use beyond its parameters and its logged state
// (docs/model.md §3.7): convection, latent heat, the shifted temperatures and take-over
// points of the branches, modulus, torques, the direction's drives. Help ▸ Model shows them
// beside the equations; each is computed here from the equation that defines it.
#pragma once

#include <span>
#include <string_view>

#include "core/model/parameters.hpp"
#include "core/model/phase.hpp"

namespace smarm {

/// The plant at one instant as a sample gives it, in the core's units (SI, °C).
struct PlantPoint {
  double T_C = 25.0;
  double sigma_Pa = 0.0;
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
  double xi = 1.0;         ///< Martensite fraction.
  double voltage_V = 0.0;  ///< Applied voltage.
};

/// Every derived quantity, in the unit its row of plant_quantity_table() names.
struct PlantQuantities {
  // Heat transfer (§3.1).
  double R_wire_ohm = 0.0;         ///< R_wire = R l0.
  double m_kg = 0.0;               ///< m = m_w l0.
  double V_w_m3 = 0.0;             ///< V_w = A l0.
  double h_W_per_m2K = 0.0;        ///< Eq. (2): h(T) = h0 + h2 T².
  double P_el_W = 0.0;             ///< V²/R_wire.
  double P_conv_W = 0.0;           ///< h(T) A_w (T − T_amb).
  double T0_K = 0.0;               ///< Eq. (6): T° = (M_s + A_s)/2, kelvin.
  double T0_sigma_K = 0.0;         ///< Eq. (6): T°(σ) = (M_s + σ/C_M + A_s + σ/C_A)/2, kelvin.
  double dH_sigma_J_per_m3 = 0.0;  ///< Eq. (6): ΔH(σ) = ΔH T°(σ)/T°.
  double L_sigma_J = 0.0;          ///< L(σ) = ΔH(σ) V_w (whether or not the option is on).
  // Phase transformation (§3.2).
  double x_A_C = 0.0;  ///< T − σ/C_A.
  double x_M_C = 0.0;  ///< T − σ/C_M.
  double a_A_per_K = 0.0;
  double b_A_per_Pa = 0.0;
  double a_M_per_K = 0.0;
  double b_M_per_Pa = 0.0;
  double A_s_sigma_C = 0.0;  ///< A_s + σ/C_A: where heating starts at this stress.
  double A_f_sigma_C = 0.0;
  double M_s_sigma_C = 0.0;  ///< M_s + σ/C_M: where cooling starts at this stress.
  double M_f_sigma_C = 0.0;
  double dT_held_K_per_s = 0.0;  ///< dT/dt with ξ held: (P_el − P_conv)/(m c_p).
  double dx_A_K_per_s = 0.0;     ///< dx_A/dt with ξ held (the shifted rule's heating drive).
  double dx_M_K_per_s = 0.0;     ///< dx_M/dt with ξ held.
  double xi_h = 1.0;             ///< The held ξ the take-over points are for (the present ξ).
  double xi_M = 1.0;             ///< The heating branch's scale, as it is if it takes over now.
  double xi_A = 0.0;             ///< The cooling branch's scale, likewise.
  double take_over_A_C = 0.0;    ///< x*_A: heating follows once x_A reaches it (±inf: never).
  double take_over_M_C = 0.0;    ///< x*_M: cooling follows once x_M falls to it.
  // Constitutive model, kinematics, dynamics (§3.4–3.6).
  double E_Pa = 0.0;            ///< Eq. (10): E(ξ) = ξ E_M + (1 − ξ) E_A.
  double Omega_Pa = 0.0;        ///< Ω(ξ) = −E(ξ) ε_L.
  double eps_rate_per_s = 0.0;  ///< Eq. (11): dε/dt = −r ω / l0.
  double J_kgm2 = 0.0;          ///< J = m_link L²/3.
  double tau_w_Nm = 0.0;     ///< Eq. (13): τ_w = A σ r (a slack wire, σ ≤ 0, pulls nothing).
  double tau_stop_Nm = 0.0;  ///< §3.6: the end stop's torque, 0 out of contact.
};

/// The quantities at `x`, with the branch memory `memory` (the take-over points, the
/// scales; SampledPhaseMemory reads it from the samples). A wire at σ ≤ 0 whose taut stress
/// rate is not positive is slack (§3.4): its stress holds, and so dx/dt is dT/dt.
PlantQuantities plant_quantities(const PlantParameters& p, const PlantPoint& x,
                                 const PhaseMemory& memory);

/// One row: the symbol the equations write (docs/model.md §3.7), its unit there, what it
/// is, and its member.
struct PlantQuantityInfo {
  std::string_view symbol;
  std::string_view unit;
  std::string_view description;
  double PlantQuantities::*member;
};

/// Every member of PlantQuantities, in the order of docs/model.md §3.7.
std::span<const PlantQuantityInfo> plant_quantity_table();

}  // namespace smarm
