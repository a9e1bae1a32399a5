// Model parameters of the SMA-actuated arm (docs/model.md §2), as plain data with defaults.
//
// Everything is SI (m, kg, s, Pa, V, rad) except temperatures, which are in °C as in the
// model specification. docs/model.md lists every field with its scenario key and unit.
#pragma once

#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/units.hpp"

namespace smarm {

/// What decides whether the wire is heating or cooling, for the phase model (docs/model.md
/// §3.2): the paper's sign of dT/dt (`temperature`), or the stress-shifted temperature
/// x = T − σ/C that physically drives the transformation (`shifted_temperature`).
enum class BranchRule { temperature, shifted_temperature };
/// Every rule, in the order messages list them.
inline constexpr BranchRule kBranchRules[] = {BranchRule::temperature,
                                              BranchRule::shifted_temperature};
std::string_view to_string(BranchRule r);

/// Physical parameters of the wire, the joint and the link (docs/model.md §2). Each number is
/// a row of plant_parameter_table() too (a test counts the members).
struct PlantParameters {
  // Wire material.
  double E_M_Pa = 28e9;        ///< Young's modulus, martensite.
  double E_A_Pa = 75e9;        ///< Young's modulus, austenite.
  double A_s_C = 88.0;         ///< Austenite start at zero stress.
  double A_f_C = 98.0;         ///< Austenite finish at zero stress.
  double M_s_C = 72.0;         ///< Martensite start at zero stress.
  double M_f_C = 62.0;         ///< Martensite finish at zero stress.
  double C_A_Pa_per_K = 10e6;  ///< Stress influence coefficient, austenite.
  double C_M_Pa_per_K = 10e6;  ///< Stress influence coefficient, martensite.
  double eps_L = 0.023;        ///< Maximum recoverable strain (ε_L, also ε_0 in Ω = −E ε_0).
  double Theta_Pa_per_K = -0.055e6;         ///< Thermal coefficient Θ of eq. (9).
  double c_p_J_per_kgK = 320.0;             ///< Specific heat.
  double latent_heat_J_per_m3 = 0.06183e9;  ///< ΔH, volumetric (0.06183 J/mm³).
  /// Latent heat of the transformation in the heat balance, m c_p dT/dt = … + ΔH(σ) V_w dξ/dt
  /// (docs/model.md §3.1); off gives the paper's eq. (1).
  bool latent_heat = false;
  BranchRule branch_rule = BranchRule::temperature;

  // Wire geometry and environment.
  double wire_area_m2 = 4.9e-8;                   ///< Cross-section A (also A in eq. 13).
  double wire_surface_m2 = 290.45e-6;             ///< Surface A_w of the whole wire.
  double wire_mass_per_length_kg_per_m = 6.8e-4;  ///< m_w.
  double wire_resistance_ohm_per_m = 20.0;        ///< R per unit length.
  double wire_length_m = 0.37;                    ///< l0.
  double h0_W_per_m2K = 20.0;                     ///< Convection h = h0 + h2 T² (T in °C).
  double h2_W_per_m2K3 = 0.001;
  double T_amb_C = 25.0;  ///< Ambient temperature.

  // Joint and link.
  double coupler_radius_m = 7.5e-3;                    ///< r.
  double k_s_Nm_per_rad = 0.0018 * units::kDegPerRad;  ///< Torsional spring.
  double b_s_Nms_per_rad = 0.5;                        ///< Spring friction.
  double c_Nms_per_rad = 0.1;                          ///< Joint viscous term C.
  double link_mass_kg = 0.015;                         ///< Moving link mass.
  double link_length_m = 0.150;                        ///< Moving link length L.
  double fixed_link_length_m = 0.100;                  ///< Fixed (base) link length; geometry only.
  double gravity_m_per_s2 = 9.81;
  double theta_min_rad = 0.0;                       ///< Lower end stop.
  double theta_max_rad = 85.0 * units::kRadPerDeg;  ///< Upper end stop.
  double stop_stiffness_Nm_per_rad = 100.0;         ///< Stiffness of the end stops.
  double stop_damping_Nms_per_rad = 0.2;  ///< Damping of the end stops (while in contact).

  // Derived quantities.
  double wire_mass_kg() const { return wire_mass_per_length_kg_per_m * wire_length_m; }
  double wire_resistance_ohm() const { return wire_resistance_ohm_per_m * wire_length_m; }
  double wire_density_kg_per_m3() const { return wire_mass_per_length_kg_per_m / wire_area_m2; }
  /// Joint inertia J = m L² / 3 (thin rod about its end).
  double inertia_kgm2() const { return link_mass_kg * link_length_m * link_length_m / 3.0; }

  bool operator==(const PlantParameters&) const = default;
};

/// One broken rule: the scenario key of the offending field and what is wrong with it.
struct ParameterError {
  std::string field;    ///< Dotted scenario key, e.g. "plant.A_f_C".
  std::string message;  ///< The rule, e.g. "must be greater than plant.A_s_C (88)".
};

/// Returns every rule the plant parameters break (empty when they are usable): each
/// number's rule and plausible range, and the rules between them.
std::vector<ParameterError> validate(const PlantParameters& p);

/// The rule of one parameter alone (validate() adds the rules between parameters).
enum class PlantRule {
  any,
  positive,
  non_negative,
  above_absolute_zero,  ///< A temperature in °C above −273.15.
};

/// Descriptor of one numeric plant parameter, for scenario I/O and parameter editors.
struct PlantParameterInfo {
  std::string_view key;             ///< Scenario key (unit suffix included), e.g. "A_s_C".
  std::string_view symbol;          ///< Symbol as in the paper, e.g. "A_s".
  std::string_view description;     ///< What it is, for tooltips and docs.
  std::string_view unit;            ///< Unit of the scenario value, e.g. "°C".
  double PlantParameters::*member;  ///< Field in PlantParameters.
  double to_si;  ///< Scenario value × to_si = stored value (π/180 for degrees, else 1).
  PlantRule rule = PlantRule::any;  ///< On the scenario value; every one must be finite.
  /// The plausible range of the scenario value, closed (docs/model.md §2): generously
  /// around every wire and arm the model describes, and far inside what a double holds, so
  /// that 1e308 is refused here instead of overflowing inside the solver. The rule is
  /// checked first (a negative length is "must be positive").
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

/// All numeric plant parameters, in documentation order. `latent_heat` (a bool) and
/// `branch_rule` are apart; the plant's description for scenario files
/// (core/scenario/scenario_fields.hpp) is this table and those two.
std::span<const PlantParameterInfo> plant_parameter_table();

}  // namespace smarm
