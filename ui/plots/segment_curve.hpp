// A Qwt curve drawn as separate line segments on raster devices: the live plots' curves
// redraw ten minutes of samples in a few milliseconds (docs/performance.md, "The plots").
#pragma once

#include <qwt_plot_curve.h>
#include <QLineF>
#include <vector>

namespace smarm::ui {

/// On a raster device draws its polyline as separate segments: Qt rasterises each segment of
/// a solid, square-capped wide pen directly, where a polyline of thousands of points goes
/// through the general stroker and a polygon fill, about ten times slower. Joins at 1.6 px
/// are not visible. Vector devices (SVG, PDF), dashed, round-capped and translucent pens keep
/// the polyline: one path, dashes that run on across points, no darker overlaps.
class SegmentCurve : public QwtPlotCurve {
 public:
  using QwtPlotCurve::QwtPlotCurve;

 protected:
  void drawLines(QPainter* painter, const QwtScaleMap& xm, const QwtScaleMap& ym,
                 const QRectF& canvas, int from, int to) const override;

 private:
  mutable std::vector<QLineF> segments_;  ///< Reused from paint to paint.
};

}  // namespace smarm::ui
