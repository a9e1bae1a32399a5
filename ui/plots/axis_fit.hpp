// How the time plots' axes fit their plots and one another: the left axes of every time plot
// as wide as the widest one's numbers, so that their canvases line up, and the time axes
// sharing the room of their first and last numbers, so that a time is at the same x on every
// plot; how many numbers each axis has room for; and the voltage axis's room for its limit
// lines' labels. The arithmetic without a plot is tested on its own (tests/ui/axis_fit_test).
#pragma once

#include <vector>

#include "core/control/controller_settings.hpp"

class QwtPlot;
class QwtPlotMarker;

namespace smarm::ui {

/// Gives every plot of `plots` the left axis of the widest numbers among them (measured without
/// the width set before, so that a smaller text gets its narrower axes back), and maps each
/// time axis onto its widget less the largest room any numbered one's first and last numbers
/// take beyond it (a bare axis too). True when an axis's width or a time axis's room changed:
/// the plots want laying out again.
bool align_axes(const std::vector<QwtPlot*>& plots);

/// As many numbers on each axis of `plot` as have room at its axes' font: a short or narrow
/// plot at large text gets fewer, never overlapping ones (tick_fit).
void fit_tick_counts(QwtPlot* plot);

/// How the voltage axis leaves room for the V_max and V_min lines' labels.
struct VoltageMargin {
  double margin_V;      ///< Added above V_max and below V_min, V.
  bool labels_outside;  ///< V_max's label above its line and V_min's under it.
};
/// The margin for limits `range_V` (> 0) apart on a canvas `height_px` tall when a label and
/// its spacing take `label_px`: 5 % of the range, or more so that the labels fit outside the
/// limits; where the plot is shorter than four labels (large text), 5 % with both labels
/// inside the limits.
VoltageMargin voltage_margin(double range_V, double label_px, double height_px);

/// Sets the voltage axis of `plot` (canvas height `height_px`, each number needing `room_px`)
/// to the actuator's limits `g` with voltage_margin(), its step fitted (tick_fit), and places
/// the labels of its limit lines `v_min_line` and `v_max_line` (either may be null: no lines,
/// no room for labels) inside or outside the limits accordingly.
void fit_voltage_axis(QwtPlot* plot, QwtPlotMarker* v_min_line, QwtPlotMarker* v_max_line,
                      const ActuatorSettings& g, double height_px, double room_px);

}  // namespace smarm::ui
