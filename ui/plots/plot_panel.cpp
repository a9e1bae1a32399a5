#include "ui/plots/plot_panel.hpp"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>
#include <QMouseEvent>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/base/units.hpp"
#include "core/model/transformation_temperatures.hpp"
#include "ui/plots/axis_fit.hpp"
#include "ui/plots/band_caption.hpp"
#include "ui/plots/change_line.hpp"
#include "ui/plots/grazing_marks.hpp"
#include "ui/plots/plot_magnifier.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/plot_zoomer.hpp"
#include "ui/plots/pop_out_window.hpp"
#include "ui/plots/run_overlay.hpp"
#include "ui/plots/tick_fit.hpp"
#include "ui/plots/time_zones.hpp"

namespace smarm::ui {
namespace {

constexpr double kDeg = units::kDegPerRad;
// A range of at most this many samples is drawn whole.
constexpr std::size_t kWholeUpTo = 4000;
// A figure's curves keep this many buckets whatever its size (a reader zooms into a PDF).
constexpr std::size_t kFigureBuckets = 1000;

}  // namespace

PlotPanel::PlotPanel(const RunHistory* history, QWidget* parent)
    : QWidget(parent), history_(history) {
  build_time_plots();
  grazing_marks_ = std::make_unique<GrazingMarks>(plots_);
  zones_ = std::make_unique<TimeZones>(plots_);
  xy_ = new XYPlot(history_);
  connect(xy_, &XYPlot::mode_chosen, this, &PlotPanel::set_xy_mode);
  connect(xy_, &XYPlot::whole_run_chosen, this, &PlotPanel::set_xy_whole_run);
  xy_->plot()->canvas()->installEventFilter(this);  // its numbers fit its size
  set_scenario(scenario_);
}

PlotPanel::~PlotPanel() { close_pop_outs(); }

QwtPlot* PlotPanel::plot(int index) const {
  return index == kXYPlot ? xy_->plot() : plots_.at(static_cast<std::size_t>(index));
}

std::vector<QwtPlot*> PlotPanel::every_plot() const {
  std::vector<QwtPlot*> every = plots_;
  every.push_back(xy_->plot());
  return every;
}

std::vector<PlotPanel::Arrow> PlotPanel::xy_arrows() const { return xy_->arrows(); }

void PlotPanel::build_time_plots() {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  const auto& specs = time_plot_specs();
  decorations_.resize(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    add_time_plot(i, specs[i]);
    layout->addWidget(plots_[i], specs[i].stretch);
  }
  set_axis_title(plots_.back(), QwtPlot::xBottom, "time (s)");
  caption_ = new BandCaption(this);
  layout->addWidget(caption_);
  align_axes(plots_);
}

void PlotPanel::add_time_plot(std::size_t i, const PlotSpec& spec) {
  QwtPlot* plot = make_plot({}, spec.y_title, this);
  plot->setMinimumHeight(110);
  plots_.push_back(plot);
  add_decorations(i, spec);
  if (spec.y_range == YRange::fixed) {
    plot->setAxisScale(QwtPlot::yLeft, spec.y_min, spec.y_max, spec.y_step);
  }
  add_legend(plot);
  add_mouse(i, spec);
  plot->canvas()->installEventFilter(this);                    // a double-click enlarges it
  plot->axisWidget(QwtPlot::yLeft)->installEventFilter(this);  // its title fits its length
}

// The curves with what the spec draws around them, and the cursor's line.
void PlotPanel::add_decorations(std::size_t i, const PlotSpec& spec) {
  QwtPlot* plot = plots_[i];
  Decorations& d = decorations_[i];
  // Bands first, so the curves are drawn over them.
  if (spec.has(Decoration::transformation_bands)) {
    d.austenite_band = add_band(plot, mark_colour(Mark::austenite_band), Qt::Horizontal);
    d.martensite_band = add_band(plot, mark_colour(Mark::martensite_band), Qt::Horizontal);
    d.austenite_band->setTitle("A_s…A_f");
    d.martensite_band->setTitle("M_f…M_s");
  }
  for (const CurveSpec& c : spec.curves) {
    QwtPlotCurve* curve = make_curve(c.legend, QPen(c.colour, 1.6, c.style));
    curve->attach(plot);
    auto* series = new HistorySeries(history_, &Sample::t_s, curve_member(c));
    curve->setData(series);
    curves_.push_back({i, &c, curve, series});
  }
  if (spec.has(Decoration::voltage_limit_lines)) {
    d.v_min_line = add_limit_line(plot, mark_colour(Mark::voltage_limits), "V_min");
    d.v_max_line = add_limit_line(plot, mark_colour(Mark::voltage_limits), "V_max");
    d.v_min_line->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
  }
  if (spec.has(Decoration::safe_temperature_line)) {
    d.T_limit_line = add_limit_line(plot, mark_colour(Mark::safe_temperature), "safe limit");
  }
  auto* m = new QwtPlotMarker;
  m->setLineStyle(QwtPlotMarker::VLine);
  m->setLinePen(QPen(QColor(0, 0, 0, 170), 1.5, Qt::SolidLine));
  m->setZ(50);
  m->setVisible(false);
  m->attach(plot);
  cursor_lines_.push_back(m);
}

// One time axis: a box zoom, a pan (middle button) or the wheel in one plot sets the time
// range of them all (inspect).
void PlotPanel::add_mouse(std::size_t i, const PlotSpec& spec) {
  QwtPlot* plot = plots_[i];
  auto* zoomer = new PlotZoomer(plot->canvas(), "t", "s", spec.cursor_name, spec.cursor_unit,
                                [this, i](double t) { return values_at(i, t); });
  zoomers_.push_back(zoomer);
  connect(zoomer, &QwtPlotZoomer::zoomed, this, [this, plot](const QRectF&) { inspect(plot); });
  auto* panner = new QwtPlotPanner(plot->canvas());
  panner->setMouseButton(Qt::MiddleButton);
  connect(panner, &QwtPlotPanner::panned, this, [this, plot](int, int) { inspect(plot); });
  new PlotMagnifier(plot->canvas(), [this, plot] { inspect(plot); });
}

void PlotPanel::set_enlarged(std::optional<std::size_t> index) {
  if (index && *index >= plots_.size()) index.reset();
  if (index == enlarged_) return;
  enlarged_ = index;
  arrange_time_plots();
  emit enlarged_changed(enlarged_);
}

void PlotPanel::arrange_time_plots() {
  // The time axis is titled under the lowest plot shown, and under a popped-out one; a
  // popped-out plot lives in its own window and is left shown.
  for (std::size_t i = 0; i < plots_.size(); ++i) {
    const bool away = popped_out(static_cast<int>(i)) != nullptr;
    if (!away) plots_[i]->setVisible(!enlarged_ || *enlarged_ == i);
    const bool titled = away || (enlarged_ ? *enlarged_ == i : i + 1 == plots_.size());
    set_axis_title(plots_[i], QwtPlot::xBottom, titled ? "time (s)" : QString(), text_scale_);
    // At large text the plots share the time numbers under the lowest one: the room of the
    // others' goes to their curves. Their axes stay, bare, so that align_axes() can give them
    // the lowest one's ends: a time is then at the same x on every plot.
    const bool numbered = titled || text_scale_ <= 1.0;
    QwtScaleWidget* axis = plots_[i]->axisWidget(QwtPlot::xBottom);
    for (const auto part : {QwtAbstractScaleDraw::Labels, QwtAbstractScaleDraw::Ticks,
                            QwtAbstractScaleDraw::Backbone})
      axis->scaleDraw()->enableComponent(part, numbered);
    axis->setMargin(numbered ? 4 : 0);  // 4 and 2: Qwt's own
    axis->setSpacing(numbered ? 2 : 0);
  }
}

QWidget* PlotPanel::popped_out(int index) const {
  const std::size_t slot = index == kXYPlot ? plots_.size() : static_cast<std::size_t>(index);
  return slot < pop_outs_.size() ? pop_outs_[slot].data() : nullptr;
}

QWidget* PlotPanel::pop_out(int index) {
  if (QWidget* open = popped_out(index)) {
    open->raise();
    open->activateWindow();
    return open;
  }
  pop_outs_.resize(plots_.size() + 1);
  const bool xy = index == kXYPlot;
  QWidget* content = xy ? static_cast<QWidget*>(xy_) : plot(index);
  const QString name =
      xy ? QString("hysteresis (X–Y)") : time_plot_specs().at(static_cast<std::size_t>(index)).name;
  auto* window = new PopOutWindow(content, "SMArm Workbench: " + name);
  const std::size_t slot = xy ? plots_.size() : static_cast<std::size_t>(index);
  pop_outs_[slot] = window;
  // A widget says it is destroyed before its QPointers clear: the slot is cleared here.
  connect(window, &QObject::destroyed, this, [this, slot] {
    if (slot < pop_outs_.size()) pop_outs_[slot] = nullptr;
    arrange_time_plots();
  });
  arrange_time_plots();
  window->show();
  return window;
}

void PlotPanel::close_pop_outs() {
  for (QPointer<QWidget>& w : pop_outs_) delete w.data();  // puts the plot back
  pop_outs_.clear();
}

bool PlotPanel::eventFilter(QObject* watched, QEvent* e) {
  if (e->type() == QEvent::Resize) {
    for (std::size_t i = 0; i < plots_.size(); ++i)
      if (watched == plots_[i]->axisWidget(QwtPlot::yLeft)) fit_axis_title(i);
    const bool canvas = (xy_ && watched == xy_->plot()->canvas()) ||
                        std::any_of(plots_.begin(), plots_.end(),
                                    [watched](const QwtPlot* p) { return watched == p->canvas(); });
    if (canvas && !refit_pending_) {
      // A plot's numbers and its limit lines' room follow its canvas's size: once the layout
      // has settled (a replot inside it would lay it out again).
      refit_pending_ = true;
      QTimer::singleShot(0, this, [this] {
        refit_pending_ = false;
        apply_y_ranges(last_T_top_);
        fit_tick_counts(xy_->plot());
        xy_->fit_y_step();
        xy_->fit_titles(text_scale_);
        grazing_marks_->set_text_scale(text_scale_);
        for (QwtPlot* p : every_plot()) p->replot();
      });
    }
    return false;
  }
  if (e->type() == QEvent::MouseButtonDblClick &&
      static_cast<QMouseEvent*>(e)->button() == Qt::LeftButton) {
    for (std::size_t i = 0; i < plots_.size(); ++i) {
      if (watched != plots_[i]->canvas() || popped_out(static_cast<int>(i))) continue;
      set_enlarged(enlarged_ == i ? std::nullopt : std::optional<std::size_t>(i));
      return true;
    }
  }
  return QWidget::eventFilter(watched, e);
}

void PlotPanel::fit_axis_title(std::size_t i) {
  // The long title ("temperature (°C)") where it fits along the axis, else the short one
  // ("T (°C)"): Qwt leaves out a title longer than its axis, and a small window or large
  // text must never lose what a plot shows.
  const PlotSpec& spec = time_plot_specs().at(i);
  QwtPlot* plot = plots_[i];
  const int length = plot->axisWidget(QwtPlot::yLeft)->height();
  if (length <= 0) return;  // not laid out yet
  QFont font = plot->axisTitle(QwtPlot::yLeft).font();
  font.setPointSizeF(kTitlePt * text_scale_);
  const QString short_title = spec.cursor_unit.isEmpty()
                                  ? spec.cursor_name
                                  : QString("%1 (%2)").arg(spec.cursor_name, spec.cursor_unit);
  const bool fits = QFontMetrics(font).horizontalAdvance(spec.y_title) + 8 <= length;
  const QString& wanted = fits ? spec.y_title : short_title;
  if (plot->axisTitle(QwtPlot::yLeft).text() != wanted) {
    set_axis_title(plot, QwtPlot::yLeft, wanted, text_scale_);
  }
}

QString PlotPanel::values_at(std::size_t plot, double t_s) const {
  const auto& s = history_->samples();
  if (s.empty() || t_s < s.front().t_s || t_s > s.back().t_s) return {};
  std::size_t i = std::min(s.size() - 1, history_->lower_index(t_s));
  if (i > 0 && t_s - s[i - 1].t_s < s[i].t_s - t_s) --i;  // the nearer sample
  const PlotSpec& spec = time_plot_specs().at(plot);
  QStringList parts;
  for (const CurveSpec& c : spec.curves) {
    const double v = s[i].*curve_member(c);
    if (!std::isfinite(v)) continue;
    const QString name = c.legend.section(' ', 0, 0);  // "θ_d (reference)" → "θ_d"
    parts << QString("%1 = %2%3%4")
                 .arg(name)
                 .arg(v, 0, 'f', 2)
                 .arg(spec.cursor_unit == "°" || spec.cursor_unit.isEmpty() ? "" : " ")
                 .arg(spec.cursor_unit);
  }
  return parts.join(",  ");
}

void PlotPanel::inspect(QwtPlot* source) {
  // One time axis: a zoom or pan in one plot sets the time range of all of them, and stops
  // the scrolling so the range stays put.
  const QwtInterval x = source->axisInterval(QwtPlot::xBottom);
  for (QwtPlot* q : plots_) {
    if (q != source) q->setAxisScale(QwtPlot::xBottom, x.minValue(), x.maxValue());
  }
  set_scrolling_paused(true);
  refresh();
}

std::pair<double, double> PlotPanel::visible_range() const {
  const QwtInterval x = plots_.front()->axisInterval(QwtPlot::xBottom);
  return {x.minValue(), x.maxValue()};
}

void PlotPanel::set_scenario(const Scenario& scenario) {
  scenario_ = scenario;
  const ActuatorSettings& g = scenario.actuator;
  for (Decorations& d : decorations_) {
    if (d.v_min_line) d.v_min_line->setYValue(g.v_min_V);
    if (d.v_max_line) d.v_max_line->setYValue(g.v_max_V);
  }
  // No reference (open loop without one): no θ_d curve, nor its legend entry.
  for (const TimeCurve& c : curves_) {
    if (!c.spec->needs_reference) continue;
    c.curve->setItemAttribute(QwtPlotItem::Legend, scenario.reference.has_value());
    c.curve->setVisible(scenario.reference.has_value());
    plots_[c.plot]->updateLegend();
  }
  set_safety_limits(safety_);
}

void PlotPanel::set_safety_limits(const SafetyLimits& limits) {
  safety_ = limits;
  for (Decorations& d : decorations_) {
    if (!d.T_limit_line) continue;
    d.T_limit_line->setYValue(limits.max_temperature_C);
    QwtText label = d.T_limit_line->label();
    label.setText(QString("safe limit %1 °C").arg(limits.max_temperature_C));
    d.T_limit_line->setLabel(label);
  }
  refresh();
}

void PlotPanel::set_window_s(double seconds) {
  window_s_ = std::max(1.0, seconds);
  refresh();
}

void PlotPanel::set_whole_run(bool whole) {
  whole_run_ = whole;
  refresh();
}

void PlotPanel::set_scrolling_paused(bool paused) {
  if (paused == paused_) return;
  paused_ = paused;
  if (!paused) {
    for (auto* z : zoomers_) z->setZoomBase(false);
  }
  emit scrolling_paused_changed(paused);
  refresh();
}

void PlotPanel::set_xy_mode(XYMode mode) {
  xy_->set_mode(mode);
  for (auto& c : compared_) c->set_xy_mode(mode);
  refresh();
}

void PlotPanel::set_xy_whole_run(bool whole) {
  xy_->set_whole_run(whole);
  refresh();
}

bool PlotPanel::xy_whole_run() const { return xy_->whole_run(); }

void PlotPanel::set_cursor(std::optional<double> t_s) {
  cursor_ = t_s;
  refresh();
}

void PlotPanel::set_figure_resolution(bool on) {
  figure_resolution_ = on;
  refresh();
}

std::size_t PlotPanel::plotted_points() const { return curves_.front().series->size(); }

void PlotPanel::set_text_scale(double scale) {
  const double ratio = std::clamp(scale, 1.0, 2.5) / text_scale_;
  text_scale_ = std::clamp(scale, 1.0, 2.5);
  // Lines grow with the text, so that a curve reads from the back of a hall: every curve and
  // marker line drawn so far (later ones are drawn at the scale).
  for (QwtPlot* plot : every_plot()) scale_plot_lines(plot, ratio);
  for (QwtPlot* plot : every_plot()) scale_plot_text(plot, text_scale_);
  caption_->set_text_scale(text_scale_);
  xy_->fit_titles(text_scale_);
  for (std::size_t i = 0; i < plots_.size(); ++i) fit_axis_title(i);
  arrange_time_plots();
  align_axes(plots_);
  refresh();
}

void PlotPanel::set_markers(const std::vector<ChangeMarker>& markers) {
  if (markers == markers_) return;
  for (QwtPlotMarker* m : marker_lines_) {
    m->detach();
    delete m;
  }
  marker_lines_.clear();
  markers_ = markers;
  for (std::size_t p = 0; p < plots_.size(); ++p) {
    for (const ChangeMarker& c : markers_) {
      // The label once, on the angle plot, reading upwards beside the line.
      auto* m = new ChangeLine(c.t_s, 1.2 * text_scale_,
                               p == 0 ? QString::fromStdString(c.label) : QString(),
                               kNotePt * text_scale_);
      m->attach(plots_[p]);
      marker_lines_.push_back(m);
    }
  }
  refresh();
}

void PlotPanel::set_grazings(std::vector<double> times_s) {
  if (times_s == grazings()) return;
  grazing_marks_->set_times(std::move(times_s));
  refresh();
}

const std::vector<double>& PlotPanel::grazings() const { return grazing_marks_->times(); }

void PlotPanel::add_overlay(std::shared_ptr<const RunHistory> run, const QString& label) {
  if (overlays_.size() == kMaxOverlays) overlays_.erase(overlays_.begin());
  overlays_.push_back(std::make_unique<RunOverlay>(std::move(run), label, pinned_style(), plots_,
                                                   xy_, text_scale_));
  refresh();
}

void PlotPanel::clear_overlays() {
  overlays_.clear();
  refresh();
}

void PlotPanel::set_compared(const QString& primary_label, const QColor& primary_colour,
                             std::vector<ComparedTrace> others) {
  compared_.clear();
  const bool comparing = !others.empty();
  restyle_own_run(primary_label, comparing ? std::optional(primary_colour) : std::nullopt);
  for (auto& trace : others) {
    OverlayStyle style = compared_style(trace.colour);
    style.on_xy = trace.on_xy;
    compared_.push_back(std::make_unique<RunOverlay>(std::move(trace.run), trace.label, style,
                                                     plots_, xy_, text_scale_));
  }
  refresh();
}

// Compare mode (`primary` set): the panel's own run in the primary colour, named by its
// label in the angle plot's legend, which names the runs for every plot; its other curves
// hidden but θ_d. Without: as the specs have it.
void PlotPanel::restyle_own_run(const QString& primary_label,
                                const std::optional<QColor>& primary) {
  const bool comparing = primary.has_value();
  const auto& specs = time_plot_specs();
  for (const TimeCurve& c : curves_) {
    const bool first = c.spec == &specs[c.plot].curves.front();
    if (first) {
      c.curve->setPen(QPen(primary.value_or(c.spec->colour), (comparing ? 2.0 : 1.6) * text_scale_,
                           c.spec->style));
      c.curve->setTitle(comparing && c.plot == 0 ? c.spec->legend + ", " + primary_label
                                                 : c.spec->legend);
      if (c.plot > 0) {
        c.curve->detach();
        c.curve->setItemAttribute(QwtPlotItem::Legend, !comparing);
        c.curve->attach(plots_[c.plot]);
      }
    } else if (!c.spec->needs_reference) {
      c.curve->detach();
      c.curve->setVisible(!comparing);
      c.curve->setItemAttribute(QwtPlotItem::Legend, !comparing);
      c.curve->attach(plots_[c.plot]);
    }
  }
  xy_->set_colour(primary, text_scale_);
}

void PlotPanel::refresh() {
  const auto [t0, t1] = time_window();
  if (!paused_) {
    for (QwtPlot* p : plots_) p->setAxisScale(QwtPlot::xBottom, t0, t1);
  }
  const std::size_t i0 = history_->lower_index(t0);
  const std::size_t i1 = std::min(history_->size(), history_->lower_index(t1) + 1);
  decimate(i0, i1, t0, t1);
  const double T_top = temperature_top();
  apply_y_ranges(T_top);
  mark_transformation();
  update_zones(i0, i1);
  update_cursor_lines();
  update_xy(T_top);
  for (QwtPlot* plot : every_plot()) plot->replot();
  // The numbers of the new scales may want wider (or allow narrower) axes.
  if (align_axes(plots_)) {
    for (QwtPlot* plot : plots_) {
      plot->updateLayout();
      plot->replot();
    }
  }
}

// The time range to show, s: where a zoom or pan left it while paused; else the window
// ending at the cursor or the live end (or the whole run).
std::pair<double, double> PlotPanel::time_window() const {
  const auto& s = history_->samples();
  if (paused_) return visible_range();
  if (s.empty()) return {0.0, window_s_};
  const double t_end = cursor_ ? *cursor_ : s.back().t_s;
  if (whole_run_) return {s.front().t_s, std::max(t_end, s.front().t_s + 1.0)};
  const double t1 = std::max(t_end, window_s_);
  return {t1 - window_s_, t1};
}

// On screen, about a bucket a pixel column of the plot's canvas (four points at most each).
HistorySeries::Budget PlotPanel::budget(const QwtPlot* plot) const {
  if (figure_resolution_ || !plot) return {kWholeUpTo, kFigureBuckets};
  const QWidget* canvas = plot->canvas();
  const double px = canvas->width() * canvas->devicePixelRatioF();
  return {kWholeUpTo, static_cast<std::size_t>(std::max(256.0, px))};
}

// Every curve to the samples it shows: samples [i0, i1) of the history on the time plots,
// the same time range of every other run, and the X–Y plot's span.
void PlotPanel::decimate(std::size_t i0, std::size_t i1, double t0_s, double t1_s) {
  for (const TimeCurve& c : curves_) c.series->set_range(i0, i1, budget(plots_[c.plot]));
  const bool xy_whole = xy_->whole_run();
  const HistorySeries::Budget xy_budget = budget(xy_->plot());
  xy_->set_range(xy_whole ? 0 : i0, xy_whole ? history_->size() : i1, xy_budget);
  const BudgetOf budget_of = [this](const QwtPlot* p) { return budget(p); };
  for (auto& o : overlays_) o->set_range(t0_s, t1_s, xy_whole, budget_of);
  for (auto& c : compared_) c->set_range(t0_s, t1_s, xy_whole, budget_of);
}

// The temperature axis's top, °C: room for the start-up overshoot of every run it draws (its
// own, pinned and compared ones), but a steady scale otherwise (in steps of 50 °C, at least 200
// and the safe limit's).
double PlotPanel::temperature_top() const {
  double T_top = std::max(200.0, std::ceil((safety_.max_temperature_C + 30.0) / 50.0) * 50.0);
  auto fit = [&T_top](double max_C) {
    T_top = std::max(T_top, std::ceil(max_C * 1.05 / 50.0) * 50.0);
  };
  const auto& specs = time_plot_specs();
  for (const TimeCurve& c : curves_) {
    if (specs[c.plot].y_range == YRange::temperature) fit(c.series->max_y());
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].y_range != YRange::temperature) continue;
    for (const auto& o : overlays_) fit(o->max_y(i));
    for (const auto& c : compared_) fit(c->max_y(i));
  }
  return T_top;
}

