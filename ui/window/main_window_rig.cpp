// A rig in the loop as the window shows it (docs/rig.md, "In the window"): while a run on the
// rig runs the simulation waits, and the plots and the 3D view show the rig's measurements
// with the model twin and their difference beside them, the compare path of a fitted log
// (RunHistories::show_rig(), CompareView); Run after the rig is let go goes back to the
// simulation's run as it was.
#include <QLabel>
#include <QStatusBar>

#include "ui/panels/control_dock.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/window/compare_view.hpp"
#include "ui/window/history_scrubber.hpp"
#include "ui/window/main_window.hpp"
#include "ui/window/replay_view.hpp"
#include "ui/window/rig_control.hpp"
#include "ui/window/run_readouts.hpp"
#include "ui/window/run_state.hpp"

namespace smarm::ui {

void MainWindow::build_rig() {
  rig_ = new RigControl({.window = this,
                         .scenario = [this]() -> const Scenario& { return scenario_; },
                         .safety = [this] { return plots_->safety_limits(); }},
                        this);
  connect(rig_, &RigControl::started, this, &MainWindow::on_rig_started);
  connect(rig_, &RigControl::ended, this, &MainWindow::on_rig_ended);
}

void MainWindow::on_rig_started() {
  leave_replay();
  run_->set_running(false);  // the simulation waits while the rig runs
  toolbar_->show_running(true);
  cursor_.reset();
  plots_->set_cursor(std::nullopt);
  runs_.show_rig();
  readouts_->set_shown(false);
  plots_->set_markers({});
  plots_->set_grazings({});
  plots_->set_scenario(rig_->rig_scenario());
  plots_->set_scrolling_paused(false);
  update_compared_plots();
  update_title();
  statusBar()->showMessage(
      QString("Driving the rig on %1: measured (black), the model on the same voltage (blue), "
              "measured − model (pink). Pause sends S and holds 0 V")
          .arg(rig_->device()),
      15000);
}

void MainWindow::on_rig_ended(const QString& alert) {
  toolbar_->show_running(false);
  drain_samples();  // the run's last samples
  if (!alert.isEmpty()) {
    statusBar()->showMessage(alert);
  } else if (!rig_->finished().isEmpty()) {
    statusBar()->showMessage(rig_->finished(), 15000);
  }
  update_arm();
  update_title();
}

void MainWindow::leave_rig() {
  if (!showing_rig()) return;
  runs_.show_run();
  readouts_->set_shown(true);
  if (!rig_->connected()) rig_->status_label()->hide();
  cursor_.reset();
  plots_->set_cursor(std::nullopt);
  plots_->set_scenario(scenario_);
  plots_->set_markers(changes_.markers());
  plots_->set_grazings(grazings_);
  update_compared_plots();
  update_title();
  update_arm();
}

}  // namespace smarm::ui
