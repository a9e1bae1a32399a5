#include "ui/window/replay_view.hpp"

#include "ui/plots/plot_panel.hpp"
#include "ui/scene/arm_view.hpp"
#include "ui/session/run_histories.hpp"
#include "ui/window/history_scrubber.hpp"

namespace smarm::ui {

ReplayView::ReplayView(RunHistories& runs, PlotPanel& plots, ArmView& arm,
                       HistoryScrubber& scrubber)
    : runs_(runs), plots_(plots), arm_(arm), scrubber_(scrubber) {}

void ReplayView::show(ReplayLog log) {
  runs_.show_log(log.samples, log.fitted);
  plots_.set_scenario(log.scenario);
  arm_.set_plant(log.scenario.plant);
  scrubber_.set_replaying(true);
  log_ = std::move(log);
  plots_.set_markers(log_->markers);
  plots_.set_grazings({});
}

void ReplayView::leave(const Scenario& settings, const std::vector<ChangeMarker>& changes,
                       const std::vector<double>& grazings_s) {
  if (!log_) return;
  log_.reset();
  runs_.show_run();
  clock_.set_playing(false);
  scrubber_.set_replaying(false);
  plots_.set_cursor(std::nullopt);
  plots_.set_scenario(settings);
  plots_.set_markers(changes);
  plots_.set_grazings(grazings_s);
  arm_.set_plant(settings.plant);
}

void ReplayView::set_playing(bool playing) {
  if (!log_) return;
  clock_.set_playing(playing);
  scrubber_.show_playing(playing);
}

double ReplayView::advance(double cursor_s, double speed) {
  const double at = clock_.advance(cursor_s, runs_.own().samples().back().t_s, speed);
  if (!clock_.playing()) set_playing(false);
  return at;
}

}  // namespace smarm::ui
