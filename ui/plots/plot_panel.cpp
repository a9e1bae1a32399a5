#include "ui/plots/plot_panel.hpp"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoneitem.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_series_data.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMouseEvent>
#include <QPaintEngine>
#include <QPainter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <numbers>
#include <optional>

#include "core/base/units.hpp"
#include "core/model/transformation_temperatures.hpp"
#include "ui/plots/history_series.hpp"
#include "ui/plots/pop_out_window.hpp"

namespace smarm::ui {

// Arrowheads along an X–Y curve, in the direction it was travelled: at even distances
// along its path on screen (so they look the same whatever the axes' scales), at most
// kMax of them, each pointing along the last 6 px of the path before it.
class DirectionArrows : public QwtPlotItem {
 public:
  static constexpr int kMax = 16;
  static constexpr double kSpacingPx = 150.0;

  explicit DirectionArrows(const QwtPlotCurve* curve) : curve_(curve) {
    setZ(curve->z() + 1);
    setItemAttribute(QwtPlotItem::Legend, false);
    setRenderHint(QwtPlotItem::RenderAntialiased, true);
  }
  int rtti() const override { return QwtPlotItem::Rtti_PlotUserItem + 1; }

  std::vector<PlotPanel::Arrow> arrows(const QwtScaleMap& xm, const QwtScaleMap& ym) const {
    const auto* data = dynamic_cast<const HistorySeries*>(curve_->data());
    std::vector<PlotPanel::Arrow> out;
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
      out.push_back(
          {data->sample(i), QPointF((p.x() - q.x()) / d, (p.y() - q.y()) / d), data->t(i)});
      next = walked + spacing;
    }
    return out;
  }

  void draw(QPainter* painter, const QwtScaleMap& xm, const QwtScaleMap& ym,
            const QRectF&) const override {
    QPen pen = curve_->pen();
    pen.setColor(pen.color().darker(140));
    pen.setWidthF(pen.widthF() * 1.3);
    pen.setCapStyle(Qt::RoundCap);
    painter->setPen(pen);
    const double len = 5.0 + 4.0 * pen.widthF();
    for (const PlotPanel::Arrow& a : arrows(xm, ym)) {
      const QPointF tip(xm.transform(a.at.x()), ym.transform(a.at.y()));
      for (double side : {1.0, -1.0}) {
        const double ang = side * 0.45;
        const double bx = -(a.direction.x() * std::cos(ang) - a.direction.y() * std::sin(ang));
        const double by = -(a.direction.x() * std::sin(ang) + a.direction.y() * std::cos(ang));
        painter->drawLine(tip, tip + QPointF(bx, by) * len);
      }
    }
  }

 private:
  const QwtPlotCurve* curve_;
};

namespace {

constexpr double kDeg = units::kDegPerRad;
// A range of at most this many samples is drawn whole.
constexpr std::size_t kWholeUpTo = 4000;
// A figure's curves keep this many buckets whatever its size (a reader zooms into a PDF).
constexpr std::size_t kFigureBuckets = 1000;

// On screen, about a bucket a pixel column of the plot's canvas (four points at most each).
HistorySeries::Budget budget_of(const QwtPlot* plot, bool figure) {
  if (figure || !plot) return {kWholeUpTo, kFigureBuckets};
  const QWidget* canvas = plot->canvas();
  const double px = canvas->width() * canvas->devicePixelRatioF();
  return {kWholeUpTo, static_cast<std::size_t>(std::max(256.0, px))};
}

// Reads values under the cursor with their units; zooms with a rubber band.
class Zoomer : public QwtPlotZoomer {
 public:
  /// `values_at(t)`, if given, reads the plot's curves at the cursor's time ("θ = 30.1°,
  /// θ_d = 30.0°") instead of the pointer's height.
  Zoomer(QWidget* canvas, QString x_name, QString x_unit, QString y_name, QString y_unit,
         std::function<QString(double)> values_at = {})
      : QwtPlotZoomer(canvas),
        x_name_(std::move(x_name)),
        x_unit_(std::move(x_unit)),
        y_name_(std::move(y_name)),
        y_unit_(std::move(y_unit)),
        values_at_(std::move(values_at)) {
    setTrackerMode(QwtPicker::AlwaysOn);
    setRubberBandPen(QPen(QColor(40, 40, 40), 1, Qt::DashLine));
    setTrackerPen(QPen(QColor(20, 20, 20)));
  }

