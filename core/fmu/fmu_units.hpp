// The units of the FMU's variables as FMI 2.0 writes them (modelDescription.xml's
// <UnitDefinitions>): each of the project's unit strings ("°C", "V s/rad") with the name an
// FMI tool shows and its expression in SI base units, so that a tool can convert (a Modelica
// tool connects a "degC" output to a "K" input through the offset).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace smarm {

/// One unit: its FMI name and `value_SI = factor · value + offset` in the SI base units
/// kg^kg m^m s^s A^A K^K rad^rad (FMI 2.0 §2.2.2 <BaseUnit>).
struct FmuUnit {
  std::string_view project;  ///< As the project's tables write it: "°C", "V s/rad".
  std::string_view name;     ///< As the FMU declares it: "degC", "V.s/rad".
  int kg = 0, m = 0, s = 0, A = 0, K = 0, rad = 0;
  double factor = 1.0;
  double offset = 0.0;
};

/// Every unit the FMU's variables have.
std::span<const FmuUnit> fmu_units();
/// The FMI unit of a project unit string; nothing for a pure number ("" or "1") or a unit the
/// table does not know (a test holds every variable of every kind to the table).
const FmuUnit* fmu_unit(std::string_view project_unit);

}  // namespace smarm
