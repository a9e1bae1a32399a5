// Comparisons (docs/model.md §4.5): two to four controllers, or one with different gains, on
// identical plants with the identical reference. Each runs in its own Simulator from the same
// scenario with only the controller replaced, so each result is exactly (bit for bit) that
// controller's run alone. The table, the CSV with a column group per controller and the
// JSON of `smarm compare` are written here; the overlaid figure by the figure plug-in.
#pragma once

#include <atomic>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/scenario/scenario.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/sample.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/verify.hpp"

namespace smarm {

inline constexpr std::size_t kMinCompared = 2;
inline constexpr std::size_t kMaxCompared = 4;

/// A controller of a comparison, from the command line: "TYPE" or "TYPE:KEY=VALUE,…" (values
/// as in --set: numbers, true/false, a choice's name). It starts from the scenario's compare
/// entry of that type, else the scenario's controller if of that type, else the kind's
/// defaults. Throws ScenarioError("--controller SPEC", key, reason).
ControllerSettings parse_controller_spec(const std::string& spec, const Scenario& base);

/// The scenario a compared controller runs: `base` with the controller replaced (the
/// voltage program kept).
Scenario compared_scenario(const Scenario& base, const ControllerSettings& c);

static_assert(kMaxCompared <= static_cast<std::size_t>(kCompareColours),
              "a colour for every entry of the longest comparison");

/// Distinct labels: the type, with "_1", "_2", … where a type appears more than once. What
/// files name the runs by (CSV columns "pid_2.theta_deg", JSON, `smarm compare`'s table).
std::vector<std::string> comparison_labels(const std::vector<ControllerSettings>& controllers);
/// Distinct names, for an audience (the window's table and legends, the 3D view, a figure's
/// legend): the kind's name from the registry, with " 1", " 2", … where a kind appears more
/// than once ("Adaptive", "PID 1", "Sliding mode", "PID 2").
std::vector<std::string> comparison_names(const std::vector<ControllerSettings>& controllers);

struct ComparedRun {
  std::string label;  ///< comparison_labels()'s: "pid_2".
  std::string name;   ///< comparison_names()'s: "PID 2".
  int colour = 0;     ///< Its colour in the comparison palette (Scenario::compare_colours).
  ControllerSettings controller;
  std::vector<Sample> samples;  ///< Up to the failure, if the run failed.
  std::optional<RunMetrics> metrics;
  std::string error;  ///< Non-empty when the run failed.
  SolverStats stats;
  std::optional<Verdict> verdict;  ///< With --verify (verify_comparison()), of a run that ran.
};

/// Checks the list (kMinCompared … kMaxCompared controllers, each valid for the scenario):
/// throws ScenarioError naming the bad one.
void check_comparison(const Scenario& base, const std::vector<ControllerSettings>& controllers);

/// Runs each controller on its own thread. A run that fails keeps its samples so far and its
/// error; the others go on. `stop` ends the runs at their next check (Interrupted entries).
/// The runs' colours are 0, 1, 2, … in order (a caller running a scenario's own list gives
/// them compare_colours_of()).
std::vector<ComparedRun> run_comparison(const Scenario& base,
                                        const std::vector<ControllerSettings>& controllers,
                                        double metrics_from_s,
                                        const std::atomic<bool>* stop = nullptr);

/// Verifies each run that did not fail (core/study/verify.hpp): the perturbations of every
/// compared scenario, all in parallel on up to `threads` threads in all. Throws Interrupted
/// when `stop` ends them; `finished`, when given, counts each perturbed run as it ends.
void verify_comparison(const Scenario& base, std::vector<ComparedRun>& runs, double metrics_from_s,
                       const VerifySettings& v, int threads,
                       const std::atomic<bool>* stop = nullptr,
                       std::atomic<int>* finished = nullptr);

/// The metrics of kMetrics, a row each, a column per controller; with verdicts each value ±
/// its spread, a verdict row, and a line naming each sensitive run's metrics.
std::string comparison_table(const Scenario& base, const std::vector<ComparedRun>& runs,
                             double metrics_from_s);
/// {"scenario", "duration_s", "metrics_from_s", "controllers": [{"label", "controller" (its
/// scenario object), "error", metrics…, and with a verdict "verify" (verdict_json())}]}.
nlohmann::json comparison_json(const Scenario& base, const std::vector<ComparedRun>& runs,
                               double metrics_from_s);
/// t_s and theta_ref_deg once, then per controller a group of its columns named
/// "LABEL.COLUMN" (every sample field but the time and the reference, and its states). A run
/// that failed early leaves its cells empty from then on.
void write_comparison_csv(std::ostream& out, const std::vector<ComparedRun>& runs);

}  // namespace smarm
