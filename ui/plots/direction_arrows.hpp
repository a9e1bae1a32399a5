// Arrowheads along the live X–Y curve that show which way the loop runs.
#pragma once

#include <qwt_plot_item.h>
#include <QPointF>
#include <vector>

class QwtPlotCurve;

namespace smarm::ui {

/// One arrowhead: where (data coordinates), which way on screen (a unit vector in pixels,
/// y down) and the time of the sample it points from, s.
struct DirectionArrow {
  QPointF at;
  QPointF direction;
  double t_s;
};

/// Arrowheads along a curve of a HistorySeries, in the direction it was travelled: at even
/// distances along its path on screen (so they look the same whatever the axes' scales), at
/// most kMax of them, each pointing along the last 6 px of the path before it. Drawn in the
/// curve's colour, darker.
class DirectionArrows : public QwtPlotItem {
 public:
  static constexpr int kMax = 16;
  static constexpr double kSpacingPx = 150.0;

  /// Follows `curve` (which must outlive it), just above it.
  explicit DirectionArrows(const QwtPlotCurve* curve);
  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 1; }

  /// Where the arrows go with these scale maps; none for a hidden curve.
  std::vector<DirectionArrow> arrows(const QwtScaleMap& xm, const QwtScaleMap& ym) const;
  void draw(QPainter* painter, const QwtScaleMap& xm, const QwtScaleMap& ym,
            const QRectF& canvas) const override;

 private:
  const QwtPlotCurve* curve_;
};

}  // namespace smarm::ui