 protected:
  QwtText trackerTextF(const QPointF& p) const override {
    if (values_at_) {
      const QString values = values_at_(p.x());
      if (!values.isEmpty()) {
        QwtText t(
            QString("%1 = %2 %3:  %4").arg(x_name_).arg(p.x(), 0, 'f', 2).arg(x_unit_, values));
        t.setBackgroundBrush(QColor(255, 255, 255, 210));
        return t;
      }
    }
    QwtText t(QString("%1 = %2 %3,  %4 = %5 %6")
                  .arg(x_name_)
                  .arg(p.x(), 0, 'f', 2)
                  .arg(x_unit_)
                  .arg(y_name_)
                  .arg(p.y(), 0, 'f', 2)
                  .arg(y_unit_));
    t.setBackgroundBrush(QColor(255, 255, 255, 210));
    return t;
  }

 private:
  QString x_name_, x_unit_, y_name_, y_unit_;
  std::function<QString(double)> values_at_;
};

class Magnifier : public QwtPlotMagnifier {
 public:
  Magnifier(QWidget* canvas, std::function<void()> on_zoom)
      : QwtPlotMagnifier(canvas), on_zoom_(std::move(on_zoom)) {}

 protected:
  void rescale(double factor) override {
    QwtPlotMagnifier::rescale(factor);
    on_zoom_();
  }

 private:
  std::function<void()> on_zoom_;
};

void set_axis_title(QwtPlot* plot, int axis, const QString& text, double scale = 1.0) {
  QwtText title(text);
  QFont tf = plot->axisFont(axis);
  tf.setPointSizeF(9.0 * scale);
  tf.setBold(false);
  title.setFont(tf);
  plot->setAxisTitle(axis, title);
}

// Tick labels in fixed notation with the decimals the ticks need, whatever their size: Qwt's
// default writes 999,990 and then 1e+06 on one axis.
class FixedScaleDraw : public QwtScaleDraw {
 public:
  QwtText label(double v) const override {
    const QList<double> ticks = scaleDiv().ticks(QwtScaleDiv::MajorTick);
    const double step = ticks.size() > 1 ? std::abs(ticks[1] - ticks[0]) : 1.0;
    int decimals = 0;
    while (decimals < 6) {
      const double scale = std::pow(10.0, decimals);
      const bool exact = std::all_of(ticks.begin(), ticks.end(), [&](double t) {
        return std::abs(std::round(t * scale) / scale - t) <= 1e-6 * step;
      });
      if (exact) break;
      ++decimals;
    }
    if (std::abs(v) < 1e-9 * step) v = 0.0;  // no "-0"
    return QLocale().toString(v, 'f', decimals);
  }
};

QwtPlot* make_plot(const QString& y_title, QWidget* parent) {
  auto* plot = new QwtPlot(parent);
  plot->setCanvasBackground(Qt::white);
  plot->setAxisTitle(QwtPlot::yLeft, y_title);
  QFont f = plot->axisFont(QwtPlot::yLeft);
  f.setPointSizeF(8.5);
  plot->setAxisFont(QwtPlot::yLeft, f);
  plot->setAxisFont(QwtPlot::xBottom, f);
  plot->setAxisScaleDraw(QwtPlot::xBottom, new FixedScaleDraw);
  plot->setAxisScaleDraw(QwtPlot::yLeft, new FixedScaleDraw);
  set_axis_title(plot, QwtPlot::yLeft, y_title);
  auto* grid = new QwtPlotGrid;
  grid->setMajorPen(QPen(QColor(225, 225, 225), 0));
  grid->attach(plot);
  if (auto* canvas = qobject_cast<QwtPlotCanvas*>(plot->canvas())) {
    canvas->setFrameStyle(static_cast<int>(QFrame::Box) | static_cast<int>(QFrame::Plain));
    canvas->setLineWidth(1);
  }
  plot->setMinimumHeight(110);
  return plot;
}

// A curve that, on a raster device, draws its polyline as separate segments: Qt rasterises
// each segment of a solid, square-capped wide pen directly, where a polyline of thousands of
// points goes through the general stroker and a polygon fill, about ten times slower
// (docs/performance.md, "The plots"). Joins at 1.6 px are not visible. Vector devices (SVG,
// PDF) and dashed pens keep the polyline: one path, and dashes that run on across points.
class SegmentCurve : public QwtPlotCurve {
 public:
  using QwtPlotCurve::QwtPlotCurve;

