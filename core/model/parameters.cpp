#include "core/model/parameters.hpp"
#include "core/base/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/base/text.hpp"

namespace smarm {
namespace {

constexpr double kDeg = units::kRadPerDeg;  // a scenario's degrees to the stored radians
constexpr PlantRule kPositive = PlantRule::positive;
constexpr PlantRule kNonNegative = PlantRule::non_negative;
constexpr PlantRule kAboveZero = PlantRule::above_absolute_zero;
constexpr PlantRule kAny = PlantRule::any;
constexpr double kLowest = -std::numeric_limits<double>::infinity();  // the rule is the bound

// clang-format off
constexpr PlantParameterInfo kPlantTable[] = {
    {"E_M_Pa", "E_M", "Young's modulus of martensite", "Pa", &PlantParameters::E_M_Pa, 1.0, kPositive, 1e6, 1e12},
    {"E_A_Pa", "E_A", "Young's modulus of austenite", "Pa", &PlantParameters::E_A_Pa, 1.0, kPositive, 1e6, 1e12},
    {"A_s_C", "A_s", "Austenite start temperature (zero stress)", "°C", &PlantParameters::A_s_C, 1.0, kAboveZero, kLowest, 1500},
    {"A_f_C", "A_f", "Austenite finish temperature (zero stress)", "°C", &PlantParameters::A_f_C, 1.0, kAboveZero, kLowest, 1500},
    {"M_s_C", "M_s", "Martensite start temperature (zero stress)", "°C", &PlantParameters::M_s_C, 1.0, kAboveZero, kLowest, 1500},
    {"M_f_C", "M_f", "Martensite finish temperature (zero stress)", "°C", &PlantParameters::M_f_C, 1.0, kAboveZero, kLowest, 1500},
    {"C_A_Pa_per_K", "C_A", "Stress influence coefficient, austenite", "Pa/K", &PlantParameters::C_A_Pa_per_K, 1.0, kPositive, 1e5, 1e9},
    {"C_M_Pa_per_K", "C_M", "Stress influence coefficient, martensite", "Pa/K", &PlantParameters::C_M_Pa_per_K, 1.0, kPositive, 1e5, 1e9},
    {"eps_L", "ε_L", "Maximum recoverable strain", "1", &PlantParameters::eps_L, 1.0, kPositive},
    {"Theta_Pa_per_K", "Θ", "Thermal coefficient of eq. (9)", "Pa/K", &PlantParameters::Theta_Pa_per_K, 1.0, kAny, -1e9, 1e9},
    {"c_p_J_per_kgK", "c_p", "Specific heat", "J/(kg K)", &PlantParameters::c_p_J_per_kgK, 1.0, kPositive, 1, 1e5},
    {"latent_heat_J_per_m3", "ΔH", "Latent heat of transformation, volumetric", "J/m³", &PlantParameters::latent_heat_J_per_m3, 1.0, kNonNegative, 0, 1e10},
    {"wire_area_m2", "A", "Wire cross-section", "m²", &PlantParameters::wire_area_m2, 1.0, kPositive, 1e-12, 1e-2},
    {"wire_surface_m2", "A_w", "Wire surface (whole wire)", "m²", &PlantParameters::wire_surface_m2, 1.0, kPositive, 1e-9, 100},
    {"wire_mass_per_length_kg_per_m", "m_w", "Wire mass per unit length", "kg/m", &PlantParameters::wire_mass_per_length_kg_per_m, 1.0, kPositive, 1e-9, 1e3},
    {"wire_resistance_ohm_per_m", "R", "Wire resistance per unit length", "Ω/m", &PlantParameters::wire_resistance_ohm_per_m, 1.0, kPositive, 1e-6, 1e7},
    {"wire_length_m", "l0", "Wire length", "m", &PlantParameters::wire_length_m, 1.0, kPositive, 1e-4, 1e3},
    {"h0_W_per_m2K", "h0", "Convection coefficient, constant term", "W/(m² K)", &PlantParameters::h0_W_per_m2K, 1.0, kNonNegative, 0, 1e6},
    {"h2_W_per_m2K3", "h2", "Convection coefficient, quadratic term", "W/(m² K³)", &PlantParameters::h2_W_per_m2K3, 1.0, kNonNegative, 0, 1},
    {"T_amb_C", "T_amb", "Ambient temperature", "°C", &PlantParameters::T_amb_C, 1.0, kAboveZero, kLowest, 1500},
    {"coupler_radius_m", "r", "Coupler radius", "m", &PlantParameters::coupler_radius_m, 1.0, kPositive, 1e-5, 1},
    {"k_s_Nm_per_rad", "k_s", "Torsional spring stiffness", "N m/rad", &PlantParameters::k_s_Nm_per_rad, 1.0, kNonNegative, 0, 1e4},
    {"b_s_Nms_per_rad", "b_s", "Spring friction", "N m s/rad", &PlantParameters::b_s_Nms_per_rad, 1.0, kNonNegative, 0, 1e4},
    {"c_Nms_per_rad", "c", "Joint viscous coefficient", "N m s/rad", &PlantParameters::c_Nms_per_rad, 1.0, kNonNegative, 0, 1e4},
    {"link_mass_kg", "m_link", "Moving link mass", "kg", &PlantParameters::link_mass_kg, 1.0, kPositive, 1e-6, 1e3},
    {"link_length_m", "L", "Moving link length", "m", &PlantParameters::link_length_m, 1.0, kPositive, 1e-3, 100},
    {"fixed_link_length_m", "L_0", "Fixed link length (drawing only)", "m", &PlantParameters::fixed_link_length_m, 1.0, kNonNegative, 0, 100},
    {"gravity_m_per_s2", "g", "Gravity", "m/s²", &PlantParameters::gravity_m_per_s2, 1.0, kNonNegative, 0, 1e3},
    {"theta_min_deg", "θ_min", "Lower end stop", "deg", &PlantParameters::theta_min_rad, kDeg},
    {"theta_max_deg", "θ_max", "Upper end stop", "deg", &PlantParameters::theta_max_rad, kDeg},
    {"stop_stiffness_Nm_per_rad", "k_stop", "End-stop stiffness", "N m/rad", &PlantParameters::stop_stiffness_Nm_per_rad, 1.0, kPositive, 1e-3, 1e7},
    {"stop_damping_Nms_per_rad", "b_stop", "End-stop damping", "N m s/rad", &PlantParameters::stop_damping_Nms_per_rad, 1.0, kNonNegative, 0, 1e4},
};
// clang-format on

std::string plant_key(std::string_view key) { return "plant." + std::string(key); }

// Shows a stored value in the unit of its scenario key.
double shown(const PlantParameters& p, std::string_view key) {
  for (const auto& info : kPlantTable) {
    if (info.key == key) return p.*info.member / info.to_si;
  }
  return std::nan("");
}

}  // namespace

std::span<const PlantParameterInfo> plant_parameter_table() { return kPlantTable; }

std::string_view to_string(BranchRule r) {
  switch (r) {
    case BranchRule::temperature:
      return "temperature";
    case BranchRule::shifted_temperature:
      return "shifted_temperature";
  }
  return "temperature";
}

std::vector<ParameterError> validate(const PlantParameters& p) {
  std::vector<ParameterError> errors;
  for (const auto& info : kPlantTable) {
    if (!std::isfinite(p.*info.member)) {
      errors.push_back({plant_key(info.key), "must be a finite number"});
    }
  }
  if (!errors.empty()) return errors;  // the order rules below assume finite numbers

  auto require = [&](bool ok, std::string_view key, std::string message) {
    if (!ok) errors.push_back({plant_key(key), std::move(message)});
  };
  // The rules of the table's column, one rule at a time, around the rules between
  // parameters: that order decides which error comes first, and it has always been this one.
  auto each_with = [&](PlantRule rule, auto check) {
    for (const auto& info : kPlantTable) {
      if (info.rule == rule) check(info.key, p.*info.member / info.to_si);
    }
  };
  each_with(PlantRule::positive, [&](std::string_view key, double v) {
    require(v > 0.0, key, "must be positive (got " + num(v) + ")");
  });
  each_with(PlantRule::non_negative, [&](std::string_view key, double v) {
    require(v >= 0.0, key, "must not be negative (got " + num(v) + ")");
  });
  require(p.h0_W_per_m2K > 0.0 || p.h2_W_per_m2K3 > 0.0, "h0_W_per_m2K",
          "h0 and h2 cannot both be zero: the wire could never cool");
  require(p.eps_L < 1.0, "eps_L", "must be below 1 (got " + num(p.eps_L) + ")");
  require(
      p.A_f_C > p.A_s_C, "A_f_C",
      "must be greater than plant.A_s_C (" + num(p.A_s_C) + " °C, got " + num(p.A_f_C) + " °C)");
  require(
      p.M_s_C > p.M_f_C, "M_s_C",
      "must be greater than plant.M_f_C (" + num(p.M_f_C) + " °C, got " + num(p.M_s_C) + " °C)");
  each_with(PlantRule::above_absolute_zero, [&](std::string_view key, double v) {
    require(v > -units::kKelvinOffset, key, "must be above absolute zero (got " + num(v) + " °C)");
  });
  require(p.theta_max_rad > p.theta_min_rad, "theta_max_deg",
          "must be greater than plant.theta_min_deg (" + num(shown(p, "theta_min_deg")) +
              "°, got " + num(shown(p, "theta_max_deg")) + "°)");
  require(p.theta_min_rad >= -std::numbers::pi && p.theta_max_rad <= std::numbers::pi,
          "theta_max_deg", "the end stops must lie within -180° … 180°");
  // Last, and only for a value that kept its rule: one error a value.
  for (const auto& info : kPlantTable) {
    const std::string key = plant_key(info.key);
    const bool reported = std::any_of(errors.begin(), errors.end(),
                                      [&](const ParameterError& e) { return e.field == key; });
    const double v = p.*info.member / info.to_si;
    if (reported) continue;
    std::string unit;  // after the number: "1500 °C", "0.023" (dimensionless)
    if (info.unit != "1") unit.append(" ").append(info.unit);
    if (v < info.min) {
      errors.push_back({key, "must be at least " + num(info.min) + unit + " (got " + num(v) + ")"});
    } else if (v > info.max) {
      errors.push_back({key, "must be at most " + num(info.max) + unit + " (got " + num(v) + ")"});
    }
  }
  return errors;
}

}  // namespace smarm
