// A rig in software (docs/rig.md, "The rig simulator"): the plant on the project's
// Simulator in real time, speaking the protocol over a serial port or a pty as the firmware
// does, with the faults a real line has (noise, delay, dropped and garbled lines, a stall).
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "core/rig/serial_port.hpp"
#include "core/scenario/scenario.hpp"

namespace smarm {

struct RigSimSettings {
  /// The plant (with any offset already applied) and solver the rig runs.
  Scenario scenario;
  double rate_hz = 100.0;            ///< D lines a second.
  double v_max_V = 0.0;              ///< The rig's limit (HELLO); 0: the scenario's actuator v_max.
  double noise_deg = 0.0;            ///< Standard deviation of θ's measurement noise, deg.
  double noise_C = 0.0;              ///< The same for T, °C.
  bool measures_temperature = true;  ///< false: T is sent as nan.
  double delay_ms = 0.0;             ///< Each D line leaves this much after its sample.
  double drop = 0.0;                 ///< Probability that a D line is not sent.
  double garble = 0.0;               ///< Probability that a line is sent garbled.
  std::optional<double> stall_at_s;  ///< From this rig time on, no more D lines.
  std::optional<double> duration_s;  ///< The simulator ends at this rig time (none: never).
  double pc_watchdog_s = 0.5;        ///< No V for this long sets 0 V (the firmware's rule).
  std::uint64_t seed = 1;            ///< Of the noise, drops and garbling.
  std::string version = "sim-1";
};

/// Checks the settings; throws std::invalid_argument naming the option ("--rate-hz: …").
void check(const RigSimSettings& s);

/// What the simulator did, when run() returns.
struct RigSimOutcome {
  long lines_sent = 0, dropped = 0, garbled = 0;
  long commands = 0;      ///< V, S and H lines received.
  long bad_commands = 0;  ///< Lines received that are none of them.
  long stops = 0;         ///< S lines received.
  double end_s = 0.0;     ///< The rig's time at the end.
};

class RigSimulator {
 public:
  /// The plant at rest; nothing is sent until the first H (the PC's connect), which
  /// restarts it at t = 0. `events`, if given, gets one line per event, flushed: rig time,
  /// wall time since start, what: "hello", "S last_D=1.2300" (an S, and when the last D line
  /// went out, rig time), "drop t_ms=N" and "garble t_ms=N" (that sample lost or garbled),
  /// "full" (a line nobody read), "stall", "watchdog" (no V for pc_watchdog_s), "end".
  RigSimulator(SerialPort port, RigSimSettings settings, std::ostream* events = nullptr);
  ~RigSimulator();
  RigSimulator(const RigSimulator&) = delete;
  RigSimulator& operator=(const RigSimulator&) = delete;

  /// Runs in real time until `stop` is raised or the duration is reached. Throws
  /// SerialError when the port fails, SolverError when the plant does.
  RigSimOutcome run(const std::atomic<bool>& stop);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smarm
