// The window's sessions (docs/sessions.md): File ▸ Save session writes the run's journal,
// markers, pinned runs and view into one file; File ▸ Open session re-simulates the journal
// to the saved time and shows it there, paused, as it was shown.
#include <QApplication>
#include <QStatusBar>
#include <algorithm>

#include "core/io/session_file.hpp"
#include "ui/panels/compare_dock.hpp"
#include "ui/plots/plot_specs.hpp"
#include "ui/window/compare_view.hpp"
#include "ui/window/error_box.hpp"
#include "ui/window/history_scrubber.hpp"
#include "ui/window/main_window.hpp"
#include "ui/window/replay_view.hpp"

namespace smarm::ui {

Session MainWindow::session() {
  Session s;
  bool full = false;
  sim_.call([&](SimulationWorker& w) {
    s.journal = w.journal();
    s.time_s = w.time_s();
    full = w.journal_full();
  });
  if (full) {
    throw std::runtime_error(
        "the run has had more than " + std::to_string(kMaxLiveChanges) +
        " live changes, more than a session keeps: Reset, and save the new run's session");
  }
  s.markers = changes_.markers();
  for (std::size_t i = 0; i < pinned_.runs().size(); ++i) {
    s.pinned.push_back(
        {pinned_.labels()[i].toStdString(),
         {pinned_.runs()[i]->samples().begin(), pinned_.runs()[i]->samples().end()}});
  }
  s.pins_made = pinned_.pins_made();
  s.view = {.shown = shown_parts_.toStdString(),
            .text_scale = text_scale(),
            .plot_window_s = plots_->window_s(),
            .speed = toolbar_->speed(),
            .run_past_end = menus_->run_past_end()->isChecked(),
            .cursor_s = cursor_,
            .enlarged_plot = plots_->enlarged(),
            .metrics_from_s = compare_dock()->metrics_from_s()};
  s.scenario_file = file_->path().toStdString();
  s.saved_scenario = file_->saved();
  return s;
}

bool MainWindow::save_session(const QString& path, QString* error) {
  return reported(statusBar(), 6000, error, [&] {
    if (replaying()) {
      throw std::runtime_error("a log is being replayed: Run goes back to the run, then save");
    }
    const Session s = session();
    save_session_file(path.toStdString(), s);
    return QString("Saved the session at t = %1 s to %2").arg(s.time_s, 0, 'g', 6).arg(path);
  });
}

bool MainWindow::open_session(const QString& path, QString* error) {
  return reported(statusBar(), 8000, error, [&] {
    const Session s = load_session_file(path.toStdString());
    if (s.view.enlarged_plot && *s.view.enlarged_plot >= time_plot_specs().size()) {
      throw std::runtime_error(path.toStdString() + ": view.enlarged_plot: there are only " +
                               std::to_string(time_plot_specs().size()) + " plots");
    }
    set_running(false);
    leave_replay();
    QString refusal;
    sim_.call([&](SimulationWorker& w) { w.begin_replay(s.journal, &refusal); });
    if (!refusal.isEmpty())
      throw std::runtime_error(path.toStdString() + ": " + refusal.toStdString());
    // In pieces the sample buffer holds, each drained into the history (as run_until()).
    const double piece_s = 0.5 * static_cast<double>(SimulationThread::kBufferSamples) /
                           s.journal.start.output_rate_hz;
    double reached = 0.0;
    do {
      reached = std::min(s.time_s, reached + piece_s);
      sim_.call([&](SimulationWorker& w) { w.replay_until(reached); });
      QApplication::processEvents();  // restarted, the status, a failure if one came
      drain_samples();
    } while (reached < s.time_s && failure_.isEmpty());
    Scenario now;
    sim_.call([&](SimulationWorker& w) { now = w.settings(); });
    show_session(s, now);
    return QString("Opened the session %1, paused at t = %2 s: Run goes on from there")
        .arg(path)
        .arg(s.time_s, 0, 'g', 6);
  });
}

void MainWindow::show_session(const Session& s, const Scenario& now) {
  // The run restarted on the journal's first settings (on_restarted: an undo step back to
  // the settings before the session); its changes since are the session's, not undo steps.
  scenario_ = now;
  file_->restore(QString::fromStdString(s.scenario_file), s.saved_scenario);
  changes_.restore(s.markers);
  plots_->set_markers(changes_.markers());
  std::vector<std::pair<QString, RunHistory>> pins;
  for (const PinnedRunRecord& p : s.pinned) {
    RunHistory h;
    h.append(p.samples);
    pins.emplace_back(QString::fromStdString(p.label), std::move(h));
  }
  pinned_.restore(std::move(pins), s.pins_made);
  plots_->clear_overlays();
  for (std::size_t i = 0; i < pinned_.runs().size(); ++i) {
    plots_->add_overlay(pinned_.runs()[i], pinned_.labels()[i]);
  }
  set_presentation(QString::fromStdString(s.view.shown), s.view.text_scale);
  set_plot_window(s.view.plot_window_s);
  set_speed(s.view.speed);
  menus_->run_past_end()->setChecked(s.view.run_past_end);
  compare_dock()->set_metrics_from_silently(s.view.metrics_from_s);
  compare_view_->update_metrics();
  show_scenario(now);
  plots_->set_enlarged(s.view.enlarged_plot);
  if (s.view.cursor_s) {
    scrub_to(*s.view.cursor_s);
  } else {
    resume_live();
  }
  drain_samples();
  update_title();
}

}  // namespace smarm::ui
