// A closed-loop run on a rig (docs/rig.md, "A run on the rig"): the scenario's controller on
// the PC against the rig's measured θ, the model twin beside it fed the voltage the rig
// reports, and the safety rules that end a run with `S` (stop: 0 V).
//
// Threads: run() blocks, on a thread of the caller's (the window's worker, or the command
// line's main thread), and calls the sink on that thread. stop(), set_controller() and
// counts() may be called from any other thread while run() runs. No Qt here.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/model/safety_limits.hpp"
#include "core/rig/period_stats.hpp"
#include "core/rig/rig_protocol.hpp"
#include "core/rig/sampled_controller.hpp"
#include "core/rig/serial_port.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

/// The silence after the last D line at which the PC sends S, ms: 120, so that S reaches the
/// rig within 200 ms of the last sample it sent (docs/rig.md, "Safety").
inline constexpr std::chrono::milliseconds kRigWatchdog{120};
/// How long the PC waits for HELLO after sending H, ms.
inline constexpr std::chrono::milliseconds kRigHelloTimeout{3000};

/// What a run needs besides its port.
struct RigSessionSettings {
  /// The controller, reference and actuator limits the PC applies, and the plant and solver
  /// of the model twin; its duration_s is the run's length on the rig's clock.
  Scenario scenario;
  /// Measured over these (temperature only, as a rig measures no stress) ends the run with S.
  SafetyLimits safety;
  std::chrono::milliseconds watchdog = kRigWatchdog;
  std::chrono::milliseconds hello_timeout = kRigHelloTimeout;
  double omega_filter_s = kDefaultOmegaFilter_s;  ///< τ of ω̂ (core/rig/sampled_controller.hpp).
};

/// One sample of the run: what the rig measured, what the PC commanded after it, and the
/// model twin at the same time on the same applied voltage.
struct RigRecord {
  double t_s = 0.0;            ///< The rig's time since the run's first sample, s.
  double theta_deg = 0.0;      ///< Measured θ, deg.
  double temperature_C = 0.0;  ///< Measured T, °C (NaN when the rig measures none).
  double voltage_V = 0.0;      ///< The voltage the rig reports applied from t_s on, V.
  double theta_ref_deg = 0.0;  ///< θ_d(t_s), deg (NaN without a reference).
  double omega_deg_s = 0.0;    ///< ω̂, the filtered rate estimate, deg/s.
  double command_V = 0.0;      ///< The law's command before the clamp, V.
  double sent_V = 0.0;         ///< The command sent (clamped to both limits), V.
  double period_ms = 0.0;      ///< Wall time since the previous command was sent (NaN first).
  Sample model;                ///< The twin at t_s (θ, T, ξ, σ … on the reported voltage).
  long garbled = 0;            ///< Lines garbled so far (malformed, unknown, too long).
  long dropped = 0;            ///< Samples missed so far (gaps in the rig's t_ms).
};

/// Why a run ended, or something worth saying while it runs.
enum class RigEventKind {
  connected,     ///< HELLO received: `hello` holds the version and v_max.
  garbled,       ///< A line that is not a message was ignored (`message`: why).
  fault,         ///< The rig sent `E` (`message`): the run ends with S.
  stale,         ///< No D line within the watchdog: the run ends with S.
  safety,        ///< A measured value over the safety limits: the run ends with S.
  disconnected,  ///< The port hung up or failed: the run ends (S tried).
  stopped,       ///< stop(), the stop flag or a signal: the run ends with S.
  finished,      ///< The scenario's duration reached: the run ends with S.
  error,         ///< Anything else (no HELLO, the model twin's solver failed): ends with S.
};

/// The event's name in messages and logs: "stale", "fault", …
const char* to_string(RigEventKind k);

struct RigEvent {
  RigEventKind kind = RigEventKind::connected;
  double t_s = 0.0;     ///< The run's time when it happened (0 before the first sample), s.
  std::string message;  ///< One line: why, for the screen.
  RigHello hello;       ///< For `connected`.
};

/// Where run() hands out what happens, on its own thread. Either may be empty.
struct RigSink {
  std::function<void(const RigRecord&)> record;
  std::function<void(const RigEvent&)> event;
};

/// How the run went, when run() returns.
struct RigOutcome {
  RigEvent end;            ///< The event that ended it (finished, stopped, stale, …).
  long samples = 0;        ///< Records handed out.
  long garbled = 0;        ///< Lines garbled (malformed, unknown, too long), ignored.
  long dropped = 0;        ///< Samples missed (gaps in t_ms beyond 1.5 periods).
  bool stop_sent = false;  ///< S was written to the port at the end.
  PeriodSummary period;    ///< The loop's period (time between commands), ms.
  RigHello hello;
};

/// Counts while a run runs, for a status line (any thread).
struct RigCounts {
  long samples = 0;
  long garbled = 0;
  long dropped = 0;
};

class RigSession {
 public:
  /// Takes the port; checks the scenario (ScenarioError) and that its controller can run on
  /// a rig (std::invalid_argument: an open-loop program is refused, the rig needs a law).
  RigSession(SerialPort port, RigSessionSettings settings);
  /// Sends S if run() has not (a worker that dies mid-run still stops the rig).
  ~RigSession();
  RigSession(const RigSession&) = delete;
  RigSession& operator=(const RigSession&) = delete;

  /// The run, blocking: H, then HELLO (within hello_timeout), then per D line one record
  /// (control, twin, sink) until the duration, `stop_flag` or stop(), a fault line, the
  /// watchdog, a safety limit, or a hang-up; then S. Garbled lines are counted and ignored.
  /// Never throws for what the rig does; a sink that throws ends the run with S and the
  /// exception is rethrown after it.
  RigOutcome run(const std::atomic<bool>& stop_flag, const RigSink& sink);

  /// Asks run() to stop (from any thread): it sends S within a loop turn (≤ 10 ms) and returns.
  void stop() { stop_requested_.store(true); }
  /// New controller settings from the next sample on (any thread); checked now
  /// (std::invalid_argument naming the key).
  void set_controller(const ControllerSettings& c);
  RigCounts counts() const;

 private:
  SerialPort port_;
  RigSessionSettings settings_;
  std::atomic<bool> stop_requested_{false};
  mutable std::mutex mutex_;  ///< Guards pending_controller_.
  std::optional<ControllerSettings> pending_controller_;
  std::atomic<long> samples_{0}, garbled_{0}, dropped_{0};
  bool stop_sent_ = false;  ///< run() has sent its S: the destructor need not.
};

}  // namespace smarm
