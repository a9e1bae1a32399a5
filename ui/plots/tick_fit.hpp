// How many axis numbers fit along an axis: at large text on a short plot the numbers of a
// fixed step would overlap, so the step grows to the next 1-2-5 multiple that leaves each
// number room.
#pragma once

#include <qwt_scale_engine.h>

namespace smarm::ui {

/// The spacing each axis number needs along its axis, px: its extent along the axis (a line's
/// height on a vertical axis, the widest number's width on a horizontal one) and a gap of a
/// quarter of a line (2 px at least).
double tick_room(double label_extent_px, double line_height_px);

/// The smallest of 1, 2 and 5 times a power of ten that is at least `rough` (> 0).
double nice_step(double rough);

/// The step of an axis over `range` (> 0): `step` (> 0) or the smallest of the 1-2-5 steps above
/// it whose numbers are each `room_px` apart or more on an axis `length_px` long, but never
/// one that leaves fewer than two numbers. An axis not laid out yet (length ≤ 0) keeps `step`.
double fitted_step(double range, double step, double length_px, double room_px);

/// The most major ticks (Qwt's axisMaxMajor) an axis `length_px` long has room for when each
/// number needs `room_px`: at least 2, at most `most`.
int fitted_max_major(double length_px, double room_px, int most = 8);

/// How many multiples of `step` (> 0) lie in [lo, hi].
int multiples_in(double lo, double hi, double step);

/// `step`, or the next smaller of the 1-2-5 steps below it, so that at least two of its
/// multiples lie in [lo, hi] (lo < hi).
double step_with_two_numbers(double lo, double hi, double step);

/// Qwt's linear scale, but an axis it divides itself (no step given) never keeps fewer than two
/// numbers: with few ticks allowed (a short plot at large text) Qwt may round its step up past
/// the range's width and leave one.
class FittedScaleEngine : public QwtLinearScaleEngine {
 public:
  QwtScaleDiv divideScale(double x1, double x2, int max_major, int max_minor,
                          double step = 0.0) const override;
};

}  // namespace smarm::ui
