#include "ui/window/rig_control.hpp"

#include <QAction>
#include <QLabel>
#include <QSettings>
#include <algorithm>
#include <cmath>

#include "core/control/controller_registry.hpp"
#include "ui/panels/rig_connect_dialog.hpp"
#include "ui/session/run_histories.hpp"

namespace smarm::ui {

RigControl::RigControl(Parts parts, QObject* parent) : QObject(parent), parts_(std::move(parts)) {
  connect_ = new QAction("&Connect…", this);
  connect_->setToolTip(
      "Drive a real arm over its serial port: the controller runs here against the rig's "
      "measured angle, the model beside it on the same voltage (docs/rig.md)");
  connect(connect_, &QAction::triggered, this, [this] { ask_connect(); });
  disconnect_ = new QAction("&Disconnect", this);
  disconnect_->setToolTip("Stop the rig (S: 0 V) and let its port go");
  disconnect_->setEnabled(false);
  connect(disconnect_, &QAction::triggered, this, [this] { disconnect("disconnected"); });
  label_ = new QLabel;
  label_->setObjectName("rig_status");
  label_->hide();
  connect(&link_, &RigLink::ended, this, &RigControl::on_ended);
  last_device_ = QSettings().value("rig/device").toString();
}

Scenario RigControl::rig_scenario() const {
  Scenario s = parts_.scenario();
  s.compare.clear();  // one controller drives a rig
  s.compare_colours.clear();
  if (rig_v_max_V_ > 0.0) s.actuator.v_max_V = std::min(s.actuator.v_max_V, rig_v_max_V_);
  s.actuator.v_min_V = std::max(s.actuator.v_min_V, 0.0);
  return s;
}

bool RigControl::ask_connect() {
  if (connected()) disconnect("disconnected, to connect again");
  const Scenario& s = parts_.scenario();
  const QString text = QString("%1: %2").arg(QString::fromStdString(s.name),
                                             QString::fromStdString(summary(s.controller)));
  RigConnectDialog dialog(
      text, last_device_, [this](const QString& device) { return connect_to(device); },
      parts_.window);
  return dialog.exec() == QDialog::Accepted;
}

QString RigControl::connect_to(const QString& device) {
  if (connected()) disconnect("disconnected, to connect again");
  const QString problem = rig_device_problem(device);
  if (!problem.isEmpty()) return problem;
  device_ = device;
  const QString why = set_running(true);
  if (!why.isEmpty()) {
    device_.clear();
    update_label();
    return why;
  }
  last_device_ = device;
  QSettings().setValue("rig/device", device);
  return {};
}

QString RigControl::set_running(bool running) {
  if (!connected()) return "no rig is connected";
  if (!running) {
    link_.stop();  // S, and the rig holds 0 V
    update_label();
    return {};
  }
  if (link_.running()) return {};
  run_scenario_ = rig_scenario();
  // The run on the rig ends at the scenario's duration, as a simulated run pauses there.
  const RigSessionSettings settings{.scenario = run_scenario_, .safety = parts_.safety()};
  const QString why = link_.start(device_, settings);
  if (!why.isEmpty()) return why;
  rig_v_max_V_ = link_.status().v_max_V;
  alert_.clear();
  finished_.clear();
  update_label();
  emit started();
  return {};
}

void RigControl::disconnect(const QString& why) {
  if (!connected()) return;
  link_.stop();
  device_.clear();
  update_label();
  label_->setText(QString("Rig %1").arg(why));
  label_->show();
}

QString RigControl::apply(const Scenario& s) {
  if (!link_.running()) return {};
  const QString refused = link_.set_controller(s.controller);
  if (!refused.isEmpty()) return "Not applied on the rig: " + refused;
  run_scenario_.controller = s.controller;
  if (s.reference != run_scenario_.reference || s.actuator != run_scenario_.actuator ||
      s.plant != run_scenario_.plant) {
    return "On the rig the controller's gains apply now; the reference, voltage limits and "
           "plant from the next Run (Pause, then Run)";
  }
  return {};
}

bool RigControl::drain_into(RunHistories& runs) {
  auto measured = link_.measured().take_all();
  auto model = link_.model().take_all();
  if (measured.run != drained_run_) {
    runs.show_rig();  // a new run on the rig: its plots start again
    drained_run_ = measured.run;
  }
  runs.append_rig(measured.samples, model.samples);
  update_label();
  return !measured.samples.empty();
}

void RigControl::update_label() {
  connect_->setEnabled(true);
  disconnect_->setEnabled(connected());
  if (!connected()) return;
  const RigLinkStatus st = link_.status();
  QString text = QString("Rig %1 · firmware %2 · v_max %3 V · %4 Hz · %5 garbled")
                     .arg(st.device, st.version.isEmpty() ? "?" : st.version)
                     .arg(st.v_max_V, 0, 'f', 1)
                     .arg(st.rate_hz, 0, 'f', 0)
                     .arg(st.garbled);
  if (st.dropped > 0) text += QString(" · %1 missed").arg(st.dropped);
  text += st.running ? " · running" : " · held at 0 V";
  label_->setText(text);
  label_->show();
}

void RigControl::on_ended(const QString& kind, const QString& why, bool stop_sent, bool asked) {
  if (kind == "finished") {
    finished_ = QString(
                    "The run on the rig reached the scenario's %1 s; S sent, 0 V. Run "
                    "starts it again")
                    .arg(run_scenario_.duration_s, 0, 'g', 6);
  } else if (!asked) {
    alert_ = QString("Rig stopped (%1): %2%3")
                 .arg(kind, why, stop_sent ? "; S sent, 0 V" : "; S could not be sent");
  }
  update_label();
  emit ended(alert_);
}

}  // namespace smarm::ui
