#include "ui/plots/direction_arrows.hpp"

#include <qwt_plot_curve.h>
#include <qwt_scale_map.h>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "ui/plots/history_series.hpp"

namespace smarm::ui {

DirectionArrows::DirectionArrows(const QwtPlotCurve* curve) : curve_(curve) {
  setZ(curve->z() + 1);
  setItemAttribute(QwtPlotItem::Legend, false);
  setRenderHint(QwtPlotItem::RenderAntialiased, true);
}

std::vector<DirectionArrow> DirectionArrows::arrows(const QwtScaleMap& xm,
                                                    const QwtScaleMap& ym) const {
  const auto* data = dynamic_cast<const HistorySeries*>(curve_->data());
  std::vector<DirectionArrow> out;
  if (!data || data->size() < 2 || !curve_->isVisible()) return out;
  const std::size_t n = data->size();
  auto pixel = [&](std::size_t i) {
    const QPointF d = data->sample(i);
    return QPointF(xm.transform(d.x()), ym.transform(d.y()));
  };
  auto finite = [](QPointF p) { return std::isfinite(p.x()) && std::isfinite(p.y()); };
  double length = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const QPointF a = pixel(i - 1), b = pixel(i);
    if (finite(a) && finite(b)) length += std::hypot(b.x() - a.x(), b.y() - a.y());
  }
  const double spacing = std::max(kSpacingPx, length / kMax);
  double next = spacing / 2.0;
  double walked = 0.0;
  std::size_t back = 0;  // trails i by at least 6 px of screen
  for (std::size_t i = 1; i < n && static_cast<int>(out.size()) < kMax; ++i) {
    const QPointF a = pixel(i - 1), p = pixel(i);
    if (!finite(a) || !finite(p)) continue;
    walked += std::hypot(p.x() - a.x(), p.y() - a.y());
    while (back + 1 < i) {
      const QPointF q = pixel(back + 1);
      if (std::hypot(p.x() - q.x(), p.y() - q.y()) < 6.0) break;
      ++back;
    }
    if (walked < next) continue;
    const QPointF q = pixel(back);
    const double d = std::hypot(p.x() - q.x(), p.y() - q.y());
    if (d < 6.0) continue;  // not moving on screen yet: the next sample
    out.push_back({data->sample(i), QPointF((p.x() - q.x()) / d, (p.y() - q.y()) / d), data->t(i)});
    next = walked + spacing;
  }
  return out;
}

void DirectionArrows::draw(QPainter* painter, const QwtScaleMap& xm, const QwtScaleMap& ym,
                           const QRectF&) const {
  QPen pen = curve_->pen();
  pen.setColor(pen.color().darker(140));
  pen.setWidthF(pen.widthF() * 1.3);
  pen.setCapStyle(Qt::RoundCap);
  painter->setPen(pen);
  const double len = 5.0 + 4.0 * pen.widthF();
  for (const DirectionArrow& a : arrows(xm, ym)) {
    const QPointF tip(xm.transform(a.at.x()), ym.transform(a.at.y()));
    for (double side : {1.0, -1.0}) {
      const double ang = side * 0.45;
      const double bx = -(a.direction.x() * std::cos(ang) - a.direction.y() * std::sin(ang));
      const double by = -(a.direction.x() * std::sin(ang) + a.direction.y() * std::cos(ang));
      painter->drawLine(tip, tip + QPointF(bx, by) * len);
    }
  }
}

}  // namespace smarm::ui
