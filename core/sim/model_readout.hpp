// What Help ▸ Model shows at one instant of a run (docs/model.md §3–4): the plant's
// equations and the running controller's law, and every symbol they use with its unit,
// meaning and value: the scenario's parameters, the sample's state, and the quantities the
// core derives from them (plant_quantities(), law_quantities()).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/equation.hpp"
#include "core/model/phase.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

/// Where a quantity's value comes from.
enum class QuantitySource {
  parameter,  ///< The scenario: a plant parameter, a gain, the actuator.
  sample,     ///< The run's sample (kSampleFields, the controller's states).
  derived,    ///< Computed from those by the core.
};

/// One symbol with its unit (as docs/model.md's tables give it), meaning and value (NaN:
/// not known at this instant, e.g. a law's state at a time another law ran).
struct Quantity {
  std::string symbol;
  std::string unit;
  std::string description;
  double value = 0.0;
  QuantitySource source = QuantitySource::parameter;
};

/// The equations and their quantities at one sample.
struct ModelReadout {
  std::vector<EquationGroup> plant;  ///< plant_equations() of the scenario's plant.
  EquationGroup control;             ///< control_equations() of the scenario's controller.
  std::string controller_type;       ///< The scenario's controller.type.
  /// The sample was made by another law (a switch since): its states are not this law's,
  /// and show as NaN. (A log that does not say which law ran shows them as NaN too.)
  bool other_law_at_sample = false;
  std::vector<Quantity> plant_quantities;    ///< Parameters, the sample, derived.
  std::vector<Quantity> control_quantities;  ///< Gains, actuator, states, the law's own.

  /// The quantity `symbol` names in a plant equation, or nullptr.
  const Quantity* plant_symbol(std::string_view symbol) const;
  /// The quantity `symbol` names in the law: the law's own first (r is the filtered error
  /// there, the coupler radius in the plant), then the plant's. nullptr when neither has it.
  const Quantity* control_symbol(std::string_view symbol) const;
};

/// The readout at `sample` of a run of `s`, with the branch memory `memory` read from the
/// samples up to it (SampledPhaseMemory). The law is `s.controller`'s; the sample's
/// controller states are read as its states only when the sample's controller_kind is it.
ModelReadout model_readout(const Scenario& s, const Sample& sample, const PhaseMemory& memory);

}  // namespace smarm
