// `smarm compare`: two to four controllers on the same plant and reference
// (core/study/compare.hpp), their metrics side by side, and if asked their samples (CSV, a
// column group each) and the overlaid figure.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/smarm/figure_options.hpp"
#include "app/smarm/scenario_options.hpp"
#include "app/smarm/verify_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm compare`, as given.
struct CompareOptions {
  ScenarioOptions scenario;
  FigureOptions figures;
  std::optional<std::string> csv;        ///< Where the samples go ("-": standard output).
  bool json = false;                     ///< The table as JSON instead of text.
  std::vector<std::string> controllers;  ///< TYPE[:KEY=VALUE,…]; none: the scenario's list.
  VerifyOptions verify;
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_compare_command(CLI::App& app, CompareOptions& opt);

/// Runs the controllers, writes the figure and the CSV, and prints the table (on standard
/// error when the samples go to standard output). Returns 0, or kExitSolverFailed when a
/// run failed (the others are still reported); throws BadInput or ScenarioError.
int compare_command(const CompareOptions& opt);

}  // namespace smarm::cli
