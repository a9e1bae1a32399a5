// The live plots' mouse: a rubber band zooms, the tracker reads values under the cursor.
#pragma once

#include <qwt_plot_zoomer.h>
#include <QString>
#include <functional>

namespace smarm::ui {

/// Zooms with a rubber band and reads out the pointer's position with its units
/// ("t = 12.30 s,  θ = 30.12 °"), or, given `values_at`, the plot's curves at the pointer's
/// time ("t = 12.30 s:  θ = 30.12°,  θ_d = 30.00°").
class PlotZoomer : public QwtPlotZoomer {
 public:
  /// `values_at(x)` returns the readout at x, or an empty string for the pointer's height.
  PlotZoomer(QWidget* canvas, QString x_name, QString x_unit, QString y_name, QString y_unit,
             std::function<QString(double)> values_at = {});

 protected:
  QwtText trackerTextF(const QPointF& p) const override;

 private:
  QString x_name_, x_unit_, y_name_, y_unit_;
  std::function<QString(double)> values_at_;
};

}  // namespace smarm::ui
