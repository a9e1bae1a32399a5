// The Rig menu as the window runs it (docs/rig.md, "In the window"): Rig ▸ Connect… (the
// port picker, RigConnectDialog), Rig ▸ Disconnect, the status line of the rig (its
// firmware, its voltage limit, the sample rate, the lines garbled), Run and Pause while
// connected (Pause is S and hold: the run on the rig ends at 0 V; Run starts a new one), and
// the reason the rig last stopped by itself, for a banner over the 3D view. The run itself
// is a RigLink's; the window shows what it measures through RunHistories::show_rig().
#pragma once

#include <QObject>
#include <QString>
#include <functional>

#include "core/model/safety_limits.hpp"
#include "core/scenario/scenario.hpp"
#include "ui/session/rig_link.hpp"

class QAction;
class QLabel;
class QWidget;

namespace smarm::ui {

class RunHistories;

class RigControl : public QObject {
  Q_OBJECT

 public:
  /// What it needs of the window, read when a run starts.
  struct Parts {
    QWidget* window;                            ///< The dialog's parent.
    std::function<const Scenario&()> scenario;  ///< The settings the controller runs.
    std::function<SafetyLimits()> safety;       ///< The Controls tab's safety limits.
  };
  explicit RigControl(Parts parts, QObject* parent = nullptr);

  /// Rig ▸ Connect…: asks for the port; a connection starts a run on the rig.
  QAction* connect_action() const { return connect_; }
  /// Rig ▸ Disconnect: S, and the device is let go.
  QAction* disconnect_action() const { return disconnect_; }
  /// The status bar's rig readout (hidden while no rig is connected).
  QLabel* status_label() const { return label_; }

  /// Opens the connect dialog (modal); true when a run on the rig started.
  bool ask_connect();
  /// Connects to `device` as the dialog's Connect does; empty on success, else why not.
  QString connect_to(const QString& device);
  /// Ends the run (S) and lets the device go; `why` goes on the status line.
  void disconnect(const QString& why);
  /// A device is connected (running or held at 0 V after a Pause or a stop).
  bool connected() const { return !device_.isEmpty(); }
  /// A run drives the rig now.
  bool running() const { return link_.running(); }
  /// Run: a new run on the connected rig (its plots start again); Pause: S and hold. Returns
  /// why a Run could not start (empty: done).
  QString set_running(bool running);
  /// The settings dock's change, applied by the simulation: the controller goes to the rig's
  /// run from its next sample on; the reference, actuator and plant from the next Run.
  /// Returns what the status line should say (empty: nothing).
  QString apply(const Scenario& s);
  /// Moves what the rig has measured, and its model, into `runs` (a new run on the rig
  /// clears them first). Returns whether anything came.
  bool drain_into(RunHistories& runs);
  /// Why the rig last stopped by itself (watchdog, fault, hang-up, worker, safety), for the
  /// banner; empty while it runs or after a stop that was asked for.
  const QString& alert() const { return alert_; }
  /// What the status line says when a run on the rig reached its duration (empty else).
  const QString& finished() const { return finished_; }
  /// The device connected to ("" when none).
  const QString& device() const { return device_; }
  /// The scenario of a run on the rig: the window's, one controller, and its voltage range
  /// narrowed to [0, the rig's v_max] once HELLO said it (both limits apply).
  Scenario rig_scenario() const;
  /// The rig's status now (for tests and the status line).
  RigLinkStatus status() { return link_.status(); }
  /// The link (its buffers, for tests).
  RigLink& link() { return link_; }

 signals:
  /// A run on the rig started (connected, or Run after a Pause).
  void started();
  /// The run on the rig ended; `alert` is non-empty when it stopped by itself.
  void ended(const QString& alert);

 private:
  void update_label();
  void on_ended(const QString& kind, const QString& why, bool stop_sent, bool asked);

  Parts parts_;
  RigLink link_;
  QAction* connect_ = nullptr;
  QAction* disconnect_ = nullptr;
  QLabel* label_ = nullptr;
  QString device_;
  QString last_device_;
  QString alert_;
  QString finished_;               ///< Set when a run reached its duration.
  double rig_v_max_V_ = 0.0;       ///< From the last HELLO (0: none yet).
  Scenario run_scenario_;          ///< What the run on the rig started with.
  std::uint64_t drained_run_ = 0;  ///< The buffers' run that the histories hold.
};

}  // namespace smarm::ui
