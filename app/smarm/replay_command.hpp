// `smarm replay`: the figure of a saved CSV log, with the scenario saved beside it.
#pragma once

#include <string>

#include "app/smarm/figure_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm replay`, as given.
struct ReplayOptions {
  std::string log;  ///< A CSV log: smarm's, or any with t_s and theta_deg.
  FigureOptions figures;
};

/// Declares the command and its options on `app`, to fill `opt`.
CLI::App* add_replay_command(CLI::App& app, ReplayOptions& opt);

/// Reads the log and writes its figure; the scenario beside it (OUT.scenario.json), if any,
/// gives the limits, names and layout. Returns 0; throws BadInput or ScenarioError.
int replay_command(const ReplayOptions& opt);

}  // namespace smarm::cli
