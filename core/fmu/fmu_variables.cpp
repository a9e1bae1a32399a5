#include "core/fmu/fmu_variables.hpp"

#include <algorithm>
#include <cmath>

#include "core/control/controller_registry.hpp"

namespace smarm {
namespace {

// The outputs: which Sample member each is, and its value reference (never reused).
struct OutputRow {
  unsigned vr;
  std::string_view name;
  std::string_view column;  ///< Its kSampleFields row, for the unit and the description.
  bool with_controller_only;
};
constexpr OutputRow kOutputs[] = {
    {1, "theta_deg", "theta_deg", false},
    {2, "omega_deg_s", "omega_deg_s", false},
    {3, "temperature_C", "temperature_C", false},
    {4, "martensite", "martensite", false},
    {5, "stress_MPa", "stress_MPa", false},
    {6, "applied_voltage_V", "voltage_V", false},
    {7, "command_V", "command_V", true},
    {8, "theta_ref_deg", "theta_ref_deg", true},
    {9, "error_deg", "error_deg", true},
    {10, "energy_J", "energy_J", false},
    {11, "saturated_time_s", "saturated_time_s", false},
    {12, "latent_heat_J", "latent_heat_J", false},
};
constexpr unsigned kControllerStateVr = 20;
constexpr unsigned kPlantVr = 1000;
constexpr unsigned kLatentHeatVr = 1100;
constexpr unsigned kBranchRuleVr = 1101;
constexpr unsigned kActuatorVr = 1200;
constexpr unsigned kGainVr = 2000;

std::size_t kind_index(std::string_view type) {
  const auto& kinds = controller_kinds();
  for (std::size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i].type == type) return i;
  return kinds.size();
}

FmuVariable parameter(unsigned vr, std::string name, std::string description, std::string unit) {
  FmuVariable v;
  v.vr = vr;
  v.name = std::move(name);
  v.description = std::move(description);
  v.unit = std::move(unit);
  v.causality = FmuCausality::parameter;
  v.variability = FmuVariability::tunable;
  return v;
}

SignalSpec constant(double value) {
  SignalSpec s;
  s.type = SignalType::constant;
  s.offset = value;
  return s;
}

}  // namespace

Scenario fmu_model_scenario(const Scenario& scenario, bool plant_only) {
  Scenario s = scenario;
  s.compare.clear();
  s.compare_colours.clear();
  if (plant_only) {
    s.controller = default_controller_settings("open_loop");
    s.controller.voltage = constant(0.0);
  }
  return s;
}

