// How far a fit's values can be trusted (docs/identification.md, "Reading the result"): the
// Jacobian at the optimum by central differences, the covariance of the identified
// parameters, their 95 % intervals (a profile where the outputs have a kink), the
// correlations and the warnings.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "core/fit/fit_problem.hpp"
#include "core/fit/fit_result.hpp"

namespace smarm {

/// The outputs of runs at points of the scaled parameters (0 … 1 across each range).
using FitRuns = std::function<std::vector<std::optional<std::vector<std::vector<double>>>>(
    const std::vector<std::vector<double>>& points)>;
/// The weighted residuals of outputs (divided by each output's noise).
using FitResiduals = std::function<std::vector<double>(const std::vector<std::vector<double>>&)>;

/// The 95 % quantile of χ² with one degree of freedom: a cost that rises by half of it
/// bounds a profile interval.
inline constexpr double kChi2_95_1 = 3.841458820694124;

/// Fills result.estimates, result.correlation and result.warnings for the optimum `u`
/// (scaled), the residuals divided by each output's noise as the fit last weighed them.
void describe_optimum(const FitProblem& problem, const std::vector<double>& u, const FitRuns& runs,
                      const FitResiduals& residuals, FitResult& result);

}  // namespace smarm
