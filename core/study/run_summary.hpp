// What `smarm run` reports about a run, as text and as JSON, from the metric table
// (core/sim/metrics.hpp): one place for the summary's keys, units and order.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scenario/scenario.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/sample.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/verify.hpp"

namespace smarm {

struct RunSummary {
  std::string scenario;
  std::string controller;
  double duration_s = 0.0;
  std::size_t samples = 0;
  RunMetrics metrics;
  SolverStats solver;                ///< CVODE's work over the whole run.
  std::optional<std::string> csv;    ///< Where the samples went, if a file.
  std::vector<std::string> figures;  ///< Figures written.
  std::optional<Verdict> verdict;    ///< With --verify: each metric's spread, robust or not.
  /// The run's near-grazings (Simulator::grazings(), docs/model.md §10), where known.
  std::optional<GrazingLog> grazings;
};

/// Copies the solver's figures (CVODE's internal steps and the mode changes handled, over the
/// whole run) into a run's metrics: the one place a summary, a comparison and a sweep's row
/// take them from.
void set_solver_figures(RunMetrics& metrics, const SolverStats& stats);

/// The metrics of the samples over t ≥ from_s with the solver's figures and the wall time.
RunSummary summarize(const Scenario& scenario, std::span<const Sample> samples,
                     double metrics_from_s, const SolverStats& stats, double wall_time_ms);
/// The same from figures computed as the samples streamed by (MetricsAccumulator).
RunSummary summarize(const Scenario& scenario, const MetricsAccumulator& metrics,
                     const SolverStats& stats, double wall_time_ms);

/// A header line, one line per metric (name, value, unit; with a verdict the value ± its
/// spread), the near-grazings (their number and first times) where there are any, the
/// verdict, then the files written.
std::string summary_text(const RunSummary& s);
/// One JSON object: scenario, duration_s, metrics_from_s, every metric (null where NaN),
/// samples, solver (CVODE's work: steps, rhs_evals, jacobian_evals, jacobian_rhs_evals,
/// newton_iters, newton_failures, error_test_failures, linear_setups, switching_evals,
/// events, restarts, warnings), grazings (grazings_json()) where known, verify
/// (verdict_json()) with a verdict, and csv when a file was written.
nlohmann::json summary_json(const RunSummary& s);
/// {"count", "turns", "by_kind": {kind: count}, "times_s": [the listed ones' times],
/// "listed": [{"t_s", "kind", "turns", "gap"}]}: at most kMaxListedGrazings listed.
nlohmann::json grazings_json(const GrazingLog& g);

}  // namespace smarm
