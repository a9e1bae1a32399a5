// What a fit found, and how far to trust it (docs/identification.md, "Reading the result").
#pragma once

#include <string>
#include <vector>

namespace smarm {

/// One fitted parameter.
struct FitEstimate {
  std::string key;     ///< "plant.h0_W_per_m2K".
  std::string unit;    ///< Of the key's value: "W/(m² K)".
  double value = 0.0;  ///< The fitted value.
  double lo = 0.0;     ///< The range it was fitted in.
  double hi = 0.0;
  /// Half the width of the 95 % interval, in the key's unit: value ± this. NaN where the log
  /// does not identify the parameter.
  double half_width_95 = 0.0;
  /// How the interval was found: "jacobian" (linearised at the optimum), "profile" (where the
  /// outputs have a kink in this parameter: the cost scanned along it, the others held).
  std::string interval_method = "jacobian";
  bool identified = true;  ///< False: the log cannot tell its value (no interval).
  bool at_bound = false;   ///< The value sits on (within 0.1 % of the range of) a bound.
};

/// How one output is matched.
struct OutputFit {
  std::string column;
  double sigma = 0.0;         ///< The noise the residual was divided by, in the column's unit.
  bool sigma_given = false;   ///< Given (--fit-to COLUMN:SIGMA), else estimated.
  double rms_residual = 0.0;  ///< Of measured − fitted over the window, the column's unit.
  double rms_at_start = 0.0;  ///< The same at the scenario's own values (NaN: not runnable).
};

struct FitResult {
  std::vector<FitEstimate> estimates;            ///< In the order of the parameters.
  std::vector<OutputFit> outputs;                ///< In the order of the outputs.
  std::vector<std::vector<double>> correlation;  ///< Between the estimates (NaN: not identified).
  std::vector<std::string> warnings;             ///< One plain sentence each.
  /// fitted[k][i]: output k at sample i of the data, at the fitted values.
  std::vector<std::vector<double>> fitted;
  double cost = 0.0;        ///< Half the sum of squared weighted residuals at the optimum.
  long simulations = 0;     ///< Runs of the plant the fit made.
  int iterations = 0;       ///< The local phase's iterations (every round summed).
  int starts = 0;           ///< Points of the multi-start phase.
  std::string termination;  ///< What ended the local phase (Ceres's word).
  double wall_s = 0.0;      ///< Time the fit took, s.
  std::vector<double> values() const {
    std::vector<double> v;
    for (const auto& e : estimates) v.push_back(e.value);
    return v;
  }
};

}  // namespace smarm
