// Replaying a CSV log through the window: the log with the scenario saved beside it, and the
// clock that moves the cursor through it at the set speed.
#pragma once

#include <QElapsedTimer>
#include <QString>
#include <memory>
#include <vector>

#include "core/io/changes.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/run_history.hpp"
#include "core/sim/sample.hpp"

namespace smarm::ui {

struct ReplayLog {
  QString path;
  std::vector<Sample> samples;
  Scenario scenario;  ///< From LOG.scenario.json when present, else the defaults named after it.
  std::vector<ChangeMarker> markers;  ///< From LOG.changes.csv when present.
  /// The model fitted to this log (File ▸ Fit to a log…), on its times, drawn beside it;
  /// null for a log replayed alone.
  std::shared_ptr<const RunHistory> fitted;
  /// What the title calls it; empty: the file name of `path`.
  QString title;
};

/// Reads a log (and its sidecar); throws std::exception with the reason.
ReplayLog load_replay(const QString& csv_path);

class ReplayClock {
 public:
  void set_playing(bool playing);
  bool playing() const { return playing_; }
  /// The cursor after the wall time since the last call at `speed`, stopping (and pausing)
  /// at `end`.
  double advance(double cursor, double end, double speed);

 private:
  bool playing_ = false;
  QElapsedTimer clock_;
};

}  // namespace smarm::ui
