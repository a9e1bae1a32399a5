// One output sample of a run, in the units people read (deg, V, °C, MPa), as in the CSV.
#pragma once

#include <array>
#include <string_view>

namespace smarm {

struct Sample {
  double t_s = 0.0;
  double theta_deg = 0.0;
  double theta_ref_deg = 0.0;  ///< NaN when the run has no reference.
  double voltage_V = 0.0;      ///< Applied (saturated) voltage.
  double temperature_C = 0.0;
  double martensite = 0.0;  ///< ξ in [0, 1].
  double stress_MPa = 0.0;
  double omega_deg_s = 0.0;
  double beta_hat = 0.0;          ///< β̂ of the adaptive controller, V (NaN for others).
  double error_deg = 0.0;         ///< θ_d − θ (NaN without reference).
  double energy_J = 0.0;          ///< ∫ V²/R_wire dt since t = 0.
  double saturated_time_s = 0.0;  ///< Time spent with the command beyond a voltage limit.
  double command_V = 0.0;         ///< Controller command before saturation.
  double latent_heat_J = 0.0;     ///< Latent heat released since t = 0 (absorbed when < 0).
};

/// CSV column names, in order: the required ones of the CLI first, then extras.
inline constexpr std::array<std::string_view, 14> kSampleColumns = {
    "t_s",        "theta_deg",        "theta_ref_deg", "voltage_V",    "temperature_C",
    "martensite", "stress_MPa",       "omega_deg_s",   "beta_hat",     "error_deg",
    "energy_J",   "saturated_time_s", "command_V",     "latent_heat_J"};

/// The sample's values in kSampleColumns order.
inline std::array<double, 14> values(const Sample& s) {
  return {s.t_s,        s.theta_deg,        s.theta_ref_deg, s.voltage_V,    s.temperature_C,
          s.martensite, s.stress_MPa,       s.omega_deg_s,   s.beta_hat,     s.error_deg,
          s.energy_J,   s.saturated_time_s, s.command_V,     s.latent_heat_J};
}

}  // namespace smarm
