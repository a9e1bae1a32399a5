// The FMU's variables (docs/fmu.md): what each is, its value reference and how it reads and
// writes the run. The value references are fixed numbers, not positions in a list, so that a
// model built against one version's FMU keeps working with the next: outputs 1–29, inputs
// 100–101, the plant's parameters 1000 + their row in plant_parameter_table() (a table rows
// are only ever appended to), the actuator's 1200–1202, a controller's gains
// 2000 + 100 · its kind's index + the gain's row (tests/fmu pins them).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

/// FMI 2.0's causality and variability (§2.2.7), the ones the FMU uses.
enum class FmuCausality { parameter, input, output };
enum class FmuVariability { fixed, tunable, continuous };
/// The FMI type a variable is read and written as (an Integer holds a choice's index, a
/// Boolean a flag; both travel as doubles inside).
enum class FmuType { real, integer, boolean };

/// Where a variable's value lives.
enum class FmuSource {
  sample,            ///< An output: a member of the Sample at the communication point.
  controller_state,  ///< An output: the law's state `index`.
  plant,             ///< plant_parameter_table()[index], in the table's unit.
  plant_latent_heat,
  plant_branch_rule,
  actuator,       ///< index 0 V_min, 1 V_max, 2 T_t.
  gain,           ///< The controller's parameter `key`.
  input_voltage,  ///< Plant-only: the wire voltage, held over each step.
  /// With the controller: the reference angle, held over each step, from the first time it is
  /// set (other than to its start value before the run); until then the scenario's.
  input_reference,
};

struct FmuVariable {
  unsigned vr = 0;
  std::string name;         ///< "theta_deg", "plant.A_s_C", "controller.K".
  std::string description;  ///< What it is, for the tool's variable browser.
  std::string unit;         ///< The project's unit string (fmu_unit() names it for FMI).
  FmuType type = FmuType::real;
  FmuCausality causality = FmuCausality::output;
  FmuVariability variability = FmuVariability::continuous;
  double start = 0.0;  ///< Parameters and inputs: the scenario's value.
  double min = 0.0, max = 0.0;
  bool has_range = false;  ///< min and max are the declared range.
  FmuSource source = FmuSource::sample;
  std::size_t index = 0;
  double Sample::*member = nullptr;  ///< FmuSource::sample.
  std::string key;                   ///< FmuSource::gain.
};

/// The value references of the inputs (docs/fmu.md).
inline constexpr unsigned kVoltageInputVr = 100;
inline constexpr unsigned kReferenceInputVr = 101;

/// The scenario the FMU's simulator runs: the scenario itself, or with `plant_only` its
/// plant driven by the input voltage (an open-loop controller holding 0 V to start).
Scenario fmu_model_scenario(const Scenario& scenario, bool plant_only);

/// Every variable of the FMU made from `scenario` (the model scenario of
/// fmu_model_scenario()), in value-reference order.
std::vector<FmuVariable> fmu_variables(const Scenario& scenario, bool plant_only);

/// A parameter's value in `s`, in the variable's unit (a flag 0 or 1, a choice its index).
double parameter_value(const FmuVariable& v, const Scenario& s);
/// Sets a parameter or an input in `s` (the input's held value becomes a constant signal).
void set_parameter_value(const FmuVariable& v, Scenario& s, double value);
/// An output's value in `sample`.
double output_value(const FmuVariable& v, const Sample& sample);

}  // namespace smarm
