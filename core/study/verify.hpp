// --verify (docs/model.md §10): a result recomputed under small perturbations that should not
// change it (tighter tolerances, CVODE's other step rule, a seeded relative jitter of 1e-6 on
// every plant parameter and gain), each figure with its spread over the runs, and a verdict:
// robust where every spread is below max(1 % of the figure, 0.01 in its unit), sensitive
// otherwise, naming the figures. The commands only parse the options and print.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scenario/scenario.hpp"
#include "core/sim/metrics.hpp"

namespace smarm {

/// --verify without a number.
inline constexpr int kDefaultPerturbations = 4;
/// The most perturbations --verify takes.
inline constexpr int kMaxPerturbations = 64;
/// The relative size of the jitter on every plant parameter and gain.
inline constexpr double kVerifyJitter = 1e-6;
/// A spread is small when below max(kRelativeSpread · |figure|, kAbsoluteSpread in its unit).
inline constexpr double kRelativeSpread = 0.01;
inline constexpr double kAbsoluteSpread = 0.01;
/// How much tighter the tolerances of the first perturbation are than the run's (rtol and
/// atol alike).
inline constexpr double kTighterTolerances = 10.0;
/// The other step rule: CVODE's own (a step grows once it may grow by 50 %), or, when the run
/// already uses that, the default's 10 %.
inline constexpr double kOtherStepGrowth = 1.5;

/// How a result is verified: the number of perturbations (0 … kMaxPerturbations) and the
/// seed of the jitter (the same seed gives the same perturbed runs, so the same spreads).
struct VerifySettings {
  int perturbations = kDefaultPerturbations;
  std::uint64_t seed = 1;
};

/// The scenario of perturbation `k` (0-based) of `base`: k = 0 tightens rtol and atol by
/// kTighterTolerances, k = 1 changes the step rule (solver.step_growth), k ≥ 2 multiplies every
/// numeric plant parameter and controller gain (of the controller and of each compare entry) by
/// 1 + kVerifyJitter · u, u uniform in [−1, 1] drawn from (seed, k, the key) alone.
Scenario perturbed_scenario(const Scenario& base, int k, std::uint64_t seed);
/// What perturbation `k` changes, for people: "rtol 1e-10, atol 1e-12".
std::string perturbation_text(const Scenario& base, int k);

/// One figure of a verified result: its value in the base run, and the lowest and highest
/// over the base run and its perturbations (NaN where it is undefined in every run).
struct FigureSpread {
  std::string name;
  std::string unit;
  double value = 0.0;
  double low = 0.0;
  double high = 0.0;
  /// Defined in some runs only (a step that settles in one run and not in another).
  bool undefined_somewhere = false;
  /// high − low; +inf when undefined_somewhere; NaN when undefined everywhere.
  double spread() const;
  /// The spread is not below max(kRelativeSpread · |value|, kAbsoluteSpread).
  bool sensitive() const;
};

/// The verdict on a result: every figure's spread, robust or not, and why not.
struct Verdict {
  int perturbations = 0;
  std::uint64_t seed = 1;
  std::vector<FigureSpread> figures;
  /// Perturbed runs that failed ("rtol 1e-10, atol 1e-12: solver failed at t = …"): a result
  /// that fails under a perturbation is sensitive.
  std::vector<std::string> failures;
  /// The names of the sensitive figures, in order.
  std::vector<std::string> sensitive() const;
  bool robust() const { return failures.empty() && sensitive().empty(); }
  /// The figure of that name, or nullptr.
  const FigureSpread* find(std::string_view name) const;
};

/// A named figure of one run, for spread_of(): the metrics of kMetrics marked `verified`, or
/// the numbers of `smarm paper`'s summary.
struct NamedFigure {
  std::string name;
  std::string unit;
  double value = 0.0;
};
/// The metrics of kMetrics marked `verified` (the model's figures, not the solver's work).
std::vector<NamedFigure> metric_figures(const RunMetrics& m);
/// Every number of a JSON object, named by its path ("tracking.rms_error_deg"), its unit
/// read from the name's suffix (_deg, _C, _V, _s, _J, _MPa; none otherwise).
std::vector<NamedFigure> json_figures(const nlohmann::json& j);

/// The spread of each figure of runs[0] (the base run) over every run of `runs`, by name.
Verdict spread_of(const std::vector<std::vector<NamedFigure>>& runs, const VerifySettings& v);

/// The metrics of a perturbed run, or why it failed.
struct PerturbedRun {
  std::optional<RunMetrics> metrics;
  std::string error;
};
/// Runs the perturbations of `base` on up to `threads` threads (each its own Simulator), the
/// metrics over t ≥ metrics_from_s. `stop` interrupts them (Interrupted is thrown after the
/// threads have ended); `finished`, when given, counts each perturbed run as it ends (a
/// window's progress).
std::vector<PerturbedRun> run_perturbations(const Scenario& base, double metrics_from_s,
                                            const VerifySettings& v, int threads,
                                            const std::atomic<bool>* stop = nullptr,
                                            std::atomic<int>* finished = nullptr);
/// The verdict on a run whose metrics are `base_metrics`, from its perturbed runs.
Verdict verdict_of(const RunMetrics& base_metrics, const std::vector<PerturbedRun>& runs,
                   const Scenario& base, const VerifySettings& v);
/// run_perturbations() and verdict_of() together.
Verdict verify_run(const Scenario& base, const RunMetrics& base_metrics, double metrics_from_s,
                   const VerifySettings& v, int threads, const std::atomic<bool>* stop = nullptr);

/// "robust (4 perturbations, seed 1)" or "sensitive: rms_error_deg, max_error_deg (…)".
std::string verdict_text(const Verdict& v);
/// A figure's value and spread: "0.976 ± 0.005".
std::string value_with_spread(const FigureSpread& f);
/// {"perturbations", "seed", "robust", "sensitive": [names], "failures": [...], "spreads":
/// {name: spread (null where NaN or infinite)}}.
nlohmann::json verdict_json(const Verdict& v);

}  // namespace smarm
