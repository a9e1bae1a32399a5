#include "ui/plots/xy_plot.hpp"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>
#include <qwt_text.h>
#include <QComboBox>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/plots/plot_style.hpp"
#include "ui/plots/plot_zoomer.hpp"
#include "ui/plots/tick_fit.hpp"
#include "ui/plots/transformation_marks.hpp"

namespace smarm::ui {
namespace {

const QColor kCurveColour(20, 90, 200);
constexpr double kCurveWidthPx = 1.3;

}  // namespace

XYFields xy_fields(XYMode mode) {
  if (mode == XYMode::theta_vs_voltage) return {&Sample::voltage_V, &Sample::theta_deg};
  return {&Sample::temperature_C, &Sample::martensite};
}

XYPlot::XYPlot(const RunHistory* history, QWidget* parent) : QWidget(parent), history_(history) {
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(0, 0, 0, 0);
  v->setSpacing(2);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel("Hysteresis:"));
  choice_ = new QComboBox;
  choice_->addItem("θ against V");
  choice_->addItem("ξ against T");
  choice_->setToolTip("What the X–Y plot shows");
  row->addWidget(choice_, 1);
  span_ = new QComboBox;
  // Narrower than their longest entry when they must be (large text in a narrow view): the
  // row never holds the 3D view's side wider than the window gives it.
  for (QComboBox* box : {choice_, span_}) box->setMinimumWidth(48);
  span_->addItem("whole run");
  span_->addItem("visible time");
  span_->setToolTip(
      "Over the whole run (every cycle of the loop) or over the time plots' visible range");
  row->addWidget(span_);
  connect(span_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { emit whole_run_chosen(i == 0); });
  v->addLayout(row);
  plot_ = make_plot({}, "angle θ (deg)", this);
  plot_->setMinimumHeight(160);
  v->addWidget(plot_, 1);
  curve_ = make_curve("", QPen(kCurveColour, kCurveWidthPx));
  curve_->attach(plot_);
  arrows_ = new DirectionArrows(curve_);
  arrows_->attach(plot_);
  now_ = new QwtPlotMarker;
  now_->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(230, 40, 40)), QPen(Qt::black, 1),
                                QSize(9, 9)));
  now_->attach(plot_);
  marks_ = std::make_unique<TransformationMarks>(plot_);
  new PlotZoomer(plot_->canvas(), "x", "", "y", "");
  connect(choice_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    emit mode_chosen(i == 0 ? XYMode::theta_vs_voltage : XYMode::xi_vs_temperature);
  });
  set_mode(XYMode::theta_vs_voltage);
}

XYPlot::~XYPlot() = default;

void XYPlot::fit_titles(double text_scale) {
  text_scale_ = text_scale;
  const bool theta_v = mode_ == XYMode::theta_vs_voltage;
  // The long title where it fits along its axis, else the short one: Qwt cuts a title longer
  // than its axis ("le θ (d" on a short plot at large text).
  auto fit = [&](int axis, const QString& long_title, const QString& short_title) {
    QFont f = plot_->axisFont(axis);
    f.setPointSizeF(kTitlePt * text_scale);
    const QWidget* scale = plot_->axisWidget(axis);
    const int length = axis == QwtPlot::yLeft ? scale->height() : scale->width();
    const bool fits = length <= 0 || QFontMetrics(f).horizontalAdvance(long_title) + 8 <= length;
    const QString& wanted = fits ? long_title : short_title;
    const QwtText now = plot_->axisTitle(axis);
    if (now.text() != wanted || std::abs(now.font().pointSizeF() - f.pointSizeF()) > 0.01) {
      set_axis_title(plot_, axis, wanted, text_scale);
    }
  };
  fit(QwtPlot::xBottom, theta_v ? "voltage V (V)" : "temperature T (°C)",
      theta_v ? "V (V)" : "T (°C)");
  fit(QwtPlot::yLeft, theta_v ? "angle θ (deg)" : "martensite ξ (–)", theta_v ? "θ (°)" : "ξ");
}

void XYPlot::set_mode(XYMode mode) {
  mode_ = mode;
  {
    const QSignalBlocker quiet(choice_);
    choice_->setCurrentIndex(mode == XYMode::theta_vs_voltage ? 0 : 1);
  }
  y_by_data_ = false;
  fit_y_step();
  fit_titles(text_scale_);
  const XYFields f = xy_fields(mode);
  series_ = new HistorySeries(history_, f.x, f.y);
  curve_->setData(series_);  // the curve owns and deletes the previous series
  marks_->set_visible(mode == XYMode::xi_vs_temperature);
}

void XYPlot::set_whole_run(bool whole) {
  whole_run_ = whole;
  const QSignalBlocker quiet(span_);
  span_->setCurrentIndex(whole ? 0 : 1);
}

void XYPlot::set_colour(std::optional<QColor> colour, double text_scale) {
  curve_->setPen(QPen(colour.value_or(kCurveColour), kCurveWidthPx * text_scale));
}

std::vector<DirectionArrow> XYPlot::arrows() const {
  return arrows_->arrows(plot_->canvasMap(QwtPlot::xBottom), plot_->canvasMap(QwtPlot::yLeft));
}

void XYPlot::set_range(std::size_t begin, std::size_t end, const HistorySeries::Budget& budget) {
  series_->set_range(begin, end, budget);
}

void XYPlot::mark_present(const Sample* now) {
  now_->setVisible(now != nullptr);
  if (!now) return;
  const XYFields f = xy_fields(mode_);
  now_->setValue(now->*f.x, now->*f.y);
}

void XYPlot::mark_transformation(const TransformationTemperatures& at) { marks_->place(at, at); }

void XYPlot::fit_axes(const std::vector<QRectF>& others, std::pair<double, double> voltage_V,
                      double T_top_C) {
  const bool theta_v = mode_ == XYMode::theta_vs_voltage;
  QRectF data = series_->boundingRect();
  for (const QRectF& r : others) {
    if (r.isValid()) data = data.isValid() ? data.united(r) : r;
  }
  if (!data.isValid()) {
    const auto [x0, x1] = theta_v ? voltage_V : std::pair{0.0, T_top_C};
    plot_->setAxisScale(QwtPlot::xBottom, x0, x1);
    y_by_data_ = false;
    fit_y_step();
    return;
  }
  // A 0–3.2 V loop fills the plot; a margin of at least half of `least` either side.
  auto fit = [](double lo, double hi, double least) {
    const double pad = std::max(0.05 * (hi - lo), least / 2.0);
    return std::pair{lo - pad, hi + pad};
  };
  const auto [x0, x1] = fit(data.left(), data.right(), theta_v ? 0.5 : 10.0);
  plot_->setAxisScale(QwtPlot::xBottom, x0, x1);
  if (theta_v) {
    const auto [y0, y1] = fit(data.top(), data.bottom(), 5.0);
    plot_->setAxisScale(QwtPlot::yLeft, y0, y1);
    y_by_data_ = true;
  }
}

void XYPlot::fit_y_step() {
  if (y_by_data_) return;  // Qwt divides it, with as many numbers as fit (fit_tick_counts)
  const bool theta_v = mode_ == XYMode::theta_vs_voltage;
  const double lo = theta_v ? -5.0 : -0.05;
  const double hi = theta_v ? 90.0 : 1.05;
  const QFontMetrics m(plot_->axisFont(QwtPlot::yLeft));
  plot_->setAxisScale(QwtPlot::yLeft, lo, hi,
                      fitted_step(hi - lo, theta_v ? 15.0 : 0.25, plot_->canvas()->height(),
                                  tick_room(m.height(), m.height())));
}

}  // namespace smarm::ui
