// File ▸ Export: the runs shown as a CSV log with its settings and changes beside it, the
// plots as they are as a figure, or the whole run as the headless figure.
#pragma once

#include <QString>
#include <vector>

#include "core/io/changes.hpp"
#include "core/scenario/scenario.hpp"
#include "ui/plots/figure.hpp"

namespace smarm::ui {

class PlotPanel;
class RunHistories;

/// Every export writes whole or not at all; each returns what to tell in the status bar, or
/// throws std::exception with the reason (and writes nothing).
class RunExport {
 public:
  /// Exports what `runs` and `plots` show (both must outlive it).
  RunExport(const RunHistories& runs, PlotPanel& plots);

  /// The run (or only the plots' visible time range) to `path`, whole samples only; in
  /// Compare mode every controller's, as `smarm compare --csv` groups them. Beside it:
  /// OUT.scenario.json (`settings`, as they are when exported) and OUT.changes.csv (the
  /// `changes` within the samples written, for a replay to mark again).
  QString csv(const QString& path, bool visible_only, const Scenario& settings,
              const std::vector<ChangeMarker>& changes) const;
  /// The plots as they are now (time range, overlays), titled with the name and description
  /// of `settings`.
  QString plots_figure(const QString& path, const FigureOptions& options,
                       const Scenario& settings) const;
  /// The whole run in options.layout, with its `changes` marked: the same pixels as
  /// `smarm run --layout … --size …`. `drawn` is the scenario of the run shown (a replayed
  /// log's, or `settings`); in Compare mode every controller's run, on the same axes.
  QString run_figure(const QString& path, FigureOptions options, const Scenario& settings,
                     const Scenario& drawn, const std::vector<ChangeMarker>& changes) const;

 private:
  const RunHistories& runs_;
  PlotPanel& plots_;
};

}  // namespace smarm::ui
