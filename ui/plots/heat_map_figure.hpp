// The heat map of a two-axis sweep (`smarm sweep --map`, core/io/figure_plugin.hpp's HeatMap):
// a cell per grid point coloured by one metric on a perceptually even scale (viridis), the
// grid's values on the axes with their keys and units, a colour bar, sensitive cells hatched,
// grey where a run failed. Painted with QPainter and encoded as the other figures are.
#pragma once

#include <QByteArray>
#include <QColor>

#include "core/io/figure_plugin.hpp"
#include "ui/plots/figure.hpp"

namespace smarm::ui {

/// The colour of `u` in [0, 1] on the viridis scale (dark blue to yellow); clamped outside.
QColor viridis(double u);

/// The heat map encoded; throws std::runtime_error when it cannot be drawn (no cells, or
/// sizes that do not match).
QByteArray render_heat_map(const HeatMap& map, FigureFormat format, const FigureOptions& options);

}  // namespace smarm::ui
