// A run on a real rig as the window drives it (docs/rig.md, "In the window"): the core's
// RigSession on a thread of its own, its measurements and its model twin handed to the GUI
// through two SampleBuffers (as the simulation's are), and the way the run ended reported
// back. The PC's S on every way out (a pause, a disconnect, the window closing, a fault, the
// watchdog, the worker failing) is the session's; this class makes sure a session always
// ends, and is joined, before it goes.
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/rig/rig_session.hpp"
#include "ui/session/sample_buffer.hpp"

namespace smarm::ui {

/// What the window's status line says of the rig.
struct RigLinkStatus {
  QString device;        ///< "/dev/ttyACM0".
  QString version;       ///< The firmware's, from HELLO.
  double v_max_V = 0.0;  ///< The rig's own limit, from HELLO.
  double rate_hz = 0.0;  ///< D lines a second over the last second or so (0 before two).
  long samples = 0;      ///< Records of the run so far.
  long garbled = 0;      ///< Lines that were no message, ignored.
  long dropped = 0;      ///< Samples the rig's clock says were missed.
  bool running = false;  ///< A run drives the rig now.
};

class RigLink : public QObject {
  Q_OBJECT

 public:
  /// Samples a buffer holds before it drops the oldest (a frame drains them).
  static constexpr std::size_t kBufferSamples = 200000;
  /// How long start() waits for the rig's HELLO.
  static constexpr std::chrono::milliseconds kHelloTimeout{2000};

  explicit RigLink(QObject* parent = nullptr);
  /// Ends a run still running (S sent) and joins its thread.
  ~RigLink() override;
  RigLink(const RigLink&) = delete;
  RigLink& operator=(const RigLink&) = delete;

  /// Opens `device` and starts a run of `settings` on it, and waits (blocking, at most
  /// kHelloTimeout and a little) for the rig's HELLO. Returns why it could not (nothing
  /// runs then), empty when the run runs. Only when no run runs.
  QString start(const QString& device, RigSessionSettings settings);
  /// Ends the run (the session sends S) and waits for its thread; `ended` follows with
  /// `asked` true. Nothing to do when none runs.
  void stop();
  /// A run drives the rig now.
  bool running() const { return thread_.joinable() && !finished_.load(); }
  /// The controller's new settings from the rig's next sample on. Returns why not (empty:
  /// taken; also when no run runs).
  QString set_controller(const ControllerSettings& c);
  /// The status now (the rate measured since the last call, if a second or more ago).
  RigLinkStatus status();

  /// The rig's measurements, one Sample per D line (what a rig does not measure is NaN).
  SampleBuffer& measured() { return measured_; }
  /// The model twin at the same times, on the same applied voltage.
  SampleBuffer& model() { return model_; }

 signals:
  /// The run ended: `kind` is the core's (to_string(RigEventKind): "stale", "fault",
  /// "disconnected", "stopped", …), `why` its line for the screen, `stop_sent` whether S
  /// went to the port, `asked` whether stop() asked for it.
  void ended(const QString& kind, const QString& why, bool stop_sent, bool asked);

 private:
  void join();

  SampleBuffer measured_{kBufferSamples};
  SampleBuffer model_{kBufferSamples};
  std::unique_ptr<RigSession> session_;
  std::thread thread_;
  std::atomic<bool> stop_flag_{false};
  std::atomic<bool> finished_{false};
  std::atomic<double> last_t_s_{0.0};  ///< The latest record's time, s.
  QString device_;
  RigHello hello_;
  // start() waits on these for HELLO or the run's end.
  std::mutex mutex_;
  std::condition_variable woken_;
  bool hello_seen_ = false;
  std::optional<QString> failure_;  ///< The run ended before HELLO: why.
  std::uint64_t run_ = 0;           ///< Numbers the runs, so a refused one is not announced.
  std::uint64_t refused_run_ = 0;
  // The rate: samples and time at the last status() that measured it.
  long rate_samples_ = 0;
  double rate_t_s_ = 0.0;
  double rate_hz_ = 0.0;
};

/// A measured Sample of a record: t, θ, T (NaN when not measured), the reported voltage, the
/// PC's θ_d, ω̂ and command, the error θ_d − θ; what a rig does not measure (ξ, σ, energy, …)
/// is NaN.
Sample measured_sample(const RigRecord& r);

}  // namespace smarm::ui
