#include "ui/plots/run_overlay.hpp"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <algorithm>
#include <utility>

#include "ui/plots/plot_specs.hpp"
#include "ui/plots/plot_style.hpp"

namespace smarm::ui {

OverlayStyle pinned_style() { return {std::nullopt, 85, 2.4, -1.0, false}; }

OverlayStyle compared_style(QColor colour) { return {colour, colour.alpha(), 2.0, 0.0, true}; }

RunOverlay::RunOverlay(std::shared_ptr<const RunHistory> run, const QString& label,
                       const OverlayStyle& style, const std::vector<QwtPlot*>& time_plots,
                       XYPlot* xy, double text_scale)
    : run_(std::move(run)) {
  const auto& specs = time_plot_specs();
  for (std::size_t i = 0; i < time_plots.size(); ++i) {
    const CurveSpec& c = specs.at(i).curves.front();
    QColor colour = style.colour.value_or(c.colour);
    colour.setAlpha(style.alpha);
    // The angle plot's legend names the run for every plot.
    time_.push_back(add(time_plots[i], i == 0 ? c.legend + ", " + label : QString(),
                        QPen(colour, style.width_px * text_scale, Qt::SolidLine), style.z_offset,
                        i == 0, {&Sample::t_s, curve_member(c)}));
  }
  if (style.on_xy && style.colour && xy) {
    QColor colour = *style.colour;
    colour.setAlpha(style.alpha);
    xy_ = add(xy->plot(), QString(), QPen(colour, 1.3 * text_scale), 0.0, true,
              xy_fields(xy->mode()));
  }
}

RunOverlay::~RunOverlay() {
  for (Trace& t : time_) {
    if (t.plot) delete t.curve;  // detaches itself; a plot deleted its own curves
  }
  if (xy_ && xy_->plot) delete xy_->curve;
}

RunOverlay::Trace RunOverlay::add(QwtPlot* plot, const QString& title, const QPen& pen,
                                  double z_offset, bool legend, XYFields fields) {
  QwtPlotCurve* curve = make_curve(title, pen);
  curve->setZ(curve->z() + z_offset);
  curve->setItemAttribute(QwtPlotItem::Legend, legend);
  auto* series = new HistorySeries(run_.get(), fields.x, fields.y);
  curve->setData(series);
  curve->attach(plot);
  return {plot, curve, series};
}

void RunOverlay::set_range(double t0_s, double t1_s, bool xy_whole_run, const BudgetOf& budget) {
  const std::size_t j0 = run_->lower_index(t0_s);
  const std::size_t j1 = std::min(run_->size(), run_->lower_index(t1_s) + 1);
  for (Trace& t : time_) t.series->set_range(j0, j1, budget(t.plot));
  if (!xy_) return;
  if (xy_whole_run) {
    xy_->series->set_range(0, run_->size(), budget(xy_->plot));
  } else {
    xy_->series->set_range(j0, j1, budget(xy_->plot));
  }
}

void RunOverlay::set_xy_mode(XYMode mode) {
  if (!xy_) return;
  const XYFields f = xy_fields(mode);
  xy_->series = new HistorySeries(run_.get(), f.x, f.y);
  xy_->curve->setData(xy_->series);  // deletes the previous series
}

QRectF RunOverlay::xy_bounds() const { return xy_ ? xy_->series->boundingRect() : QRectF(); }

double RunOverlay::max_y(std::size_t plot) const {
  return plot < time_.size() ? time_[plot].series->max_y() : 0.0;
}

}  // namespace smarm::ui