void PlotPanel::apply_y_ranges(double T_top) {
  last_T_top_ = T_top;
  const auto& specs = time_plot_specs();
  const ActuatorSettings& g = scenario_.actuator;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    QwtPlot* plot = plots_[i];
    const QFontMetrics y_font(plot->axisFont(QwtPlot::yLeft));
    const double height_px = plot->canvas()->height();
    const double y_room = tick_room(y_font.height(), y_font.height());
    fit_tick_counts(plot);
    auto fixed = [&](double lo, double hi) {
      plot->setAxisScale(QwtPlot::yLeft, lo, hi,
                         fitted_step(hi - lo, specs[i].y_step, height_px, y_room));
    };
    switch (specs[i].y_range) {
      case YRange::fixed:
        fixed(specs[i].y_min, specs[i].y_max);
        break;
      case YRange::stops:
        fixed(scenario_.plant.theta_min_rad * kDeg - 5.0,
              scenario_.plant.theta_max_rad * kDeg + 5.0);
        break;
      case YRange::voltage_limits:
        fit_voltage_axis(plot, decorations_[i].v_min_line, decorations_[i].v_max_line, g, height_px,
                         y_room);
        break;
      case YRange::temperature:
        plot->setAxisScale(QwtPlot::yLeft, 0.0, T_top);
        break;
    }
  }
}