std::vector<FmuVariable> fmu_variables(const Scenario& s, bool plant_only) {
  std::vector<FmuVariable> vars;
  for (const OutputRow& row : kOutputs) {
    if (plant_only && row.with_controller_only) continue;
    const SampleField* f = sample_field(row.column);
    FmuVariable v;
    v.vr = row.vr;
    v.name = row.name;
    v.description = std::string(f->description);
    v.unit = std::string(f->unit);
    v.member = f->member;
    vars.push_back(std::move(v));
  }
  const ControllerKind* kind = find_controller_kind(s.controller.type);
  const std::size_t ki = kind_index(s.controller.type);
  if (!plant_only && kind) {
    for (std::size_t j = 0; j < kind->states.size(); ++j) {
      FmuVariable v;
      v.vr = kControllerStateVr + static_cast<unsigned>(j);
      v.name = "controller." + std::string(kind->states[j]);
      v.description = "state of the " + std::string(kind->name) + " law";
      v.unit = std::string(kind->state_units[j]);
      v.source = FmuSource::controller_state;
      v.index = j;
      vars.push_back(std::move(v));
    }
  }
  {
    FmuVariable v;
    if (plant_only) {
      v.vr = kVoltageInputVr;
      v.name = "voltage_V";
      v.description = "wire voltage, held over each step (clamped to the actuator's limits)";
      v.unit = "V";
      v.source = FmuSource::input_voltage;
    } else {
      v.vr = kReferenceInputVr;
      v.name = "reference_deg";
      v.description =
          "reference angle, held over each step; until it is first set, the scenario's own";
      v.unit = "deg";
      v.source = FmuSource::input_reference;
      v.start = s.reference ? Signal(*s.reference).value(0.0) : 0.0;
    }
    v.causality = FmuCausality::input;
    v.variability = FmuVariability::continuous;
    vars.push_back(std::move(v));
  }
  const auto table = plant_parameter_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    FmuVariable v =
        parameter(kPlantVr + static_cast<unsigned>(i), "plant." + std::string(table[i].key),
                  std::string(table[i].description), std::string(table[i].unit));
    v.source = FmuSource::plant;
    v.index = i;
    if (std::isfinite(table[i].min) && std::isfinite(table[i].max)) {
      v.min = table[i].min;
      v.max = table[i].max;
      v.has_range = true;
    }
    vars.push_back(std::move(v));
  }
  {
    FmuVariable v = parameter(kLatentHeatVr, "plant.latent_heat",
                              "latent heat of the transformation in the heat balance", "");
    v.type = FmuType::boolean;
    v.source = FmuSource::plant_latent_heat;
    vars.push_back(std::move(v));
    FmuVariable b = parameter(kBranchRuleVr, "plant.branch_rule",
                              "branch rule of the phase model: 0 temperature, 1 "
                              "shifted_temperature (docs/model.md)",
                              "");
    b.type = FmuType::integer;
    b.source = FmuSource::plant_branch_rule;
    b.min = 0;
    b.max = static_cast<double>(std::size(kBranchRules) - 1);
    b.has_range = true;
    vars.push_back(std::move(b));
  }
  const char* actuator[][3] = {
      {"actuator.v_min_V", "lower voltage limit", "V"},
      {"actuator.v_max_V", "upper voltage limit", "V"},
      {"actuator.anti_windup_time_s", "back-calculation tracking time", "s"}};
  for (std::size_t i = 0; i < 3; ++i) {
    FmuVariable v = parameter(kActuatorVr + static_cast<unsigned>(i), actuator[i][0],
                              actuator[i][1], actuator[i][2]);
    v.source = FmuSource::actuator;
    v.index = i;
    vars.push_back(std::move(v));
  }
  if (!plant_only && kind) {
    for (std::size_t j = 0; j < kind->params.size(); ++j) {
      const ControllerParam& p = kind->params[j];
      FmuVariable v = parameter(
          kGainVr + 100 * static_cast<unsigned>(ki) + static_cast<unsigned>(j),
          "controller." + std::string(p.key), std::string(p.tooltip), std::string(p.unit));
      v.source = FmuSource::gain;
      v.key = std::string(p.key);
      v.type = p.kind == ParamKind::number ? FmuType::real
               : p.kind == ParamKind::flag ? FmuType::boolean
                                           : FmuType::integer;
      if (p.kind != ParamKind::flag) {
        v.min = p.min;
        v.max = p.max;
        v.has_range = true;
      }
      vars.push_back(std::move(v));
    }
  }
  for (FmuVariable& v : vars)
    if (v.causality == FmuCausality::parameter) v.start = parameter_value(v, s);
  std::sort(vars.begin(), vars.end(), [](const auto& a, const auto& b) { return a.vr < b.vr; });
  return vars;
}

double parameter_value(const FmuVariable& v, const Scenario& s) {
  switch (v.source) {
    case FmuSource::plant: {
      const PlantParameterInfo& info = plant_parameter_table()[v.index];
      return s.plant.*info.member / info.to_si;
    }
    case FmuSource::plant_latent_heat:
      return s.plant.latent_heat ? 1.0 : 0.0;
    case FmuSource::plant_branch_rule:
      return static_cast<double>(
          std::find(std::begin(kBranchRules), std::end(kBranchRules), s.plant.branch_rule) -
          std::begin(kBranchRules));
    case FmuSource::actuator:
      return v.index == 0   ? s.actuator.v_min_V
             : v.index == 1 ? s.actuator.v_max_V
                            : s.actuator.anti_windup_time_s;
    case FmuSource::gain:
      return s.controller[v.key];
    case FmuSource::input_voltage:
      return s.controller.voltage.offset;
    case FmuSource::input_reference:
      return s.reference ? s.reference->offset : 0.0;
    case FmuSource::sample:
    case FmuSource::controller_state:
      break;
  }
  return std::nan("");
}

void set_parameter_value(const FmuVariable& v, Scenario& s, double value) {
  switch (v.source) {
    case FmuSource::plant: {
      const PlantParameterInfo& info = plant_parameter_table()[v.index];
      s.plant.*info.member = value * info.to_si;
      return;
    }
    case FmuSource::plant_latent_heat:
      s.plant.latent_heat = value != 0.0;
      return;
    case FmuSource::plant_branch_rule:
      s.plant.branch_rule = kBranchRules[static_cast<std::size_t>(value)];
      return;
    case FmuSource::actuator:
      (v.index == 0   ? s.actuator.v_min_V
       : v.index == 1 ? s.actuator.v_max_V
                      : s.actuator.anti_windup_time_s) = value;
      return;
    case FmuSource::gain:
      s.controller.set(v.key, value);
      return;
    case FmuSource::input_voltage:
      s.controller.voltage = constant(value);
      return;
    case FmuSource::input_reference:
      s.reference = constant(value);
      return;
    case FmuSource::sample:
    case FmuSource::controller_state:
      return;
  }
}

double output_value(const FmuVariable& v, const Sample& sample) {
  if (v.source == FmuSource::controller_state) return sample.controller_state[v.index];
  return sample.*v.member;
}

}  // namespace smarm
