// One output sample of a run, in the units people read (deg, V, °C, MPa), as in the CSV.
#pragma once

#include <array>
#include <limits>
#include <string_view>

#include "core/control/controller_settings.hpp"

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
  double error_deg = 0.0;         ///< θ_d − θ (NaN without reference).
  double energy_J = 0.0;          ///< ∫ V²/R_wire dt since t = 0.
  double saturated_time_s = 0.0;  ///< Time spent with the command beyond a voltage limit.
  double command_V = 0.0;         ///< Controller command before saturation.
  double latent_heat_J = 0.0;     ///< Latent heat released since t = 0 (absorbed when < 0).
  /// The law that ran: its index in controller_kinds() (core/control/controller_registry.hpp), or
  /// −1 when not known (a log from elsewhere).
  int controller_kind = -1;
  /// That law's states, in the order of its kind's `states`; NaN beyond them.
  std::array<double, kMaxControllerStates> controller_state = nan_states();

 private:
  static constexpr std::array<double, kMaxControllerStates> nan_states() {
    std::array<double, kMaxControllerStates> a{};
    for (double& v : a) v = std::numeric_limits<double>::quiet_NaN();
    return a;
  }
};

/// One logged quantity: its CSV column (name and unit in one), the symbol and unit people
/// read, what it is, and the member that holds it. The CSV header, writer and reader, the
/// plots' curves and docs/model.md §8 all follow this table, in this order; a new logged
/// quantity is a member of Sample and a row here. The controller's states follow these
/// columns, named by its kind.
struct SampleField {
  std::string_view column;  ///< "theta_deg"
  std::string_view symbol;  ///< "θ"
  std::string_view unit;    ///< "deg" (empty: a pure number)
  std::string_view description;
  double Sample::*member;
};

inline constexpr auto kSampleFields = std::to_array<SampleField>({
    {"t_s", "t", "s", "simulated time", &Sample::t_s},
    {"theta_deg", "θ", "deg", "joint angle", &Sample::theta_deg},
    {"theta_ref_deg", "θ_d", "deg", "reference angle (nan without one)", &Sample::theta_ref_deg},
    {"voltage_V", "V", "V", "applied (saturated) voltage", &Sample::voltage_V},
    {"temperature_C", "T", "°C", "wire temperature", &Sample::temperature_C},
    {"martensite", "ξ", "", "martensite fraction", &Sample::martensite},
    {"stress_MPa", "σ", "MPa", "wire stress", &Sample::stress_MPa},
    {"omega_deg_s", "ω", "deg/s", "joint rate", &Sample::omega_deg_s},
    {"error_deg", "e", "deg", "θ_d − θ (nan without a reference)", &Sample::error_deg},
    {"energy_J", "E", "J", "∫ V²/R_wire dt since t = 0", &Sample::energy_J},
    {"saturated_time_s", "t_sat", "s", "time with the command beyond a limit",
     &Sample::saturated_time_s},
    {"command_V", "u", "V", "controller command before saturation", &Sample::command_V},
    {"latent_heat_J", "E_lat", "J", "latent heat released since t = 0 (absorbed: < 0)",
     &Sample::latent_heat_J},
});
inline constexpr std::size_t kNumSampleFields = kSampleFields.size();

/// The sample's values in kSampleFields order.
inline std::array<double, kNumSampleFields> values(const Sample& s) {
  std::array<double, kNumSampleFields> v{};
  for (std::size_t i = 0; i < kNumSampleFields; ++i) v[i] = s.*kSampleFields[i].member;
  return v;
}

/// The field of a CSV column name, if it is one.
inline const SampleField* sample_field(std::string_view column) {
  for (const SampleField& f : kSampleFields) {
    if (f.column == column) return &f;
  }
  return nullptr;
}

}  // namespace smarm