 protected:
  void drawLines(QPainter* painter, const QwtScaleMap& xm, const QwtScaleMap& ym,
                 const QRectF& canvas, int from, int to) const override {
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

 private:
  /// The part of l inside r (Liang–Barsky), if any.
  static std::optional<QLineF> clipped(const QLineF& l, const QRectF& r) {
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

  mutable std::vector<QLineF> segments_;  ///< Reused from paint to paint.
};

QwtPlotCurve* make_curve(const QString& title, QColor color, Qt::PenStyle style, QwtPlot* plot,
                         double width = 1.6) {
  auto* c = new SegmentCurve(title);
  c->setPen(QPen(color, width, style));
  c->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  c->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
  c->attach(plot);
  return c;
}

QwtPlotMarker* make_hline(QwtPlot* plot, QColor color, const QString& label) {
  auto* m = new QwtPlotMarker;
  m->setLineStyle(QwtPlotMarker::HLine);
  m->setLinePen(QPen(color, 1.2, Qt::DashLine));
  QwtText t(label);
  t.setColor(color);
  QFont f = t.font();
  f.setPointSizeF(8.0);
  t.setFont(f);
  m->setLabel(t);
  m->setLabelAlignment(Qt::AlignLeft | Qt::AlignTop);
  m->attach(plot);
  return m;
}

QwtPlotZoneItem* make_band(QwtPlot* plot, QColor color, Qt::Orientation orientation) {
  auto* z = new QwtPlotZoneItem;
  z->setOrientation(orientation);
  z->setBrush(color);
  z->setPen(QPen(Qt::NoPen));
  z->setZ(-1);
  z->attach(plot);
  return z;
}

void add_legend(QwtPlot* plot) {
  auto* legend = new QwtPlotLegendItem;
  legend->setAlignment(Qt::AlignTop | Qt::AlignRight);
  legend->setBackgroundBrush(QColor(255, 255, 255, 200));
  legend->setBorderPen(QPen(QColor(200, 200, 200)));
  legend->setBorderRadius(3);
  legend->setMargin(2);
  legend->setSpacing(2);
  legend->setItemMargin(0);
  QFont f = legend->font();
  f.setPointSizeF(8.0);
  legend->setFont(f);
  legend->setMaxColumns(4);
  legend->attach(plot);
}

// Sets n zones of the pool to the time intervals where pred holds, hiding the rest.
template <typename Pred>
void mark_intervals(std::vector<QwtPlotZoneItem*>& pool, QwtPlot* plot, QColor color,
                    const std::vector<Sample>& s, std::size_t i0, std::size_t i1, Pred pred) {
  std::size_t used = 0;
  std::size_t i = i0;
  while (i < i1) {
    while (i < i1 && !pred(s[i])) ++i;
    if (i >= i1) break;
    const std::size_t start = i;
    while (i < i1 && pred(s[i])) ++i;
    if (used == pool.size()) pool.push_back(make_band(plot, color, Qt::Vertical));
    pool[used]->setInterval(s[start].t_s, s[std::min(i, i1 - 1)].t_s);
    pool[used]->setVisible(true);
    ++used;
  }
  for (std::size_t k = used; k < pool.size(); ++k) pool[k]->setVisible(false);
}

}  // namespace

PlotPanel::PlotPanel(const RunHistory* history, QWidget* parent)
    : QWidget(parent), history_(history) {
  build_time_plots();
  build_xy_plot();
  set_scenario(scenario_);
}

PlotPanel::~PlotPanel() { close_pop_outs(); }

std::vector<PlotPanel::Arrow> PlotPanel::xy_arrows() const {
  return xy_arrows_->arrows(xy_plot_->canvasMap(QwtPlot::xBottom),
                            xy_plot_->canvasMap(QwtPlot::yLeft));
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
  QWidget* content = xy ? xy_box_ : plot(index);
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

void PlotPanel::build_time_plots() {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  const auto& specs = time_plot_specs();
  decorations_.resize(specs.size());
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const PlotSpec& spec = specs[i];
    QwtPlot* plot = make_plot(spec.y_title, this);
    plots_.push_back(plot);
    Decorations& d = decorations_[i];
    // Bands first, so the curves are drawn over them.
    if (spec.has(Decoration::transformation_bands)) {
      d.austenite_band = make_band(plot, QColor(255, 140, 40, 90), Qt::Horizontal);
      d.martensite_band = make_band(plot, QColor(60, 120, 255, 80), Qt::Horizontal);
      d.austenite_band->setTitle("A_s…A_f");
      d.martensite_band->setTitle("M_f…M_s");
    }
    for (const CurveSpec& c : spec.curves) {
      auto* curve = make_curve(c.legend, c.colour, c.style, plot);
      auto* series = new HistorySeries(history_, &Sample::t_s, curve_member(c));
      curve->setData(series);
      curves_.push_back({i, &c, curve, series});
    }
    if (spec.has(Decoration::voltage_limit_lines)) {
      d.v_min_line = make_hline(plot, QColor(110, 110, 110), "V_min");
      d.v_max_line = make_hline(plot, QColor(110, 110, 110), "V_max");
      d.v_min_line->setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
    }
    if (spec.has(Decoration::safe_temperature_line)) {
      d.T_limit_line = make_hline(plot, QColor(200, 0, 0), "safe limit");
    }
    auto* m = new QwtPlotMarker;
    m->setLineStyle(QwtPlotMarker::VLine);
    m->setLinePen(QPen(QColor(0, 0, 0, 170), 1.5, Qt::SolidLine));
    m->setZ(50);
    m->setVisible(false);
    m->attach(plot);
    cursor_lines_.push_back(m);
    if (spec.y_range == YRange::fixed) {
      plot->setAxisScale(QwtPlot::yLeft, spec.y_min, spec.y_max, spec.y_step);
    }
    add_legend(plot);
    auto* zoomer = new Zoomer(plot->canvas(), "t", "s", spec.cursor_name, spec.cursor_unit,
                              [this, i](double t) { return values_at(i, t); });
    zoomers_.push_back(zoomer);
    connect(zoomer, &QwtPlotZoomer::zoomed, this, [this, plot](const QRectF&) { inspect(plot); });
    auto* panner = new QwtPlotPanner(plot->canvas());
    panner->setMouseButton(Qt::MiddleButton);
    connect(panner, &QwtPlotPanner::panned, this, [this, plot](int, int) { inspect(plot); });
    // The wheel zooms the time axis of every plot together, as a box zoom does.
    new Magnifier(plot->canvas(), [this, plot] { inspect(plot); });
    layout->addWidget(plot, spec.stretch);
    plot->canvas()->installEventFilter(this);                    // a double-click enlarges it
    plot->axisWidget(QwtPlot::yLeft)->installEventFilter(this);  // its title fits its length
  }
  set_axis_title(plots_.back(), QwtPlot::xBottom, "time (s)");
  band_label_ = new QLabel(this);
  band_label_->setStyleSheet("color: #555; font-size: 8pt;");
  layout->addWidget(band_label_);
  align_axes();
}

QwtPlot* PlotPanel::plot(int index) const {
  return index == kXYPlot ? xy_plot_ : plots_.at(static_cast<std::size_t>(index));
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

void PlotPanel::build_xy_plot() {
  xy_box_ = new QWidget;
  auto* v = new QVBoxLayout(xy_box_);
  v->setContentsMargins(0, 0, 0, 0);
  v->setSpacing(2);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel("Hysteresis:"));
  xy_choice_ = new QComboBox;
  xy_choice_->addItem("θ against V");
  xy_choice_->addItem("ξ against T");
  xy_choice_->setToolTip("What the X–Y plot shows");
  row->addWidget(xy_choice_, 1);
  xy_span_ = new QComboBox;
  xy_span_->addItem("whole run");
  xy_span_->addItem("visible time");
  xy_span_->setToolTip(
      "Over the whole run (every cycle of the loop) or over the time plots' visible range");
  row->addWidget(xy_span_);
  connect(xy_span_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { set_xy_whole_run(i == 0); });
  v->addLayout(row);
  xy_plot_ = make_plot("angle θ (deg)", xy_box_);
  xy_plot_->setMinimumHeight(160);
  v->addWidget(xy_plot_, 1);
  xy_curve_ = make_curve("", QColor(20, 90, 200), Qt::SolidLine, xy_plot_, 1.3);
  xy_series_ = new HistorySeries(history_, &Sample::voltage_V, &Sample::theta_deg);
  xy_curve_->setData(xy_series_);
  xy_arrows_ = new DirectionArrows(xy_curve_);
  xy_arrows_->attach(xy_plot_);
  xy_now_ = new QwtPlotMarker;
  xy_now_->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(230, 40, 40)),
                                   QPen(Qt::black, 1), QSize(9, 9)));
  xy_now_->attach(xy_plot_);
  // The transformation temperatures on ξ–T, shifted by the present stress.
  const char* names[] = {"A_s", "A_f", "M_s", "M_f"};
  for (std::size_t i = 0; i < 4; ++i) {
    auto* m = new QwtPlotMarker;
    m->setLineStyle(QwtPlotMarker::VLine);
    const QColor c = i < 2 ? QColor(220, 110, 0) : QColor(40, 100, 210);
    m->setLinePen(QPen(c, 1.0, Qt::DotLine));
    QwtText label(names[i]);
    label.setColor(c);
    m->setLabel(label);
    m->setLabelAlignment((i % 2 == 0 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignTop);
    m->setVisible(false);
    m->attach(xy_plot_);
    xy_transition_lines_[i] = m;
  }
  new Zoomer(xy_plot_->canvas(), "x", "", "y", "");
  connect(xy_choice_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    set_xy_mode(i == 0 ? XYMode::theta_vs_voltage : XYMode::xi_vs_temperature);
  });
  set_xy_mode(XYMode::theta_vs_voltage);
}

