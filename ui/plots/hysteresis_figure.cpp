#include "ui/plots/hysteresis_figure.hpp"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "core/control/controller_registry.hpp"
#include "core/model/transformation_temperatures.hpp"
#include "ui/plots/plot_style.hpp"
#include "ui/plots/transformation_marks.hpp"

namespace smarm::ui {
namespace {

constexpr std::size_t kMaxPointsPerCycle = 20000;
constexpr int kArrowsPerCycle = 4;

// The period whose cycles the run repeats, if its input is periodic.
std::optional<std::pair<double, double>> cycle_of(const Scenario& s) {
  const SignalSpec* sig = nullptr;
  if (find_controller_kind(s.controller.type)->has_program) {
    sig = &s.controller.voltage;
  } else if (s.reference) {
    sig = &*s.reference;
  }
  if (!sig) return std::nullopt;
  switch (sig->type) {
    case SignalType::sine:
    case SignalType::square:
    case SignalType::triangle:
      return std::pair{sig->start_s, sig->period_s};
    default:
      return std::nullopt;
  }
}

// Axis range of the data with a margin.
std::pair<double, double> padded(double lo, double hi) {
  const double span = std::max(hi - lo, 1e-9);
  return {lo - 0.05 * span, hi + 0.05 * span};
}

// Draws a run's loops into `plot`: a curve per cycle, light to dark, with arrowheads.
void add_loops(QwtPlot* plot, const std::vector<Sample>& s, double Sample::*x, double Sample::*y,
               const std::vector<std::size_t>& cycle_starts, std::pair<double, double> xr,
               std::pair<double, double> yr, int w_px, int h_px) {
  const int n = static_cast<int>(cycle_starts.size()) - 1;
  for (int c = 0; c < n; ++c) {
    const std::size_t i0 = cycle_starts[static_cast<std::size_t>(c)];
    const std::size_t i1 = cycle_starts[static_cast<std::size_t>(c) + 1];
    const std::size_t stride = (i1 - i0) / kMaxPointsPerCycle + 1;
    QVector<QPointF> pts;
    for (std::size_t i = i0; i < i1; i += stride) {
      if (std::isfinite(s[i].*x) && std::isfinite(s[i].*y)) pts.push_back({s[i].*x, s[i].*y});
    }
    if (i1 > i0 && std::isfinite(s[i1 - 1].*x)) pts.push_back({s[i1 - 1].*x, s[i1 - 1].*y});
    if (pts.size() < 2) continue;
    const double shade = n == 1 ? 1.0 : static_cast<double>(c) / (n - 1);
    const QColor colour =
        QColor::fromRgbF(0.55 - 0.45 * shade, 0.70 - 0.40 * shade, 0.95 - 0.15 * shade);
    auto* curve = new QwtPlotCurve(n > 1 ? QString("cycle %1").arg(c + 1) : QString("run"));
    curve->setPen(QPen(colour, 1.5));
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setSamples(pts);
    curve->attach(plot);
    // Arrowheads at a few points along the cycle, shaped in pixels (the axes' scales differ).
    const double sx = w_px / std::max(xr.second - xr.first, 1e-12);
    const double sy = h_px / std::max(yr.second - yr.first, 1e-12);
    const double len_px = 9.0;
    for (int a = 1; a <= kArrowsPerCycle; ++a) {
      const int k = static_cast<int>(pts.size() * a / (kArrowsPerCycle + 1));
      // The direction over a short stretch that actually moves on screen.
      int k2 = k;
      while (k2 + 1 < pts.size() &&
             std::hypot((pts[k2].x() - pts[k].x()) * sx, (pts[k2].y() - pts[k].y()) * sy) < 6.0) {
        ++k2;
      }
      const double dx = (pts[k2].x() - pts[k].x()) * sx;
      const double dy = (pts[k2].y() - pts[k].y()) * sy;
      const double d = std::hypot(dx, dy);
      if (d < 1e-9) continue;
      const double ux = dx / d;
      const double uy = dy / d;
      QVector<QPointF> head;
      for (double side : {1.0, -1.0}) {
        const double ang = side * 0.45;
        const double bx = -(ux * std::cos(ang) - uy * std::sin(ang)) * len_px;
        const double by = -(ux * std::sin(ang) + uy * std::cos(ang)) * len_px;
        head.push_back({pts[k].x() + bx / sx, pts[k].y() + by / sy});
        head.push_back(pts[k]);
      }
      auto* arrow = new QwtPlotCurve;
      arrow->setPen(QPen(colour.darker(130), 1.6));
      arrow->setRenderHint(QwtPlotItem::RenderAntialiased, true);
      arrow->setSamples(QVector<QPointF>{head[0], head[1], head[2]});
      arrow->setItemAttribute(QwtPlotItem::Legend, false);
      arrow->attach(plot);
    }
  }
  plot->setAxisScale(QwtPlot::xBottom, xr.first, xr.second);
  plot->setAxisScale(QwtPlot::yLeft, yr.first, yr.second);
}

}  // namespace

HysteresisFigure::HysteresisFigure(const std::vector<Sample>& s, const Scenario& scenario,
                                   int plot_w_px, int plot_h_px) {
  plots_[0].reset(make_plot("voltage V (V)", "angle θ (deg)"));
  plots_[1].reset(make_plot("temperature T (°C)", "martensite ξ (–)"));
  if (s.empty()) return;
  // Cycles by the input's period; one cycle otherwise.
  std::vector<std::size_t> starts = {0};
  if (const auto c = cycle_of(scenario)) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      const auto k0 = std::floor((s[i - 1].t_s - c->first) / c->second);
      const auto k1 = std::floor((s[i].t_s - c->first) / c->second);
      if (k1 > k0 && s.size() - i > 2) starts.push_back(i);
    }
  }
  starts.push_back(s.size());
  cycles_ = static_cast<int>(starts.size()) - 1;
  // The stress the wire carried while it transformed, heating and cooling apart (medians),
  // for the marks: the range each branch actually crossed.
  auto median_stress = [&](int direction) {
    std::vector<double> v;
    for (std::size_t i = 1; i < s.size(); ++i) {
      const double dT = s[i].temperature_C - s[i - 1].temperature_C;
      const bool moving = s[i].martensite != s[i - 1].martensite;
      if (moving && dT * direction > 0.0) v.push_back(s[i].stress_MPa);
    }
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return std::max(0.0, v[v.size() / 2]);
  };
  stress_heating_MPa_ = median_stress(+1);
  stress_cooling_MPa_ = median_stress(-1);

  auto range = [&](double Sample::*f) {
    double lo = 1e300;
    double hi = -1e300;
    for (const Sample& x : s) {
      if (!std::isfinite(x.*f)) continue;
      lo = std::min(lo, x.*f);
      hi = std::max(hi, x.*f);
    }
    return padded(lo, hi);
  };
  add_loops(plots_[0].get(), s, &Sample::voltage_V, &Sample::theta_deg, starts,
            range(&Sample::voltage_V), range(&Sample::theta_deg), plot_w_px, plot_h_px);
  // Which shade is which cycle: top left, where the loop leaves the plot empty (low V, high θ:
  // the arm does not stay up without heat).
  if (cycles_ > 1) add_legend(plots_[0].get(), Qt::AlignTop | Qt::AlignLeft, 1);
  // A at the heating stress, M at the cooling one.
  const TransformationTemperatures heating =
      transformation_temperatures(scenario.plant, stress_heating_MPa_ * 1e6);
  const TransformationTemperatures cooling =
      transformation_temperatures(scenario.plant, stress_cooling_MPa_ * 1e6);
  auto T_range = range(&Sample::temperature_C);
  T_range.first = std::min(T_range.first, cooling.M_f_C - 3.0);
  T_range.second = std::max(T_range.second, heating.A_f_C + 3.0);
  add_loops(plots_[1].get(), s, &Sample::temperature_C, &Sample::martensite, starts, T_range,
            {-0.05, 1.05}, plot_w_px, plot_h_px);
  TransformationMarks marks(plots_[1].get());
  marks.place(heating, cooling);
  marks.set_visible(true);
  auto* note = new QwtPlotMarker;
  QwtText t = note_text(QString("marks shifted by the median stress\nwhile transforming: A at "
                                "%1 MPa\n(heating), M at %2 MPa (cooling)")
                            .arg(stress_heating_MPa_, 0, 'f', 0)
                            .arg(stress_cooling_MPa_, 0, 'f', 0),
                        QColor(80, 80, 80));
  t.setRenderFlags(Qt::AlignLeft);
  t.setBackgroundBrush(QColor(255, 255, 255, 210));
  note->setLabel(t);
  // Low on the left, where the wire is cold and ξ is 1 (at the top).
  note->setValue(T_range.first + 0.02 * (T_range.second - T_range.first), 0.12);
  note->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
  note->attach(plots_[1].get());
  for (auto& plot : plots_) plot->updateAxes();  // the renderer reads the axes as they are
}

HysteresisFigure::~HysteresisFigure() = default;

}  // namespace smarm::ui
