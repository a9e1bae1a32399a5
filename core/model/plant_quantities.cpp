#include "core/model/plant_quantities.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/base/units.hpp"
#include "core/model/thermal.hpp"
#include "core/model/transformation_temperatures.hpp"

namespace smarm {
namespace {

using Q = PlantQuantities;

// clang-format off
constexpr PlantQuantityInfo kQuantityTable[] = {
    {"R_wire", "Ω", "wire resistance, R l0", &Q::R_wire_ohm},
    {"m", "kg", "wire mass, m_w l0", &Q::m_kg},
    {"V_w", "m³", "wire volume, A l0", &Q::V_w_m3},
    {"h(T)", "W/(m² K)", "convection coefficient at T", &Q::h_W_per_m2K},
    {"P_el", "W", "electric power, V²/R_wire", &Q::P_el_W},
    {"P_conv", "W", "convection loss, h(T) A_w (T − T_amb)", &Q::P_conv_W},
    {"T°", "K", "mean transformation temperature at zero stress", &Q::T0_K},
    {"T°(σ)", "K", "mean transformation temperature at σ", &Q::T0_sigma_K},
    {"ΔH(σ)", "J/m³", "latent heat at σ, volumetric", &Q::dH_sigma_J_per_m3},
    {"L(σ)", "J", "latent heat of the whole wire at σ", &Q::L_sigma_J},
    {"x_A", "°C", "stress-shifted temperature of heating, T − σ/C_A", &Q::x_A_C},
    {"x_M", "°C", "stress-shifted temperature of cooling, T − σ/C_M", &Q::x_M_C},
    {"a_A", "1/K", "phase factor of heating, π/(A_f − A_s)", &Q::a_A_per_K},
    {"b_A", "1/Pa", "stress factor of heating, −a_A/C_A", &Q::b_A_per_Pa},
    {"a_M", "1/K", "phase factor of cooling, π/(M_s − M_f)", &Q::a_M_per_K},
    {"b_M", "1/Pa", "stress factor of cooling, −a_M/C_M", &Q::b_M_per_Pa},
    {"A_s(σ)", "°C", "austenite start at σ", &Q::A_s_sigma_C},
    {"A_f(σ)", "°C", "austenite finish at σ", &Q::A_f_sigma_C},
    {"M_s(σ)", "°C", "martensite start at σ", &Q::M_s_sigma_C},
    {"M_f(σ)", "°C", "martensite finish at σ", &Q::M_f_sigma_C},
    {"dT/dt", "K/s", "temperature rate with ξ held, (P_el − P_conv)/(m c_p)", &Q::dT_held_K_per_s},
    {"dx_A/dt", "K/s", "rate of x_A with ξ held", &Q::dx_A_K_per_s},
    {"dx_M/dt", "K/s", "rate of x_M with ξ held", &Q::dx_M_K_per_s},
    {"ξ_h", "", "held martensite fraction (the present ξ)", &Q::xi_h},
    {"ξ_M", "", "scale of the heating branch if it takes over now", &Q::xi_M},
    {"ξ_A", "", "scale of the cooling branch if it takes over now", &Q::xi_A},
    {"x*_A", "°C", "heating take-over point: heating follows once x_A reaches it", &Q::take_over_A_C},
    {"x*_M", "°C", "cooling take-over point: cooling follows once x_M falls to it", &Q::take_over_M_C},
    {"E(ξ)", "Pa", "Young's modulus of the mixture", &Q::E_Pa},
    {"Ω(ξ)", "Pa", "transformation coefficient, −E(ξ) ε_L", &Q::Omega_Pa},
    {"dε/dt", "1/s", "strain rate of the wire", &Q::eps_rate_per_s},
    {"J", "kg m²", "joint inertia, m_link L²/3", &Q::J_kgm2},
    {"τ_w", "N m", "wire torque on the joint", &Q::tau_w_Nm},
    {"τ_stop", "N m", "end-stop torque (0 out of contact)", &Q::tau_stop_Nm},
};
// clang-format on

}  // namespace

std::span<const PlantQuantityInfo> plant_quantity_table() { return kQuantityTable; }

PlantQuantities plant_quantities(const PlantParameters& p, const PlantPoint& x,
                                 const PhaseMemory& memory) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kKelvin = units::kKelvinOffset;
  PlantQuantities q;
  q.R_wire_ohm = p.wire_resistance_ohm();
  q.m_kg = p.wire_mass_kg();
  q.V_w_m3 = p.wire_area_m2 * p.wire_length_m;
  q.h_W_per_m2K = convection_W_per_m2K(p, x.T_C);  // eq. (2)
  q.P_el_W = x.voltage_V * x.voltage_V / q.R_wire_ohm;
  q.P_conv_W = q.h_W_per_m2K * p.wire_surface_m2 * (x.T_C - p.T_amb_C);
  // Eq. (6), in kelvin.
  q.T0_K = 0.5 * (p.M_s_C + p.A_s_C) + kKelvin;
  q.T0_sigma_K =
      0.5 * (p.M_s_C + x.sigma_Pa / p.C_M_Pa_per_K + p.A_s_C + x.sigma_Pa / p.C_A_Pa_per_K) +
      kKelvin;
  q.dH_sigma_J_per_m3 = p.latent_heat_J_per_m3 * q.T0_sigma_K / q.T0_K;
  q.L_sigma_J = q.dH_sigma_J_per_m3 * q.V_w_m3;

