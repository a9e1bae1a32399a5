#include "ui/plots/change_line.hpp"

#include <qwt_plot.h>
#include <qwt_plot_legenditem.h>
#include <qwt_text.h>
#include <QPainter>

#include "ui/plots/plot_style.hpp"

namespace smarm::ui {
namespace {

const QColor kChangeColour(90, 60, 140);

}  // namespace

ChangeLine::ChangeLine(double t_s, double width_px, const QString& label, double label_pt) {
  setLineStyle(QwtPlotMarker::VLine);
  setLinePen(QPen(QColor(90, 60, 140, 200), width_px, Qt::DashLine));
  setXValue(t_s);
  setZ(40);
  if (label.isEmpty()) return;
  QwtText text = note_text(label, kChangeColour);
  QFont f = text.font();
  f.setPointSizeF(label_pt);
  text.setFont(f);
  text.setBackgroundBrush(QColor(255, 255, 255, 200));
  setLabel(text);
  setLabelOrientation(Qt::Vertical);
}

void ChangeLine::drawLabel(QPainter* painter, const QRectF& canvas, const QPointF& at) const {
  label_rect_ = QRectF();
  if (label().isEmpty()) return;
  const QSizeF size = label().textSize(painter->font());  // upright
  const double gap = spacing() + 0.5 * linePen().widthF();
  QRectF legend;
  if (const QwtPlot* plot = this->plot()) {
    for (const QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotLegend)) {
      if (item->isVisible()) legend = static_cast<const QwtPlotLegendItem*>(item)->geometry(canvas);
    }
  }
  // Beside the line (right of it, or left at the right edge), first reading upwards from the
  // top, then under the legend, then across under the legend (a short plot at large text),
  // then upwards from the bottom: the first place inside the canvas and clear of the legend.
  auto beside = [&](QRectF r) {
    if (r.right() > canvas.right()) r.moveRight(at.x() - gap);
    return r;
  };
  const QSizeF turned(size.height(), size.width());
  const double under =
      legend.isEmpty() ? canvas.top() + spacing() : legend.bottom() + spacing() + 1;
  const struct {
    QRectF rect;
    bool vertical;
  } places[] = {
      {beside(QRectF(QPointF(at.x() + gap, canvas.top() + spacing()), turned)), true},
      {beside(QRectF(QPointF(at.x() + gap, under), turned)), true},
      {beside(QRectF(QPointF(at.x() + gap, under), size)), false},
      {beside(QRectF(QPointF(at.x() + gap, canvas.bottom() - spacing() - turned.height()), turned)),
       true},
  };
  auto clear = [&](const QRectF& r) { return canvas.contains(r) && !r.intersects(legend); };
  const auto* place = &places[0];
  for (const auto& p : places) {
    if (clear(p.rect)) {
      place = &p;
      break;
    }
  }
  const QRectF rect = place->rect;
  painter->save();
  if (place->vertical) {
    painter->translate(rect.bottomLeft());
    painter->rotate(-90.0);
    label().draw(painter, QRectF(0.0, 0.0, rect.height(), rect.width()));
  } else {
    label().draw(painter, rect);
  }
  painter->restore();
  label_rect_ = rect;
}

}  // namespace smarm::ui
