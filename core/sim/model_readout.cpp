#include "core/sim/model_readout.hpp"

#include <cmath>
#include <limits>

#include "core/base/units.hpp"
#include "core/control/control_law.hpp"
#include "core/control/controller_registry.hpp"
#include "core/model/model_equations.hpp"
#include "core/model/plant_quantities.hpp"
#include "core/scenario/scenario_fields.hpp"

namespace smarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Quantity* find(const std::vector<Quantity>& list, std::string_view symbol) {
  for (const Quantity& q : list) {
    if (q.symbol == symbol) return &q;
  }
  return nullptr;
}

PlantPoint point_of(const Sample& s) {
  return {.T_C = s.temperature_C,
          .sigma_Pa = s.stress_MPa * units::kPaPerMPa,
          .theta_rad = s.theta_deg * units::kRadPerDeg,
          .omega_rad_s = s.omega_deg_s * units::kRadPerDeg,
          .xi = s.martensite,
          .voltage_V = s.voltage_V};
}

std::vector<Quantity> plant_list(const Scenario& s, const Sample& sample,
                                 const PhaseMemory& memory) {
  std::vector<Quantity> out;
  for (const PlantParameterInfo& info : plant_parameter_table()) {
    out.push_back({std::string(info.symbol), std::string(info.unit), std::string(info.description),
                   s.plant.*info.member / info.to_si, QuantitySource::parameter});
  }
  for (const SampleField& f : kSampleFields) {
    out.push_back({std::string(f.symbol), std::string(f.unit), std::string(f.description),
                   sample.*f.member, QuantitySource::sample});
  }
  const PlantQuantities q = plant_quantities(s.plant, point_of(sample), memory);
  for (const PlantQuantityInfo& info : plant_quantity_table()) {
    out.push_back({std::string(info.symbol), std::string(info.unit), std::string(info.description),
                   q.*info.member, QuantitySource::derived});
  }
  return out;
}

// The actuator's keys as docs/model.md §4 describes them; the key follows, to find it in a
// scenario file.
std::string actuator_description(std::string_view key) {
  const std::string what = key == "v_min_V"              ? "lower voltage limit"
                           : key == "v_max_V"            ? "upper voltage limit"
                           : key == "anti_windup_time_s" ? "tracking time of the anti-windup"
                                                         : "actuator setting";
  return what + " (actuator." + std::string(key) + ")";
}

std::vector<Quantity> control_list(const Scenario& s, const Sample& sample, bool own_state) {
  std::vector<Quantity> out;
  const ControllerKind& kind = *find_controller_kind(s.controller.type);
  for (const ControllerParam& p : kind.params) {
    if (p.kind != ParamKind::number) continue;  // a flag or choice picks the text instead
    out.push_back({std::string(p.symbol), std::string(p.unit), std::string(p.tooltip),
                   s.controller[p.key], QuantitySource::parameter});
  }
  Fields<ActuatorSettings>::visit([&](const auto& field) {
    out.push_back({std::string(field.symbol), std::string(field.unit),
                   actuator_description(field.key), s.actuator.*field.member,
                   QuantitySource::parameter});
  });
  const auto symbols = control_state_symbols(kind.type);
  std::vector<double> state(kind.states.size(), kNaN);
  for (std::size_t i = 0; i < kind.states.size(); ++i) {
    if (own_state) state[i] = sample.controller_state[i];
    out.push_back({std::string(i < symbols.size() ? symbols[i] : kind.states[i]),
                   std::string(kind.state_units[i]),
                   "the law's state (the CSV's column " + std::string(kind.states[i]) + ")",
                   state[i], QuantitySource::sample});
  }
  ControllerInput in;
  in.t_s = sample.t_s;
  in.theta_rad = sample.theta_deg * units::kRadPerDeg;
  in.omega_rad_s = sample.omega_deg_s * units::kRadPerDeg;
  in.theta_ref_rad = sample.theta_ref_deg * units::kRadPerDeg;  // NaN without a reference
  in.theta_ref_rate_rad_s =
      s.reference ? Signal(*s.reference, units::kRadPerDeg).rate(sample.t_s) : kNaN;
  for (const LawQuantity& q : law_quantities(s.controller, in, state)) {
    out.push_back({std::string(q.symbol), std::string(q.unit), std::string(q.description), q.value,
                   QuantitySource::derived});
  }
  return out;
}

}  // namespace

const Quantity* ModelReadout::plant_symbol(std::string_view symbol) const {
  return find(plant_quantities, symbol);
}

const Quantity* ModelReadout::control_symbol(std::string_view symbol) const {
  const Quantity* q = find(control_quantities, symbol);
  return q ? q : find(plant_quantities, symbol);
}

ModelReadout model_readout(const Scenario& s, const Sample& sample, const PhaseMemory& memory) {
  ModelReadout r;
  r.plant = plant_equations(s.plant);
  r.control = control_equations(s.controller);
  r.controller_type = s.controller.type;
  const ControllerKind* kind = find_controller_kind(s.controller.type);
  const int index = static_cast<int>(kind - controller_kinds().data());
  r.other_law_at_sample = sample.controller_kind >= 0 && sample.controller_kind != index;
  r.plant_quantities = plant_list(s, sample, memory);
  r.control_quantities = control_list(s, sample, sample.controller_kind == index);
  return r;
}

}  // namespace smarm
