#include "ui/plots/segment_curve.hpp"

#include <qwt_scale_map.h>
#include <QPaintEngine>
#include <QPainter>
#include <algorithm>
#include <cmath>
#include <optional>

namespace smarm::ui {
namespace {

// The part of l inside r (Liang–Barsky), if any.
std::optional<QLineF> clipped(const QLineF& l, const QRectF& r) {
  const double dx = l.dx(), dy = l.dy();
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {l.x1() - r.left(), r.right() - l.x1(), l.y1() - r.top(),
                       r.bottom() - l.y1()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return std::nullopt;  // parallel to that edge, outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return std::nullopt;
  }
  return QLineF(l.pointAt(t0), l.pointAt(t1));
}

}  // namespace

void SegmentCurve::drawLines(QPainter* painter, const QwtScaleMap& xm, const QwtScaleMap& ym,
                             const QRectF& canvas, int from, int to) const {
  const QPen& pen = this->pen();
  const bool raster =
      painter->paintEngine() && painter->paintEngine()->type() == QPaintEngine::Raster;
  // A translucent pen too: its segments overlap at the points and would darken there.
  if (!raster || pen.style() != Qt::SolidLine || pen.capStyle() == Qt::RoundCap ||
      !pen.brush().isOpaque() || to <= from) {
    QwtPlotCurve::drawLines(painter, xm, ym, canvas, from, to);
    return;
  }
  segments_.clear();
  const QwtSeriesData<QPointF>& d = *data();
  auto pixel = [&](int i) {
    const QPointF p = d.sample(static_cast<std::size_t>(i));
    return QPointF(xm.transform(p.x()), ym.transform(p.y()));
  };
  auto finite = [](const QPointF& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); };
  // Each segment clipped to a little more than the canvas: zoomed far in, a segment can
  // span more pixels than the rasteriser's fixed point holds.
  const QRectF clip = canvas.adjusted(-10, -10, 10, 10);
  QPointF a = pixel(from);
  for (int i = from + 1; i <= to; ++i) {
    const QPointF b = pixel(i);
    if (finite(a) && finite(b)) {  // NaN: a gap
      if (const auto l = clipped(QLineF(a, b), clip)) segments_.push_back(*l);
    }
    a = b;
  }
  painter->setPen(pen);
  painter->setBrush(Qt::NoBrush);
  painter->drawLines(segments_.data(), static_cast<int>(segments_.size()));
}

}  // namespace smarm::ui
