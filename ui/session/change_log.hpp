// The run's live changes as the plots mark them ("K 10 → 5" at t). A drag of a slider or
// typing into a box applies many changes a second; those of the same fields close together
// are one marker, and one undo step (SettingsUndo merges with the same window).
#pragma once

#include <QStringList>
#include <chrono>
#include <optional>
#include <vector>

#include "core/io/changes.hpp"
#include "core/scenario/scenario.hpp"

namespace smarm::ui {

/// Changes of the same fields at most this far apart (wall-clock time) are one change: one
/// marker here, one undo step in SettingsUndo.
inline constexpr std::chrono::milliseconds kMergeWindow{1500};

/// The markers of the changes the simulation applied in the current run. The last marker
/// grows while the same fields keep changing within kMergeWindow (it keeps its time and
/// describes the change from where it started), and goes when they come back to where they
/// started.
class ChangeLog {
 public:
  using Clock = std::chrono::steady_clock;

  /// The simulation applied a change from `before` to `after` at simulated time t_s, at wall
  /// time `now`. Returns whether the markers changed (a change of no field marks nothing).
  bool record(const Scenario& before, const Scenario& after, double t_s,
              Clock::time_point now = Clock::now());
  /// A new run: no markers.
  void clear();
  /// A session's run: its markers as they were saved (the next change is a marker of its own).
  void restore(std::vector<ChangeMarker> markers);
  const std::vector<ChangeMarker>& markers() const { return markers_; }

 private:
  std::vector<ChangeMarker> markers_;
  /// While the last marker grows: the settings before its first change, the fields it
  /// changes, and when it last changed.
  Scenario before_;
  QStringList fields_;
  std::optional<Clock::time_point> last_;
};

}  // namespace smarm::ui
