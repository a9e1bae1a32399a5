#include "ui/plots/fixed_scale_draw.hpp"

#include <qwt_text.h>
#include <QLocale>
#include <algorithm>
#include <cmath>

namespace smarm::ui {

QwtText FixedScaleDraw::label(double v) const {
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

}  // namespace smarm::ui