void PlotPanel::set_xy_mode(XYMode mode) {
  xy_mode_ = mode;
  xy_choice_->blockSignals(true);
  xy_choice_->setCurrentIndex(mode == XYMode::theta_vs_voltage ? 0 : 1);
  xy_choice_->blockSignals(false);
  QwtPlot* p = xy_plot_;
  if (mode == XYMode::theta_vs_voltage) {
    xy_series_ = new HistorySeries(history_, &Sample::voltage_V, &Sample::theta_deg);
    set_axis_title(p, QwtPlot::xBottom, "voltage V (V)");
    set_axis_title(p, QwtPlot::yLeft, "angle θ (deg)");
    p->setAxisScale(QwtPlot::yLeft, -5.0, 90.0, 15.0);
  } else {
    xy_series_ = new HistorySeries(history_, &Sample::temperature_C, &Sample::martensite);
    set_axis_title(p, QwtPlot::xBottom, "temperature T (°C)");
    set_axis_title(p, QwtPlot::yLeft, "martensite ξ (–)");
    p->setAxisScale(QwtPlot::yLeft, -0.05, 1.05, 0.25);
  }
  xy_curve_->setData(xy_series_);  // the curve owns and deletes the previous series
  for (auto& c : compared_) {
    auto* series = new HistorySeries(
        c.trace.run.get(),
        mode == XYMode::theta_vs_voltage ? &Sample::voltage_V : &Sample::temperature_C,
        mode == XYMode::theta_vs_voltage ? &Sample::theta_deg : &Sample::martensite);
    c.curves.back()->setData(series);
    c.series.back() = series;
  }
  refresh();
}

