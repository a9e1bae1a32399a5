#include "ui/plots/plot_style.hpp"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_text.h>
#include <QFrame>

#include "ui/plots/fixed_scale_draw.hpp"
#include "ui/plots/segment_curve.hpp"
#include "ui/plots/tick_fit.hpp"

namespace smarm::ui {

QwtPlot* make_plot(const QString& x_title, const QString& y_title, QWidget* parent) {
  auto* plot = new QwtPlot(parent);
  plot->setCanvasBackground(Qt::white);
  QFont f = plot->axisFont(QwtPlot::yLeft);
  f.setPointSizeF(kTickPt);
  for (int axis : {QwtPlot::yLeft, QwtPlot::xBottom}) {
    plot->setAxisFont(axis, f);
    plot->setAxisScaleDraw(axis, new FixedScaleDraw);
    plot->setAxisScaleEngine(axis, new FittedScaleEngine);
  }
  if (!x_title.isEmpty()) set_axis_title(plot, QwtPlot::xBottom, x_title);
  if (!y_title.isEmpty()) set_axis_title(plot, QwtPlot::yLeft, y_title);
  auto* grid = new QwtPlotGrid;
  grid->setMajorPen(QPen(QColor(225, 225, 225), 0));
  grid->attach(plot);
  if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
    canvas->setFrameStyle(static_cast<int>(QFrame::Box) | static_cast<int>(QFrame::Plain));
    canvas->setLineWidth(1);
  }
  return plot;
}

void set_axis_title(QwtPlot* plot, int axis, const QString& text, double text_scale) {
  QwtText title(text);
  QFont tf = plot->axisFont(axis);
  tf.setPointSizeF(kTitlePt * text_scale);
  tf.setBold(false);
  title.setFont(tf);
  plot->setAxisTitle(axis, title);
}

void scale_plot_text(QwtPlot* plot, double text_scale) {
  for (int axis : {static_cast<int>(QwtPlot::yLeft), static_cast<int>(QwtPlot::xBottom)}) {
    QFont f = plot->axisFont(axis);
    f.setPointSizeF(kTickPt * text_scale);
    plot->setAxisFont(axis, f);
    QwtText title = plot->axisTitle(axis);
    QFont tf = title.font();
    tf.setPointSizeF(kTitlePt * text_scale);
    title.setFont(tf);
    plot->setAxisTitle(axis, title);
  }
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotLegend)) {
    auto* legend = static_cast<QwtPlotLegendItem*>(item);
    QFont f = legend->font();
    f.setPointSizeF(kNotePt * text_scale);
    legend->setFont(f);
  }
  // The labels of limit lines, transformation marks and change markers ("V_max", "K 10 → 5").
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotMarker)) {
    auto* marker = static_cast<QwtPlotMarker*>(item);
    QwtText label = marker->label();
    if (label.isEmpty()) continue;
    QFont f = label.font();
    f.setPointSizeF(kNotePt * text_scale);
    label.setFont(f);
    marker->setLabel(label);
  }
}

void scale_plot_lines(QwtPlot* plot, double ratio) {
  for (QwtPlotItem* item : plot->itemList()) {
    if (item->rtti() == QwtPlotItem::Rtti_PlotCurve) {
      auto* curve = static_cast<QwtPlotCurve*>(item);
      QPen pen = curve->pen();
      pen.setWidthF(pen.widthF() * ratio);
      curve->setPen(pen);
    } else if (item->rtti() == QwtPlotItem::Rtti_PlotMarker) {
      auto* marker = static_cast<QwtPlotMarker*>(item);
      QPen pen = marker->linePen();
      if (pen.style() == Qt::NoPen || marker->lineStyle() == QwtPlotMarker::NoLine) continue;
      pen.setWidthF(pen.widthF() * ratio);
      marker->setLinePen(pen);
    }
  }
}

QwtPlotCurve* make_curve(const QString& title, const QPen& pen) {
  auto* c = new SegmentCurve(title);
  c->setPen(pen);
  c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  c->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
  return c;
}

QwtPlotMarker* add_limit_line(QwtPlot* plot, QColor colour, const QString& label) {
  auto* m = new QwtPlotMarker;
  m->setLineStyle(QwtPlotMarker::HLine);
  m->setLinePen(QPen(colour, 1.2, Qt::DashLine));
  m->setLabel(note_text(label, colour));
  m->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
  m->attach(plot);
  return m;
}

QwtPlotZoneItem* add_band(QwtPlot* plot, QColor colour, Qt::Orientation orientation) {
  auto* z = new QwtPlotZoneItem;
  z->setOrientation(orientation);
  z->setBrush(colour);
  z->setPen(QPen(Qt::NoPen));
  z->setZ(-1);
  z->attach(plot);
  return z;
}

QwtPlotLegendItem* add_legend(QwtPlot* plot, Qt::Alignment where, int columns) {
  auto* legend = new QwtPlotLegendItem;
  legend->setAlignment(where);
  legend->setBackgroundBrush(QColor(255, 255, 255, 200));
  legend->setBorderPen(QPen(QColor(200, 200, 200)));
  legend->setBorderRadius(3);
  legend->setMargin(2);
  legend->setSpacing(2);
  legend->setItemMargin(0);
  QFont f = legend->font();
  f.setPointSizeF(kNotePt);
  legend->setFont(f);
  legend->setMaxColumns(static_cast<uint>(columns));
  legend->attach(plot);
  return legend;
}

QwtText note_text(const QString& text, QColor colour) {
  QwtText t(text);
  t.setColor(colour);
  QFont f = t.font();
  f.setPointSizeF(kNotePt);
  t.setFont(f);
  return t;
}

}  // namespace smarm::ui
