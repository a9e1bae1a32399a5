// Heat transfer of the wire, lumped over its whole length (paper eq. 1–2; docs/model.md §3.1).
// The latent heat of eq. (3)–(6) enters through dξ/dt, in Plant::rates().
#pragma once

#include "core/model/parameters.hpp"

namespace smarm {

/// Eq. (2): convection coefficient h = h0 + h2 T² with T in °C, W/(m² K).
double convection_W_per_m2K(const PlantParameters& p, double T_C);

/// Right-hand side of eq. (1)/(3): V²/R_wire − h(T) A_w (T − T_amb), in W. Its sign is the
/// sign of dT/dt, so it also decides heating against cooling.
double net_heating_power_W(const PlantParameters& p, double voltage_V, double T_C);

/// ∂/∂T of net_heating_power_W: −A_w (h0 + 3 h2 T² − 2 h2 T T_amb), W/K (docs/model.md §3.8).
double net_heating_power_dT_W_per_K(const PlantParameters& p, double T_C);

}  // namespace smarm