  q.x_A_C = shifted_temperature_C(p, Direction::heating, x.T_C, x.sigma_Pa);
  q.x_M_C = shifted_temperature_C(p, Direction::cooling, x.T_C, x.sigma_Pa);
  q.a_A_per_K = kPi / (p.A_f_C - p.A_s_C);  // eq. (7)
  q.b_A_per_Pa = -q.a_A_per_K / p.C_A_Pa_per_K;
  q.a_M_per_K = kPi / (p.M_s_C - p.M_f_C);  // eq. (8)
  q.b_M_per_Pa = -q.a_M_per_K / p.C_M_Pa_per_K;
  const TransformationTemperatures shifted = transformation_temperatures(p, x.sigma_Pa);
  q.A_s_sigma_C = shifted.A_s_C;
  q.A_f_sigma_C = shifted.A_f_C;
  q.M_s_sigma_C = shifted.M_s_C;
  q.M_f_sigma_C = shifted.M_f_C;

  q.E_Pa = x.xi * p.E_M_Pa + (1.0 - x.xi) * p.E_A_Pa;  // eq. (10)
  q.Omega_Pa = -q.E_Pa * p.eps_L;
  q.eps_rate_per_s = -p.coupler_radius_m * x.omega_rad_s / p.wire_length_m;  // eq. (11)

  // The direction's drives (§3.2) come from the rates with ξ held: eq. (1) without its
  // latent term, and eq. (9) without its dξ/dt term, unless the wire is slack (§3.4).
  q.dT_held_K_per_s = (q.P_el_W - q.P_conv_W) / (q.m_kg * p.c_p_J_per_kgK);
  const double taut_rate = q.E_Pa * q.eps_rate_per_s + p.Theta_Pa_per_K * q.dT_held_K_per_s;
  const bool slack = x.sigma_Pa <= 0.0 && !(taut_rate > 0.0);
  const double dsigma = slack ? 0.0 : taut_rate;
  q.dx_A_K_per_s = q.dT_held_K_per_s - dsigma / p.C_A_Pa_per_K;
  q.dx_M_K_per_s = q.dT_held_K_per_s - dsigma / p.C_M_Pa_per_K;

  q.xi_h = memory.xi;
  q.xi_M = memory.scale(Direction::heating);
  q.xi_A = memory.scale(Direction::cooling);
  q.take_over_A_C = take_over_C(p, memory, Direction::heating);
  q.take_over_M_C = take_over_C(p, memory, Direction::cooling);

  q.J_kgm2 = p.inertia_kgm2();
  q.tau_w_Nm = p.wire_area_m2 * std::max(x.sigma_Pa, 0.0) * p.coupler_radius_m;  // eq. (13)
  if (x.theta_rad < p.theta_min_rad) {
    q.tau_stop_Nm = std::max(0.0, p.stop_stiffness_Nm_per_rad * (p.theta_min_rad - x.theta_rad) -
                                      p.stop_damping_Nms_per_rad * x.omega_rad_s);
  } else if (x.theta_rad > p.theta_max_rad) {
    q.tau_stop_Nm = -std::max(0.0, p.stop_stiffness_Nm_per_rad * (x.theta_rad - p.theta_max_rad) +
                                       p.stop_damping_Nms_per_rad * x.omega_rad_s);
  }
  return q;
}

}  // namespace smarm
