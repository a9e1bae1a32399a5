// `smarm sweep`: a grid of scenarios and Monte Carlo draws (core/study/sweep_plan.hpp) run
// in parallel, one CSV row per run, or one shard of them; a Monte Carlo sweep also prints
// the spread of each metric.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/smarm/scenario_options.hpp"
#include "app/smarm/verify_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm sweep`, as given (read strictly when the command runs).
struct SweepOptions {
  ScenarioOptions scenario;          ///< Without --duration: a sweep sets duration_s.
  std::vector<std::string> grids;    ///< --grid KEY=FROM:TO:N
  std::vector<std::string> sampled;  ///< --sample KEY=LAW:…
  std::string samples;               ///< --samples N
  std::string seed = "1";
  std::optional<std::string> shard;  ///< K/N or auto/N; none: the whole sweep
  std::string jobs = "0";
  std::optional<std::string> csv;  ///< Empty: standard output.
  VerifyOptions verify;
  std::vector<std::string> map;  ///< --map METRIC OUT: empty, or the metric and the file.
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_sweep_command(CLI::App& app, SweepOptions& opt);

/// Checks the plan, runs its rows (or the shard's) with progress on standard error and
/// writes them. Ctrl-C stops the runs and keeps the finished rows. Returns 0, or
/// kExitInterrupted; throws BadInput or ScenarioError before anything runs.
int sweep_command(const SweepOptions& opt);

}  // namespace smarm::cli
