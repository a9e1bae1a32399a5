// Another run drawn over the live one: a pinned run, or a compared controller's run.
#pragma once

#include <QColor>
#include <QPointer>
#include <QRectF>
#include <QString>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/sim/run_history.hpp"
#include "ui/plots/history_series.hpp"
#include "ui/plots/xy_plot.hpp"

class QwtPlot;
class QwtPlotCurve;

namespace smarm::ui {

/// How another run looks; the two kinds differ only in this.
struct OverlayStyle {
  std::optional<QColor> colour;  ///< Empty: each time plot's first curve's own colour.
  int alpha = 255;               ///< Opacity of that colour, 0 … 255.
  double width_px = 2.0;         ///< Line width on the time plots at text scale 1.
  double z_offset = 0.0;         ///< −1: behind the live curves.
  bool on_xy =
      false;  ///< On the X–Y plot too, in `colour` (it needs one), as wide as the live curve.
};

/// A pinned run: faded, behind the live run, on the time plots only.
OverlayStyle pinned_style();
/// A compared controller's run: in `colour` beside the live run, on the X–Y plot too.
OverlayStyle compared_style(QColor colour);

/// The decimation budget of a curve on `plot`.
using BudgetOf = std::function<HistorySeries::Budget(const QwtPlot*)>;

/// A run drawn over the live one: on each time plot the quantity of its first curve (θ, V,
/// T, ξ), labelled "θ, LABEL" in the angle plot's legend, and, if its style says so, on the
/// X–Y plot. Its curves go with it.
class RunOverlay {
 public:
  /// `time_plots` in spec order (time_plot_specs()); `xy` for an on_xy style.
  RunOverlay(std::shared_ptr<const RunHistory> run, const QString& label, const OverlayStyle& style,
             const std::vector<QwtPlot*>& time_plots, XYPlot* xy, double text_scale);
  ~RunOverlay();
  RunOverlay(const RunOverlay&) = delete;
  RunOverlay& operator=(const RunOverlay&) = delete;

  /// Draws the run's samples in [t0_s, t1_s] on the time plots, and on the X–Y plot those
  /// or, with `xy_whole_run`, all of them.
  void set_range(double t0_s, double t1_s, bool xy_whole_run, const BudgetOf& budget);
  /// The X–Y curve plots `mode`'s fields.
  void set_xy_mode(XYMode mode);
  /// The bounds of its X–Y curve; invalid without one.
  QRectF xy_bounds() const;
  /// The greatest value it draws now on time plot `plot` (in spec order); 0 when none.
  double max_y(std::size_t plot) const;

 private:
  struct Trace {
    QPointer<QwtPlot> plot;  ///< The X–Y plot may go before the panel does.
    QwtPlotCurve* curve;
    HistorySeries* series;  ///< Owned by the curve.
  };
  Trace add(QwtPlot* plot, const QString& title, const QPen& pen, double z_offset, bool legend,
            XYFields fields);

  std::shared_ptr<const RunHistory> run_;
  std::vector<Trace> time_;
  std::optional<Trace> xy_;
};

}  // namespace smarm::ui
