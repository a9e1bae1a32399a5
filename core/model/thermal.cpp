#include "core/model/thermal.hpp"

#include <cmath>

namespace smarm {

double convection_W_per_m2K(const PlantParameters& p, double T_C) {
  return p.h0_W_per_m2K + p.h2_W_per_m2K3 * T_C * T_C;  // eq. (2)
}

double net_heating_power_W(const PlantParameters& p, double voltage_V, double T_C) {
  return voltage_V * voltage_V / p.wire_resistance_ohm() -
         convection_W_per_m2K(p, T_C) * p.wire_surface_m2 * (T_C - p.T_amb_C);  // eq. (1)
}

double net_heating_power_dT_W_per_K(const PlantParameters& p, double T_C) {
  // d/dT [h(T) (T − T_amb)] = h(T) + 2 h2 T (T − T_amb).
  return -(convection_W_per_m2K(p, T_C) + 2.0 * p.h2_W_per_m2K3 * T_C * (T_C - p.T_amb_C)) *
         p.wire_surface_m2;
}

}  // namespace smarm
