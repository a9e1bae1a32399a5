// The stacked figure of a run (angle, voltage, temperature, martensite fraction on one time
// axis) or one of its plots, rendered with QwtPlotRenderer to PNG, SVG or PDF (chosen by the
// file's extension). Needs a QApplication; the offscreen platform is enough.
#pragma once

#include <QImage>
#include <QString>
#include <optional>
#include <vector>

#include "core/sample.hpp"
#include "core/scenario.hpp"
#include "ui/plot_panel.hpp"

namespace smarm::ui {

struct FigureOptions {
  int width_px = 1200;
  int height_px = 1500;
  double dpi = 150.0;
  QString title;  ///< Above the plots; empty: the scenario's name and description.
  /// One plot only (PlotPanel::kAngle …, or kXY); empty: the four stacked time plots.
  std::optional<PlotPanel::Plot> only;
};

/// Writes the figure of `samples` (the whole run) to `path`; throws std::runtime_error with
/// the path and the reason when it cannot (unknown extension, unwritable file).
void write_figure(const std::vector<Sample>& samples, const Scenario& scenario, const QString& path,
                  const FigureOptions& options);

/// Renders the plots of a panel as they are now (its time range, overlays) to `path`.
void write_panel_figure(const PlotPanel& panel, const QString& title, const QString& path,
                        const FigureOptions& options);

/// The same as an image (for the clipboard).
QImage render_panel_image(const PlotPanel& panel, const QString& title,
                          const FigureOptions& options);

/// Parses "WxH" (pixels), e.g. "1600x1200".
std::optional<std::pair<int, int>> parse_size(const QString& text);

}  // namespace smarm::ui
