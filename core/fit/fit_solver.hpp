// The fit itself (docs/identification.md, "How the fit works"): a seeded multi-start phase,
// then Ceres's Levenberg–Marquardt within the bounds on scaled parameters, each Jacobian by
// finite differences whose runs go on threads; the noise of each output re-estimated from
// its residual between rounds; intervals, correlations and warnings at the optimum.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "core/fit/fit_problem.hpp"
#include "core/fit/fit_result.hpp"

namespace smarm {

/// Where a fit is: its stage ("start", "local", "interval"), the runs made so far and the
/// best cost yet.
struct FitProgress {
  std::string stage;
  long simulations = 0;
  double cost = 0.0;
};

struct FitSettings {
  int jobs = 1;             ///< Threads for the runs (this one included).
  int starts = 0;           ///< Multi-start points; 0: 4 + 2 per parameter.
  std::uint64_t seed = 1;   ///< Of the multi-start's Latin hypercube.
  int max_iterations = 60;  ///< Of each local round.
  int noise_rounds = 3;     ///< Most local rounds re-estimating the noise between them.
  const std::atomic<bool>* stop = nullptr;           ///< Raised: the fit throws Interrupted.
  std::function<void(const FitProgress&)> progress;  ///< Called from the fit's own thread.
};

/// Fits the problem's parameters to its data. Throws FitError when no point of the ranges
/// gives a valid, solvable plant, Interrupted when the stop flag is raised.
FitResult fit(const FitProblem& problem, const FitSettings& settings);

}  // namespace smarm
