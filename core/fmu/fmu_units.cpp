#include "core/fmu/fmu_units.hpp"

#include <numbers>

namespace smarm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Volt = kg m² s⁻³ A⁻¹, ohm = kg m² s⁻³ A⁻², joule = kg m² s⁻², watt = kg m² s⁻³,
// pascal = kg m⁻¹ s⁻², newton metre = kg m² s⁻².
constexpr std::array kUnits = std::to_array<FmuUnit>({
    {"s", "s", 0, 0, 1},
    {"m", "m", 0, 1},
    {"kg", "kg", 1},
    {"m²", "m2", 0, 2},
    {"kg/m", "kg/m", 1, -1},
    {"m/s²", "m/s2", 0, 1, -2},
    {"deg", "deg", 0, 0, 0, 0, 0, 1, kDeg},
    {"deg/s", "deg/s", 0, 0, -1, 0, 0, 1, kDeg},
    {"rad", "rad", 0, 0, 0, 0, 0, 1},
    {"rad/s", "rad/s", 0, 0, -1, 0, 0, 1},
    {"1/s", "1/s", 0, 0, -1},
    {"°C", "degC", 0, 0, 0, 0, 1, 0, 1.0, 273.15},
    {"V", "V", 1, 2, -3, -1},
    {"J", "J", 1, 2, -2},
    {"Pa", "Pa", 1, -1, -2},
    {"MPa", "MPa", 1, -1, -2, 0, 0, 0, 1e6},
    {"Pa/K", "Pa/K", 1, -1, -2, 0, -1},
    {"J/(kg K)", "J/(kg.K)", 0, 2, -2, 0, -1},
    {"J/m³", "J/m3", 1, -1, -2},
    {"Ω/m", "Ohm/m", 1, 1, -3, -2},
    {"W/(m² K)", "W/(m2.K)", 1, 0, -3, 0, -1},
    {"W/(m² K³)", "W/(m2.K3)", 1, 0, -3, 0, -3},
    {"N m/rad", "N.m/rad", 1, 2, -2, 0, 0, -1},
    {"N m s/rad", "N.m.s/rad", 1, 2, -1, 0, 0, -1},
    {"V s/rad", "V.s/rad", 1, 2, -2, -1, 0, -1},
    {"V/rad", "V/rad", 1, 2, -3, -1, 0, -1},
    {"V/(rad s)", "V/(rad.s)", 1, 2, -4, -1, 0, -1},
    {"rad/V", "rad/V", -1, -2, 3, 1, 0, 1},
});

}  // namespace

std::span<const FmuUnit> fmu_units() { return kUnits; }

const FmuUnit* fmu_unit(std::string_view project_unit) {
  for (const FmuUnit& u : kUnits)
    if (u.project == project_unit) return &u;
  return nullptr;
}

}  // namespace smarm
