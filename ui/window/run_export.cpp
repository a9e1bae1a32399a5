#include "ui/window/run_export.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/base/file_io.hpp"
#include "core/io/csv.hpp"
#include "core/study/compare.hpp"
#include "ui/plots/plot_panel.hpp"
#include "ui/session/run_histories.hpp"

namespace smarm::ui {

RunExport::RunExport(const RunHistories& runs, PlotPanel& plots) : runs_(runs), plots_(plots) {}

QString RunExport::csv(const QString& path, bool visible_only, const Scenario& settings,
                       const std::vector<ChangeMarker>& changes) const {
  const std::vector<ComparedRun> runs = runs_.runs(
      settings, visible_only ? std::optional(plots_.visible_range()) : std::nullopt, true);
  const std::vector<Sample>& chosen = runs.front().samples;
  const double whole_from = runs_.whole_from_s(settings);
  if (chosen.empty()) {
    throw std::runtime_error(
        (runs_.own().empty() || !std::isfinite(whole_from)
             ? path + ": there are no samples to export yet"
             : QString("%1: the range shown ends before t = %2 s, where the history's whole "
                       "samples start (older ones are kept as extremes for the plots only)")
                   .arg(path)
                   .arg(whole_from, 0, 'f', 2))
            .toStdString());
  }
  // Whether the file starts later than asked because older samples were thinned.
  const double asked_from =
      visible_only ? plots_.visible_range().first : runs_.own().samples().front().t_s;
  const bool cut = std::isfinite(whole_from) && whole_from > asked_from;
  AtomicFile csv(path.toStdString());
  AtomicFile scenario(scenario_sidecar_path(path.toStdString()));
  AtomicFile changes_file(changes_sidecar_path(path.toStdString()));
  std::vector<ChangeMarker> in_range;
  for (const ChangeMarker& m : changes) {
    if (m.t_s >= chosen.front().t_s && m.t_s <= chosen.back().t_s) in_range.push_back(m);
  }
  write_changes_csv(changes_file.stream(), in_range);
  if (runs.size() > 1) {
    write_comparison_csv(csv.stream(), runs);
  } else {
    write_csv(csv.stream(), chosen);
  }
  // The settings at the time of export; changes made during the run are not recorded.
  Scenario exported = settings;
  exported.description = (exported.description.empty() ? "" : exported.description + "; ") +
                         "settings when exported from the workbench";
  scenario.stream() << scenario_to_json(exported).dump(2) << '\n';
  csv.commit();
  scenario.commit();
  changes_file.commit();
  return (runs.size() > 1
              ? QString("Exported %1 samples of %2 controllers to %3 (and its .scenario.json, "
                        ".changes.csv)")
                    .arg(chosen.size())
                    .arg(runs.size())
                    .arg(path)
              : QString("Exported %1 samples to %2 (and its .scenario.json, .changes.csv)")
                    .arg(chosen.size())
                    .arg(path)) +
         (cut ? QString("; from t = %1 s, before which the history keeps only extremes")
                    .arg(chosen.front().t_s, 0, 'f', 2)
              : QString());
}

QString RunExport::plots_figure(const QString& path, const FigureOptions& options,
                                const Scenario& settings) const {
  QString title = QString::fromStdString(settings.name);
  if (!settings.description.empty()) title += " — " + QString::fromStdString(settings.description);
  write_panel_figure(plots_, title, path, options);
  return "Exported the figure to " + path;
}

QString RunExport::run_figure(const QString& path, FigureOptions options, const Scenario& settings,
                              const Scenario& drawn,
                              const std::vector<ChangeMarker>& changes) const {
  options.markers = changes;
  if (runs_.own().empty())
    throw std::runtime_error((path + ": there are no samples to draw yet").toStdString());
  if (runs_.compared(settings) > 0) {
    std::vector<std::vector<Sample>> samples;
    std::vector<QString> names;
    std::vector<int> colours;
    for (ComparedRun& r : runs_.runs(settings, std::nullopt, false)) {
      samples.push_back(std::move(r.samples));
      names.push_back(QString::fromStdString(r.name));
      colours.push_back(r.colour);
    }
    write_comparison_figure(samples, names, colours, settings, path, options);
  } else {
    write_figure(runs_.own().samples().copy(), drawn, path, options);
  }
  return "Exported the figure of the whole run to " + path;
}

}  // namespace smarm::ui
