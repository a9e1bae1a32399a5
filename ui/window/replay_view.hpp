// File ▸ Replay a CSV log as the window shows it: the log in the run's place on the plots and
// in the 3D view, with its own scenario and change markers, and Play moving the cursor
// through it at the set speed (a log lists no near-grazings). Leaving it brings the run back
// as it was.
#pragma once

#include <optional>
#include <vector>

#include "core/io/changes.hpp"
#include "core/scenario/scenario.hpp"
#include "ui/session/replay.hpp"

namespace smarm::ui {

class ArmView;
class HistoryScrubber;
class PlotPanel;
class RunHistories;

class ReplayView {
 public:
  /// Shows a log in `runs` on `plots`, `arm` and `scrubber` (all must outlive it).
  ReplayView(RunHistories& runs, PlotPanel& plots, ArmView& arm, HistoryScrubber& scrubber);

  /// Shows `log` (the run is put aside the first time), paused.
  void show(ReplayLog log);
  /// Back to the run, with its `settings`, `changes` and near-grazings (`grazings_s`, their
  /// times) on the plots again and no cursor (nothing to do when no log is shown).
  void leave(const Scenario& settings, const std::vector<ChangeMarker>& changes,
             const std::vector<double>& grazings_s);
  bool active() const { return log_.has_value(); }
  /// The log shown (only while active()).
  const ReplayLog& log() const { return *log_; }

  /// Plays or pauses (nothing to do when no log is shown).
  void set_playing(bool playing);
  bool playing() const { return clock_.playing(); }
  /// The cursor after the time since the last frame at `speed`, in the log shown (not
  /// empty); playing pauses at its end.
  double advance(double cursor_s, double speed);

 private:
  RunHistories& runs_;
  PlotPanel& plots_;
  ArmView& arm_;
  HistoryScrubber& scrubber_;
  std::optional<ReplayLog> log_;
  ReplayClock clock_;
};

}  // namespace smarm::ui
