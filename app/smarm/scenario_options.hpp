// The scenario options shared by run, compare and sweep: where the scenario comes from (a
// file or --preset), how it is changed (--set, --duration) and where the metrics start
// (--metrics-from), and the scenario they make.
#pragma once

#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/scenario/scenario_document.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options as given, read when the scenario is built.
struct ScenarioOptions {
  std::string file;                    ///< A scenario JSON file; or
  std::string preset;                  ///< a built-in preset's name.
  std::vector<std::string> overrides;  ///< --set KEY=VALUE, in order.
  std::string duration;                ///< --duration S; empty: the scenario's duration_s.
  std::string metrics_from;            ///< --metrics-from S; empty: its metrics_from_s.
};

// The options are declared in three steps, so that each command lists its own options
// between them in its --help, and words each help for itself.

/// The positional scenario file and --preset (`preset_help` words the latter).
void add_scenario_source(CLI::App& cmd, ScenarioOptions& o, const std::string& preset_help);
/// --set, and --duration unless `duration_help` is empty (a sweep sets duration_s instead).
void add_scenario_changes(CLI::App& cmd, ScenarioOptions& o, const std::string& set_help,
                          const std::string& duration_help);
/// --metrics-from.
void add_metrics_from(
    CLI::App& cmd, ScenarioOptions& o,
    const std::string& help =
        "Compute metrics over t >= S only (default: the scenario's metrics_from_s, 0)");

/// The document of the file or preset with --set and --duration applied. Throws
/// ScenarioError naming the file, preset or override, BadInput on a bad --duration.
ScenarioDocument load_document(const ScenarioOptions& o);
/// The document parsed and validated; an error about the duration names --duration.
Scenario parse_document(const ScenarioDocument& d, const ScenarioOptions& o);
/// Both: the scenario the options make.
Scenario build_scenario(const ScenarioOptions& o);

/// --metrics-from, or without it the scenario's metrics_from_s, s; within the run when
/// `check_duration` (a sweep that varies the duration checks each run instead). BadInput
/// when it is not.
double metrics_from(const ScenarioOptions& o, const Scenario& s, bool check_duration = true);

}  // namespace smarm::cli