void PlotPanel::set_xy_whole_run(bool whole) {
  xy_whole_run_ = whole;
  xy_span_->blockSignals(true);
  xy_span_->setCurrentIndex(whole ? 0 : 1);
  xy_span_->blockSignals(false);
  refresh();
}

void PlotPanel::align_axes() {
  int extent = 0;
  for (QwtPlot* p : plots_) {
    QwtScaleWidget* w = p->axisWidget(QwtPlot::yLeft);
    extent = std::max(extent, static_cast<int>(w->scaleDraw()->extent(w->font())));
  }
  for (QwtPlot* p : plots_)
    p->axisWidget(QwtPlot::yLeft)->scaleDraw()->setMinimumExtent(extent + 4.0);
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

void PlotPanel::apply_y_ranges(double T_top) {
  const auto& specs = time_plot_specs();
  const ActuatorSettings& g = scenario_.actuator;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    switch (specs[i].y_range) {
      case YRange::fixed:
        break;
      case YRange::stops:
        plots_[i]->setAxisScale(QwtPlot::yLeft, scenario_.plant.theta_min_rad * kDeg - 5.0,
                                scenario_.plant.theta_max_rad * kDeg + 5.0, specs[i].y_step);
        break;
      case YRange::voltage_limits: {
        const double margin = 0.05 * (g.v_max_V - g.v_min_V);
        plots_[i]->setAxisScale(QwtPlot::yLeft, g.v_min_V - margin, g.v_max_V + margin);
        break;
      }
      case YRange::temperature:
        plots_[i]->setAxisScale(QwtPlot::yLeft, 0.0, T_top);
        break;
    }
  }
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

std::size_t PlotPanel::plotted_points() const { return curves_.front().series->size(); }

void PlotPanel::set_cursor(std::optional<double> t_s) {
  cursor_ = t_s;
  refresh();
}

std::pair<double, double> PlotPanel::visible_range() const {
  const QwtInterval x = plots_.front()->axisInterval(QwtPlot::xBottom);
  return {x.minValue(), x.maxValue()};
}

void PlotPanel::add_overlay(std::shared_ptr<const RunHistory> run, const QString& label) {
  if (overlays_.size() == kMaxOverlays) {
    for (auto* c : overlays_.front().curves) {
      c->detach();
      delete c;
    }
    overlays_.erase(overlays_.begin());
  }
  overlays_.push_back({std::move(run), label, {}, {}});
  rebuild_overlay_curves();
  refresh();
}

void PlotPanel::clear_overlays() {
  for (auto& o : overlays_) {
    for (auto* c : o.curves) {
      c->detach();
      delete c;
    }
  }
  overlays_.clear();
  refresh();
}

void PlotPanel::rebuild_overlay_curves() {
  // Each time plot's first curve, faded; the legend entry on the top plot only.
  Overlay& o = overlays_.back();
  const auto& specs = time_plot_specs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const CurveSpec& c = specs[i].curves.front();
    QColor faded = c.colour;
    faded.setAlpha(85);
    auto* curve = make_curve(i == 0 ? c.legend + ", " + o.label : QString(), faded, Qt::SolidLine,
                             plots_[i], 2.4 * text_scale_);
    curve->setItemAttribute(QwtPlotItem::Legend, i == 0);
    curve->setZ(curve->z() - 1);
    auto* series = new HistorySeries(o.run.get(), &Sample::t_s, curve_member(c));
    curve->setData(series);
    o.curves.push_back(curve);
    o.series.push_back(series);
  }
}

