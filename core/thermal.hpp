// Heat transfer of the wire, lumped over its whole length (paper eq. 1–6, model-spec §2).
#pragma once

#include "core/parameters.hpp"
#include "core/phase.hpp"

namespace smarm {

/// Eq. (2): convection coefficient h = h0 + h2 T² with T in °C, W/(m² K).
double convection_W_per_m2K(const PlantParameters& p, double T_C);

/// Right-hand side of eq. (1)/(3): V²/R_wire − h(T) A_w (T − T_amb), in W. Its sign is the
/// sign of dT/dt, so it also decides heating against cooling.
double net_heating_power_W(const PlantParameters& p, double voltage_V, double T_C);

/// Effective specific heat c_p* of eq. (3), J/(kg K): c_p with the latent-heat option off or
/// while no branch is transforming, else c_p plus the bell of eq. (4)–(6) over the active
/// branch's stress-shifted range, with ΔH per unit mass = ΔH / ρ, ρ = m_w / A.
double effective_specific_heat_J_per_kgK(const PlantParameters& p, const PhaseMemory& m, double T_C,
                                         double sigma_Pa);

}  // namespace smarm
