// `smarm fit`: the plant's parameters fitted to a measured log (docs/identification.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/smarm/figure_options.hpp"
#include "app/smarm/scenario_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm fit`, as given.
struct FitOptions {
  std::string log;                  ///< The measured CSV log.
  ScenarioOptions scenario;         ///< What the fit starts from (none: the paper's values).
  std::vector<std::string> params;  ///< --param KEY[=LO:HI], in order.
  std::string fit_to;               ///< --fit-to COLUMN[:SIGMA],…; empty: every output logged.
  std::optional<double> from_s;     ///< --from S: the window's start (log time).
  std::optional<double> to_s;       ///< --to S: its end.
  std::optional<std::string> out;   ///< --out: the fitted scenario.
  std::optional<std::string> csv;   ///< --csv: measured, fitted and residual per sample.
  FigureOptions figures;            ///< --png/--svg/--pdf: measured over fitted, residuals.
  bool json = false;
  std::string jobs = "0";
  std::string seed = "1";
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_fit_command(CLI::App& app, FitOptions& opt);

/// Reads the log, fits, writes the outputs asked for and prints the result. Returns 0;
/// throws BadInput (a bad log or option), ScenarioError, SolverError or Interrupted.
int fit_command(const FitOptions& opt);

}  // namespace smarm::cli