// The transformation temperatures at the present stress: the temperature plot's bands,
// the caption under the plots, and the lines on ξ–T.
void PlotPanel::mark_transformation() {
  const auto& s = history_->samples();
  const double sigma = s.empty() ? 0.0 : std::max(0.0, s.back().stress_MPa) * 1e6;
  const TransformationTemperatures at = transformation_temperatures(scenario_.plant, sigma);
  for (Decorations& d : decorations_) {
    if (!d.austenite_band) continue;
    d.austenite_band->setInterval(at.A_s_C, at.A_f_C);
    d.martensite_band->setInterval(at.M_f_C, at.M_s_C);
  }
  // While comparing there are no time zones (update_zones): one run's would read as all's.
  caption_->describe(at, sigma * 1e-6, safety_, !compared_.empty());
  xy_->mark_transformation(at);
}

// Time spans with the command saturated, the wire too hot or too stressed; none while
// comparing (one run's zones would be read as every run's).
void PlotPanel::update_zones(std::size_t i0, std::size_t i1) {
  zones_->update(history_->samples(), i0, compared_.empty() ? i1 : i0, scenario_.actuator, safety_);
}

void PlotPanel::update_cursor_lines() {
  for (auto* m : cursor_lines_) {
    m->setVisible(cursor_.has_value());
    if (cursor_) m->setXValue(*cursor_);
  }
}

// The X–Y axes fit every run drawn there; the red dot at the cursor or the live end.
void PlotPanel::update_xy(double T_top) {
  std::vector<QRectF> others;
  for (const auto& c : compared_) others.push_back(c->xy_bounds());
  const ActuatorSettings& g = scenario_.actuator;
  xy_->fit_axes(others, {g.v_min_V, g.v_max_V}, T_top);
  fit_tick_counts(xy_->plot());
  const auto& s = history_->samples();
  if (s.empty()) {
    xy_->mark_present(nullptr);
    return;
  }
  std::size_t at = s.size() - 1;
  if (cursor_) at = std::min(s.size() - 1, history_->lower_index(*cursor_));
  xy_->mark_present(&s[at]);
}

}  // namespace smarm::ui
