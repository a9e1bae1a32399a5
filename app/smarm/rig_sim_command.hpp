// `smarm rig-sim`: a rig in software on a pseudo-terminal or a serial port (docs/rig.md,
// "The rig simulator"), for tests and for demonstrations without hardware.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/smarm/scenario_options.hpp"

namespace CLI {
class App;
}

namespace smarm::cli {

/// The options of `smarm rig-sim`, as given (numbers as text, read strictly).
struct RigSimOptions {
  ScenarioOptions scenario;          ///< The plant; none: the paper's values.
  bool pty = false;                  ///< A new pty: its device path goes to standard output.
  std::string port;                  ///< Or a serial device to speak on.
  std::vector<std::string> offsets;  ///< --offset KEY=VALUE: the rig's plant differs so.
  std::string noise_deg = "0", noise_C = "0", delay_ms = "0", drop = "0", garble = "0";
  std::string rate_hz = "100", seed = "1", v_max;
  std::string stall_at, duration;
  bool no_temperature = false;
  std::string events;  ///< --events FILE: a line per event, as it happens.
};

CLI::App* add_rig_sim_command(CLI::App& app, RigSimOptions& opt);

/// Runs the simulator until Ctrl-C, SIGTERM or --duration. Returns 0; throws BadInput,
/// ScenarioError, SerialError.
int rig_sim_command(const RigSimOptions& opt);

}  // namespace smarm::cli
