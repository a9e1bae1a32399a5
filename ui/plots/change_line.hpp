// A change marker on a time plot: the dashed vertical line at the time a setting changed
// ("K 10 → 5"), and on the angle plot its label reading upwards beside the line, at the top
// of the plot unless the plot's legend is there: then under the legend, or at the bottom
// where there is no room under it (a recent change is at the right, where the legend is).
#pragma once

#include <qwt_plot_marker.h>
#include <QColor>
#include <QRectF>

namespace smarm::ui {

class ChangeLine : public QwtPlotMarker {
 public:
  /// The line at t_s, `width_px` wide; `label` (empty: none) at `label_pt` points.
  ChangeLine(double t_s, double width_px, const QString& label, double label_pt);

  /// Where the label was last drawn, in the canvas's pixels (empty before, or without one).
  QRectF label_rect() const { return label_rect_; }

 protected:
  void drawLabel(QPainter* painter, const QRectF& canvas, const QPointF& at) const override;

 private:
  mutable QRectF label_rect_;
};

}  // namespace smarm::ui
