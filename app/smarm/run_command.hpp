// `smarm run`: one scenario, its metrics as text or JSON, and if asked its samples (CSV) and
// its figure.
#pragma once

#include <optional>
#include <string>

#include "app/smarm/figure_options.hpp"
#include "app/smarm/scenario_options.hpp"
#include "app/smarm/verify_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm run`, as given.
struct RunOptions {
  ScenarioOptions scenario;
  FigureOptions figures;
  std::optional<std::string> csv;  ///< Where the samples go ("-": standard output).
  bool json = false;               ///< The summary as one JSON object instead of text.
  VerifyOptions verify;
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_run_command(CLI::App& app, RunOptions& opt);

/// Runs the scenario, streaming its samples into the metrics and the CSV (with --verify, its
/// perturbations on threads of their own meanwhile), then writes the figure and prints the
/// summary (on standard error when the samples go to standard output).
/// Returns the exit status; throws BadInput, ScenarioError or SolverError.
int run_command(const RunOptions& opt);

}  // namespace smarm::cli