void PlotPanel::set_text_scale(double scale) {
  const double ratio = std::clamp(scale, 1.0, 2.5) / text_scale_;
  text_scale_ = std::clamp(scale, 1.0, 2.5);
  // Lines grow with the text, so that a curve reads from the back of a hall: every curve and
  // marker line drawn so far (later ones are drawn at the scale).
  std::vector<QwtPlot*> every = plots_;
  every.push_back(xy_plot_);
  for (QwtPlot* plot : every) {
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
  std::vector<QwtPlot*> all = plots_;
  all.push_back(xy_plot_);
  for (QwtPlot* plot : all) {
    for (int axis : {static_cast<int>(QwtPlot::yLeft), static_cast<int>(QwtPlot::xBottom)}) {
      QFont f = plot->axisFont(axis);
      f.setPointSizeF(8.5 * text_scale_);
      plot->setAxisFont(axis, f);
      QwtText title = plot->axisTitle(axis);
      QFont tf = title.font();
      tf.setPointSizeF(9.0 * text_scale_);
      title.setFont(tf);
      plot->setAxisTitle(axis, title);
    }
    for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotLegend)) {
      auto* legend = static_cast<QwtPlotLegendItem*>(item);
      QFont f = legend->font();
      f.setPointSizeF(8.0 * text_scale_);
      legend->setFont(f);
    }
  }
  QFont f = band_label_->font();
  f.setPointSizeF(8.0 * text_scale_);
  band_label_->setFont(f);
  band_label_->setStyleSheet("color: #555;");
  for (std::size_t i = 0; i < plots_.size(); ++i) fit_axis_title(i);
  align_axes();
  refresh();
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
  font.setPointSizeF(9.0 * text_scale_);
  const QString short_title = spec.cursor_unit.isEmpty()
                                  ? spec.cursor_name
                                  : QString("%1 (%2)").arg(spec.cursor_name, spec.cursor_unit);
  const bool fits = QFontMetrics(font).horizontalAdvance(spec.y_title) + 8 <= length;
  const QString& wanted = fits ? spec.y_title : short_title;
  if (plot->axisTitle(QwtPlot::yLeft).text() != wanted) {
    set_axis_title(plot, QwtPlot::yLeft, wanted, text_scale_);
  }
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
      auto* m = new QwtPlotMarker;
      m->setLineStyle(QwtPlotMarker::VLine);
      m->setLinePen(QPen(QColor(90, 60, 140, 200), 1.2 * text_scale_, Qt::DashLine));
      m->setXValue(c.t_s);
      m->setZ(40);
      if (p == 0) {  // the label once, on the angle plot, reading upwards beside the line
        QwtText text(QString::fromStdString(c.label));
        text.setColor(QColor(90, 60, 140));
        QFont f = text.font();
        f.setPointSizeF(8.0);
        text.setFont(f);
        text.setBackgroundBrush(QColor(255, 255, 255, 200));
        m->setLabel(text);
        m->setLabelOrientation(Qt::Vertical);
        m->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
      }
      m->attach(plots_[p]);
      marker_lines_.push_back(m);
    }
  }
  refresh();
}

