#include "ui/plots/tick_fit.hpp"

#include <qwt_scale_div.h>

#include <algorithm>
#include <cmath>

namespace smarm::ui {

double tick_room(double label_extent_px, double line_height_px) {
  return label_extent_px + std::max(2.0, 0.25 * line_height_px);
}

double nice_step(double rough) {
  if (!(rough > 0.0)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= rough * (1.0 - 1e-9)) return m * decade;
  }
  return 10.0 * decade;
}

double fitted_step(double range, double step, double length_px, double room_px) {
  if (!(range > 0.0) || !(step > 0.0) || !(length_px > 0.0) || !(room_px > 0.0)) return step;
  // The numbers of a step are range / step + 1; n of them fit when the n − 1 gaps between
  // them each have room_px. Up the 1-2-5
  // ladder from the step (0.25 → 0.5 → 1 → 2 …), never so far that fewer than two are left.
  const double most = std::max(2.0, std::floor(length_px / room_px) + 1.0);
  double s = step;
  for (int i = 0; i < 60; ++i) {
    if (std::floor(range / s + 1e-9) + 1.0 <= most) return s;
    const double decade = std::pow(10.0, std::floor(std::log10(s) + 1e-9));
    const double m = s / decade;
    const double next = m < 2.0 - 1e-9 ? 2.0 : m < 5.0 - 1e-9 ? 5.0 : 10.0;
    if (std::floor(range / (next * decade) + 1e-9) + 1.0 < 2.0) return s;
    s = next * decade;
  }
  return s;
}

int fitted_max_major(double length_px, double room_px, int most) {
  if (!(length_px > 0.0) || !(room_px > 0.0)) return most;
  // Qwt may put one number more than the intervals asked for.
  const int fit = static_cast<int>(std::floor(length_px / room_px)) - 1;
  return std::clamp(fit, 2, most);
}

int multiples_in(double lo, double hi, double step) {
  if (!(step > 0.0) || !(hi >= lo)) return 0;
  const double eps = 1e-9 * step;
  return static_cast<int>(std::floor((hi + eps) / step) - std::ceil((lo - eps) / step)) + 1;
}

double step_with_two_numbers(double lo, double hi, double step) {
  if (!(step > 0.0) || !(hi > lo)) return step;
  // Down the 1-2-5 ladder: 50 → 20 → 10 → 5 …
  while (multiples_in(lo, hi, step) < 2) {
    const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double m = step / decade;
    step = m > 5.0 + 1e-9   ? 5.0 * decade
           : m > 2.0 + 1e-9 ? 2.0 * decade
           : m > 1.0 + 1e-9 ? decade
                            : 0.5 * decade;
  }
  return step;
}

QwtScaleDiv FittedScaleEngine::divideScale(double x1, double x2, int max_major, int max_minor,
                                           double step) const {
  if (step == 0.0 && x1 != x2) {
    const double lo = std::min(x1, x2);
    const double hi = std::max(x1, x2);
    step = step_with_two_numbers(
        lo, hi, QwtScaleArithmetic::divideInterval(hi - lo, std::max(1, max_major), base()));
  }
  return QwtLinearScaleEngine::divideScale(x1, x2, max_major, max_minor, step);
}

}  // namespace smarm::ui
