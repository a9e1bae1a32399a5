// What a fit adjusts and what it compares (docs/identification.md): the plant parameters
// chosen, each within its range, and the simulated outputs at the log's times, the plant
// driven in open loop by the log's voltage.
#pragma once

#include <atomic>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/fit/fit_log.hpp"
#include "core/model/parameters.hpp"
#include "core/scenario/scenario.hpp"

namespace smarm {

/// One parameter a fit adjusts: its scenario key ("plant.h0_W_per_m2K", as --set names it)
/// and its range, in the key's unit.
struct FitParameter {
  std::string key;
  double lo = 0.0;
  double hi = 0.0;
  const PlantParameterInfo* info = nullptr;  ///< Its row of plant_parameter_table().
};

/// The range a parameter is fitted in when none is given: a temperature (°C) ±20 K around the
/// scenario's value, any other number from half to one and a half times it; both cut to the
/// plausible range of plant_parameter_table().
std::pair<double, double> default_fit_range(const PlantParameterInfo& info, double value);

/// Reads "plant.KEY" or "plant.KEY=LO:HI" (--param). Throws FitError naming the key when it
/// is no numeric plant parameter, or the range when it is not LO < HI within the table's
/// plausible range.
FitParameter parse_fit_parameter(std::string_view text, const Scenario& base);

/// The simulated counterpart of a log: the scenario it starts from with the log's voltage
/// as an open-loop program, and its outputs at the log's times for any parameter values.
class FitProblem {
 public:
  /// `base` gives every parameter not fitted and the solver settings; its controller is
  /// replaced by the log's voltage and its voltage limits widened to it. Throws FitError
  /// when a parameter is given twice.
  FitProblem(const Scenario& base, FitData data, std::vector<FitParameter> parameters);

  const FitData& data() const { return data_; }
  const std::vector<FitParameter>& parameters() const { return parameters_; }
  /// Parameter j's value in the scenario the fit starts from, in its key's unit.
  double base_value(std::size_t j) const {
    return base_.plant.*parameters_[j].info->member / parameters_[j].info->to_si;
  }
  /// The scenario with the parameters at `values` (in their keys' units, in order).
  Scenario scenario_at(std::span<const double> values) const;
  /// Each output at every sample of the data (outputs[k][i]), or nothing when the values make
  /// no valid plant (A_f below A_s) or the solver fails. Throws Interrupted when `stop` is
  /// raised.
  std::optional<std::vector<std::vector<double>>> simulate(
      std::span<const double> values, const std::atomic<bool>* stop = nullptr) const;
  /// Every quantity at every sample of the data (the log's times, from 0), at `values`.
  /// Throws SolverError, ScenarioError on values that make no valid plant.
  std::vector<Sample> samples(std::span<const double> values) const;

 private:
  Scenario base_;
  FitData data_;
  std::vector<FitParameter> parameters_;
};

}  // namespace smarm