void PlotPanel::set_compared(const QString& primary_label, const QColor& primary_colour,
                             std::vector<ComparedTrace> others) {
  for (auto& c : compared_) {
    for (auto* curve : c.curves) {
      curve->detach();
      delete curve;  // owns its series
    }
  }
  compared_.clear();
  const bool comparing = !others.empty();
  const auto& specs = time_plot_specs();
  // The panel's own run: its first curves in the primary colour, the rest but θ_d hidden.
  for (const TimeCurve& c : curves_) {
    const bool first = c.spec == &specs[c.plot].curves.front();
    if (first) {
      c.curve->setPen(QPen(comparing ? primary_colour : c.spec->colour,
                           (comparing ? 2.0 : 1.6) * text_scale_, c.spec->style));
      c.curve->setTitle(comparing && c.plot == 0 ? c.spec->legend + ", " + primary_label
                                                 : c.spec->legend);
      if (c.plot > 0) {  // the angle plot's legend names the runs for every plot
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
  xy_curve_->setPen(QPen(comparing ? primary_colour : QColor(20, 90, 200), 1.3 * text_scale_));
  for (auto& trace : others) {
    Compared c{std::move(trace), {}, {}};
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const CurveSpec& spec = specs[i].curves.front();
      auto* curve = make_curve(i == 0 ? spec.legend + ", " + c.trace.label : QString(),
                               c.trace.colour, Qt::SolidLine, plots_[i], 2.0 * text_scale_);
      // Out of the legend before it is attached, or the legend keeps an empty entry.
      curve->detach();
      curve->setItemAttribute(QwtPlotItem::Legend, i == 0);
      curve->attach(plots_[i]);
      auto* series = new HistorySeries(c.trace.run.get(), &Sample::t_s, curve_member(spec));
      curve->setData(series);
      c.curves.push_back(curve);
      c.series.push_back(series);
    }
    auto* xy = make_curve("", c.trace.colour, Qt::SolidLine, xy_plot_, 1.3 * text_scale_);
    auto* xy_series = new HistorySeries(
        c.trace.run.get(),
        xy_mode_ == XYMode::theta_vs_voltage ? &Sample::voltage_V : &Sample::temperature_C,
        xy_mode_ == XYMode::theta_vs_voltage ? &Sample::theta_deg : &Sample::martensite);
    xy->setData(xy_series);
    c.curves.push_back(xy);
    c.series.push_back(xy_series);
    compared_.push_back(std::move(c));
  }
  refresh();
}

void PlotPanel::update_zones(std::size_t i0, std::size_t i1) {
  const auto& s = history_->samples();
  if (!compared_.empty()) i1 = i0;  // one run's zones would be read as every run's
  const ActuatorSettings& g = scenario_.actuator;
  const auto& specs = time_plot_specs();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    Decorations& d = decorations_[i];
    if (specs[i].has(Decoration::saturation_zones)) {
      mark_intervals(
          d.saturation_zones, plots_[i], QColor(230, 60, 60, 45), s, i0, i1,
          [&](const Sample& x) { return x.command_V > g.v_max_V || x.command_V < g.v_min_V; });
    }
    if (specs[i].has(Decoration::hot_zones)) {
      mark_intervals(d.hot_zones, plots_[i], QColor(255, 0, 0, 40), s, i0, i1,
                     [&](const Sample& x) { return x.temperature_C > safety_.max_temperature_C; });
    }
    if (specs[i].has(Decoration::stress_zones)) {
      mark_intervals(d.stress_zones, plots_[i], QColor(150, 0, 200, 35), s, i0, i1,
                     [&](const Sample& x) { return x.stress_MPa > safety_.max_stress_MPa; });
    }
  }
}

void PlotPanel::set_figure_resolution(bool on) {
  figure_resolution_ = on;
  refresh();
}

void PlotPanel::refresh() {
  auto budget = [this](const QwtPlot* plot) { return budget_of(plot, figure_resolution_); };
  const auto& s = history_->samples();
  double t0 = 0.0;
  double t1 = window_s_;
  if (paused_) {
    const QwtInterval x = plots_.front()->axisInterval(QwtPlot::xBottom);
    t0 = x.minValue();
    t1 = x.maxValue();
  } else if (!s.empty()) {
    const double t_end = cursor_ ? *cursor_ : s.back().t_s;
    if (whole_run_) {
      t0 = s.front().t_s;
      t1 = std::max(t_end, t0 + 1.0);
    } else {
      t1 = std::max(t_end, window_s_);
      t0 = t1 - window_s_;
    }
  }
  if (!paused_) {
    for (QwtPlot* p : plots_) p->setAxisScale(QwtPlot::xBottom, t0, t1);
  }
  const std::size_t i0 = history_->lower_index(t0);
  const std::size_t i1 = std::min(s.size(), history_->lower_index(t1) + 1);
  for (const TimeCurve& c : curves_) c.series->set_range(i0, i1, budget(plots_[c.plot]));
  if (xy_whole_run_) {
    xy_series_->set_range(0, s.size(), budget(xy_plot_));
  } else {
    xy_series_->set_range(i0, i1, budget(xy_plot_));
  }

  // Temperature: room for the start-up overshoot, but a steady scale otherwise.
  double T_top = std::max(200.0, std::ceil((safety_.max_temperature_C + 30.0) / 50.0) * 50.0);
  for (const TimeCurve& c : curves_) {
    if (time_plot_specs()[c.plot].y_range == YRange::temperature)
      T_top = std::max(T_top, std::ceil(c.series->max_y() * 1.05 / 50.0) * 50.0);
  }
  apply_y_ranges(T_top);

  // Transformation bands, shifted by the current stress.
  const double sigma = s.empty() ? 0.0 : std::max(0.0, s.back().stress_MPa) * 1e6;
  const TransformationTemperatures tt = transformation_temperatures(scenario_.plant, sigma);
  for (Decorations& d : decorations_) {
    if (!d.austenite_band) continue;
    d.austenite_band->setInterval(tt.A_s_C, tt.A_f_C);
    d.martensite_band->setInterval(tt.M_f_C, tt.M_s_C);
  }
  band_label_->setText(
      QString(
          "Bands: austenite %1–%2 °C (orange), martensite %3–%4 °C (blue), shifted by σ = %5 MPa. "
          "Red time zones: command beyond a voltage limit / T over %6 °C; purple: σ over %7 MPa.")
          .arg(tt.A_s_C, 0, 'f', 0)
          .arg(tt.A_f_C, 0, 'f', 0)
          .arg(tt.M_f_C, 0, 'f', 0)
          .arg(tt.M_s_C, 0, 'f', 0)
          .arg(sigma * 1e-6, 0, 'f', 0)
          .arg(safety_.max_temperature_C, 0, 'f', 0)
          .arg(safety_.max_stress_MPa, 0, 'f', 0));
  band_label_->setWordWrap(true);
  update_zones(i0, i1);

  const bool theta_v = xy_mode_ == XYMode::theta_vs_voltage;
  const double marks_C[] = {tt.A_s_C, tt.A_f_C, tt.M_s_C, tt.M_f_C};
  for (std::size_t k = 0; k < 4; ++k) {
    xy_transition_lines_[k]->setXValue(marks_C[k]);
    xy_transition_lines_[k]->setVisible(!theta_v);
  }
  for (auto* m : cursor_lines_) {
    m->setVisible(cursor_.has_value());
    if (cursor_) m->setXValue(*cursor_);
  }
  // Overlays: the same time window of each pinned run.
  for (auto& o : overlays_) {
    const std::size_t j0 = o.run->lower_index(t0);
    const std::size_t j1 = std::min(o.run->size(), o.run->lower_index(t1) + 1);
    for (std::size_t k = 0; k < o.series.size(); ++k) {
      o.series[k]->set_range(j0, j1, budget(o.curves[k]->plot()));
    }
  }
  // Compared runs: the same time window of each (and the X–Y over the whole run if so).
  QRectF xy_data = xy_series_->boundingRect();
  for (auto& c : compared_) {
    const std::size_t j0 = c.trace.run->lower_index(t0);
    const std::size_t j1 = std::min(c.trace.run->size(), c.trace.run->lower_index(t1) + 1);
    for (std::size_t k = 0; k < c.series.size(); ++k) {
      c.series[k]->set_range(j0, j1, budget(c.curves[k]->plot()));
    }
    if (xy_whole_run_) c.series.back()->set_range(0, c.trace.run->size(), budget(xy_plot_));
    const QRectF r = c.series.back()->boundingRect();
    if (r.isValid()) xy_data = xy_data.isValid() ? xy_data.united(r) : r;
  }
  // The X–Y axes fit the data (a 0–3.2 V loop fills the plot), with a margin.
  if (xy_data.isValid()) {
    auto fit = [](double lo, double hi, double least) {
      const double pad = std::max(0.05 * (hi - lo), least / 2.0);
      return std::pair{lo - pad, hi + pad};
    };
    const auto [x0, x1] = fit(xy_data.left(), xy_data.right(), theta_v ? 0.5 : 10.0);
    xy_plot_->setAxisScale(QwtPlot::xBottom, x0, x1);
    if (theta_v) {
      const auto [y0, y1] = fit(xy_data.top(), xy_data.bottom(), 5.0);
      xy_plot_->setAxisScale(QwtPlot::yLeft, y0, y1);
    }
  } else if (theta_v) {
    const ActuatorSettings& g = scenario_.actuator;
    xy_plot_->setAxisScale(QwtPlot::xBottom, g.v_min_V, g.v_max_V);
  } else {
    xy_plot_->setAxisScale(QwtPlot::xBottom, 0.0, T_top);
  }
  if (!s.empty()) {
    std::size_t at = s.size() - 1;
    if (cursor_) at = std::min(s.size() - 1, history_->lower_index(*cursor_));
    const Sample& last = s[at];
    xy_now_->setValue(xy_mode_ == XYMode::theta_vs_voltage ? last.voltage_V : last.temperature_C,
                      xy_mode_ == XYMode::theta_vs_voltage ? last.theta_deg : last.martensite);
    xy_now_->setVisible(true);
  } else {
    xy_now_->setVisible(false);
  }
  for (auto* plot : plots_) plot->replot();
  xy_plot_->replot();
}

}  // namespace smarm::ui
