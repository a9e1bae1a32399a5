#include "ui/plots/plot_zoomer.hpp"

#include <qwt_text.h>
#include <QPen>
#include <utility>

namespace smarm::ui {
namespace {

// Readable over the curves it covers.
QwtText tracker_text(const QString& text) {
  QwtText t(text);
  t.setBackgroundBrush(QColor(255, 255, 255, 210));
  return t;
}

}  // namespace

PlotZoomer::PlotZoomer(QWidget* canvas, QString x_name, QString x_unit, QString y_name,
                       QString y_unit, std::function<QString(double)> values_at)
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

QwtText PlotZoomer::trackerTextF(const QPointF& p) const {
  if (values_at_) {
    const QString values = values_at_(p.x());
    if (!values.isEmpty()) {
      return tracker_text(
          QString("%1 = %2 %3:  %4").arg(x_name_).arg(p.x(), 0, 'f', 2).arg(x_unit_, values));
    }
  }
  return tracker_text(QString("%1 = %2 %3,  %4 = %5 %6")
                          .arg(x_name_)
                          .arg(p.x(), 0, 'f', 2)
                          .arg(x_unit_)
                          .arg(y_name_)
                          .arg(p.y(), 0, 'f', 2)
                          .arg(y_unit_));
}

}  // namespace smarm::ui
