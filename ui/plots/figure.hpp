// Figures of a run: the stacked time plots (angle, voltage, temperature, martensite fraction
// on one time axis), the hysteresis loops of the whole run, or both; or one plot. Rendered
// with QwtPlotRenderer to PNG, SVG or PDF in memory, with a title and a caption, and written
// whole or not at all. Needs a QApplication; the offscreen platform is enough.
#pragma once

#include <QByteArray>
#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

#include "core/io/changes.hpp"
#include "core/io/figure_plugin.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"
#include "ui/plots/plot_panel.hpp"

namespace smarm::ui {

struct FigureOptions {
  int width_px = 1200;
  int height_px = 1500;
  double dpi = 150.0;
  QString title;  ///< Above the plots; empty: the scenario's name and description.
  /// One plot only: the index of a time plot (time_plot_specs()), or PlotPanel::kXYPlot;
  /// empty: what `layout` says.
  std::optional<int> only;
  /// For a whole run (render_figure): the stacked time plots, the loops, or both.
  FigureLayout layout = FigureLayout::stacked;
  QString caption;  ///< Under the plots; empty: none (a comparison's: its own, naming colours).
  bool no_caption = false;  ///< No caption at all, not even a comparison's own (for slides).
  /// For a whole run: its live changes, marked as on the workbench's plots.
  std::vector<ChangeMarker> markers;
};

/// Paints a figure with `paint` (the whole target, in the format's units) and encodes it at the
/// options' size and resolution: what every figure here and the heat map share. Throws
/// std::runtime_error when it cannot encode.
QByteArray encode_figure(FigureFormat format, const FigureOptions& options, const QString& title,
                         const std::function<void(QPainter&, const QRectF&)>& paint);
/// Paints a figure's white ground, its title band on top and its caption band at the bottom;
/// returns the room left between them.
QRectF paint_figure_frame(QPainter& p, const QRectF& target, const QString& title,
                          const QString& caption);

/// The scenario's name and description, as a figure's title.
QString default_title(const Scenario& s);

/// The figure of `samples` (the whole run), encoded; throws std::runtime_error when it
/// cannot be drawn.
QByteArray render_figure(const std::vector<Sample>& samples, const Scenario& scenario,
                         FigureFormat format, const FigureOptions& options);

/// A comparison figure's own caption: each run's name and the name of its colour.
QString comparison_caption(const std::vector<QString>& names, const std::vector<int>& colours);

/// The stacked time plots of a comparison: every run on the same axes, each in its colour
/// (comparison_colour(colours[i])), named in the legend ("PID 2"); the caption names the
/// colours unless the options give one (or none).
QByteArray render_comparison_figure(const std::vector<std::vector<Sample>>& runs,
                                    const std::vector<QString>& names,
                                    const std::vector<int>& colours, const Scenario& scenario,
                                    FigureFormat format, const FigureOptions& options);

/// The same written to `path` (format by extension) whole or not at all.
void write_comparison_figure(const std::vector<std::vector<Sample>>& runs,
                             const std::vector<QString>& names, const std::vector<int>& colours,
                             const Scenario& scenario, const QString& path,
                             const FigureOptions& options);

/// render_figure() written to `path` (format by extension) whole or not at all.
void write_figure(const std::vector<Sample>& samples, const Scenario& scenario, const QString& path,
                  const FigureOptions& options);

/// The plots of a panel as they are now (its time range, overlays), encoded.
QByteArray render_panel_figure(const PlotPanel& panel, const QString& title, FigureFormat format,
                               const FigureOptions& options);
/// The same written to `path` (format by extension) whole or not at all, its curves at a
/// figure's resolution (PlotPanel::set_figure_resolution, back to the screen's after); throws
/// std::runtime_error with the path and the reason.
void write_panel_figure(PlotPanel& panel, const QString& title, const QString& path,
                        const FigureOptions& options);

/// The same as an image (for the clipboard).
QImage render_panel_image(const PlotPanel& panel, const QString& title,
                          const FigureOptions& options);

}  // namespace smarm::ui
