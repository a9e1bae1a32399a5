#include "core/thermal.hpp"

#include <cmath>

namespace smarm {
namespace {
constexpr double kKelvin = 273.15;
}

double convection_W_per_m2K(const PlantParameters& p, double T_C) {
  return p.h0_W_per_m2K + p.h2_W_per_m2K3 * T_C * T_C;  // eq. (2)
}

double net_heating_power_W(const PlantParameters& p, double voltage_V, double T_C) {
  return voltage_V * voltage_V / p.wire_resistance_ohm() -
         convection_W_per_m2K(p, T_C) * p.wire_surface_m2 * (T_C - p.T_amb_C);  // eq. (1)
}

double effective_specific_heat_J_per_kgK(const PlantParameters& p, const PhaseMemory& m, double T_C,
                                         double sigma_Pa) {
  if (!p.latent_heat || !m.following) return p.c_p_J_per_kgK;
  const bool heating = m.direction == Direction::heating;
  const double lo = heating ? p.A_s_C : p.M_f_C;
  const double hi = heating ? p.A_f_C : p.M_s_C;
  const double x = shifted_temperature_C(p, m.direction, T_C, sigma_Pa);
  if (x < lo || x > hi) return p.c_p_J_per_kgK;
  const double width = hi - lo;
  const double ln100 = std::log(100.0);
  const double eta = 2.0 * ln100 / width * std::abs(x - 0.5 * (lo + hi));  // η_1, η_2
  // Eq. (6) in kelvin: ΔH(σ) = ΔH T°(σ)/T°.
  const double T0_K = 0.5 * (p.M_s_C + p.A_s_C) + kKelvin;
  const double T0_sigma_K =
      0.5 * (p.M_s_C + sigma_Pa / p.C_M_Pa_per_K + p.A_s_C + sigma_Pa / p.C_A_Pa_per_K) + kKelvin;
  const double dH_J_per_kg =
      p.latent_heat_J_per_m3 / p.wire_density_kg_per_m3() * T0_sigma_K / T0_K;
  return p.c_p_J_per_kgK + dH_J_per_kg * ln100 / width * std::exp(-eta);  // eq. (4)/(5)
}

}  // namespace smarm
