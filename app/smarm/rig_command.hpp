// `smarm rig`: a closed-loop run on a real rig over a serial port, with the model twin beside
// it, logged to a CSV that `smarm fit` can fit (docs/rig.md, "A run on the rig").
#pragma once

#include <string>

#include "app/smarm/scenario_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// What the exit status says when the rig ended the run early (a fault line, no data, a
/// hang-up, a safety limit): the log is kept and says why.
inline constexpr int kExitRigStopped = 4;

/// The options of `smarm rig`, as given.
struct RigOptions {
  ScenarioOptions scenario;  ///< The controller, reference, limits, model and duration.
  std::string port;          ///< The serial device (/dev/ttyACM0, a pty).
  std::string csv;           ///< Where the log goes ("-": standard output).
  std::string watchdog_ms = "120";
  std::string omega_filter_s = "0.1";
  std::string max_temperature_C = "150";
  bool json = false;  ///< The summary as one JSON object.
};

CLI::App* add_rig_command(CLI::App& app, RigOptions& opt);

/// Runs the scenario on the rig, writes the log (kept whatever ends the run; S sent first)
/// and prints a summary. Returns 0 when the run reached its duration, kExitRigStopped when
/// the rig ended it, kExitInterrupted on Ctrl-C or SIGTERM; throws BadInput, ScenarioError,
/// SerialError (the port cannot be opened).
int rig_command(const RigOptions& opt);

}  // namespace smarm::cli
