#include "ui/plots/axis_fit.hpp"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <QFontMetrics>
#include <algorithm>
#include <cmath>

#include "ui/plots/tick_fit.hpp"

namespace smarm::ui {

bool align_axes(const std::vector<QwtPlot*>& plots) {
  // The widest numbers of any time plot set the left axis of all, so that their canvases line
  // up; measured without the minimum set before (extent() includes it), so that the axes
  // follow their numbers and a smaller text gets its narrower axes back.
  std::vector<double> before;
  for (QwtPlot* p : plots) {
    QwtAbstractScaleDraw* draw = p->axisWidget(QwtPlot::yLeft)->scaleDraw();
    before.push_back(draw->minimumExtent());
    draw->setMinimumExtent(0.0);
  }
  int extent = 0;
  for (QwtPlot* p : plots) {
    QwtScaleWidget* w = p->axisWidget(QwtPlot::yLeft);
    extent = std::max(extent, static_cast<int>(w->scaleDraw()->extent(w->font())));
  }
  bool changed = false;
  for (std::size_t i = 0; i < plots.size(); ++i) {
    plots[i]->axisWidget(QwtPlot::yLeft)->scaleDraw()->setMinimumExtent(extent + 4.0);
    changed = changed || before[i] != extent + 4.0;
  }
  // The time axis maps onto its widget less the room its first and last numbers take beyond
  // it: the same room on every plot, numbered or bare.
  int start = 0;
  int end = 0;
  for (QwtPlot* p : plots) {
    QwtScaleWidget* w = p->axisWidget(QwtPlot::xBottom);
    if (!w->scaleDraw()->hasComponent(QwtAbstractScaleDraw::Labels)) continue;
    int s0 = 0;
    int e0 = 0;
    w->scaleDraw()->getBorderDistHint(w->font(), s0, e0);  // its numbers' own, no minimum
    start = std::max(start, s0);
    end = std::max(end, e0);
  }
  for (QwtPlot* p : plots) {
    QwtScaleWidget* w = p->axisWidget(QwtPlot::xBottom);
    int s0 = 0;
    int e0 = 0;
    w->getMinBorderDist(s0, e0);
    changed = changed || s0 != start || e0 != end;
    w->setMinBorderDist(start, end);
  }
  return changed;
}

void fit_tick_counts(QwtPlot* plot) {
  const QFontMetrics y_font(plot->axisFont(QwtPlot::yLeft));
  plot->setAxisMaxMajor(
      QwtPlot::yLeft,
      fitted_max_major(plot->canvas()->height(), tick_room(y_font.height(), y_font.height())));
  const QFontMetrics x_font(plot->axisFont(QwtPlot::xBottom));
  const QwtInterval x = plot->axisInterval(QwtPlot::xBottom);
  const double widest = std::max(std::abs(x.minValue()), std::abs(x.maxValue()));
  const QString longest = QString::number(widest, 'f', widest < 10.0 ? 1 : 0);
  plot->setAxisMaxMajor(
      QwtPlot::xBottom,
      fitted_max_major(plot->canvas()->width(),
                       tick_room(x_font.horizontalAdvance(longest + "0"), x_font.height())));
}

VoltageMargin voltage_margin(double range_V, double label_px, double height_px) {
  // Outside, the margin takes label_px of the canvas: m / (range + 2 m) · height = label_px.
  const bool outside = 4.0 * label_px <= height_px;
  const double margin =
      outside ? std::max(0.05 * range_V, label_px * range_V / (height_px - 2.0 * label_px))
              : 0.05 * range_V;
  return {margin, outside};
}

void fit_voltage_axis(QwtPlot* plot, QwtPlotMarker* v_min_line, QwtPlotMarker* v_max_line,
                      const ActuatorSettings& g, double height_px, double room_px) {
  // V_max's label above its line and V_min's under it, inside the canvas; on a plot too
  // short for that (large text), both inside the limits.
  const double label_px =
      (v_max_line ? v_max_line->label().textSize().height() + v_max_line->spacing() : 0.0) + 6.0;
  const double range = g.v_max_V - g.v_min_V;
  const VoltageMargin m = voltage_margin(range, label_px, height_px);
  if (v_max_line && v_min_line) {
    v_max_line->setLabelAlignment(Qt::AlignLeft |
                                  (m.labels_outside ? Qt::AlignTop : Qt::AlignBottom));
    v_min_line->setLabelAlignment(Qt::AlignLeft |
                                  (m.labels_outside ? Qt::AlignBottom : Qt::AlignTop));
  }
  plot->setAxisScale(
      QwtPlot::yLeft, g.v_min_V - m.margin_V, g.v_max_V + m.margin_V,
      fitted_step(range + 2.0 * m.margin_V, nice_step(range / 5.0), height_px, room_px));
}

}  // namespace smarm::ui
