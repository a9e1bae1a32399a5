// The stacked time plots as data: each is a PlotSpec (name, y axis, curves from sample
// fields, y-range rule, limit lines, bands and zones). The live panel, the headless figure
// and the export dialog all read time_plot_specs(); a new plot is one spec there.
#pragma once

#include <QColor>
#include <QString>
#include <string_view>
#include <vector>

#include "core/sim/sample.hpp"

namespace smarm::ui {

/// One curve: a sample field against time.
struct CurveSpec {
  std::string_view field;  ///< Column of kSampleFields, e.g. "theta_deg".
  QString legend;
  QColor colour;
  Qt::PenStyle style = Qt::SolidLine;
  bool needs_reference = false;  ///< Hidden (and out of the legend) in a run without θ_d.
};

/// How a plot's y axis is ranged.
enum class YRange {
  fixed,           ///< [y_min, y_max] with tick step y_step.
  stops,           ///< The arm's end stops, 5° beyond each.
  voltage_limits,  ///< The voltage limits, 5 % beyond each.
  temperature,     ///< 0 to the run's peak (and the safe limit), in steps of 50 °C.
};

/// What a plot draws besides its curves.
enum class Decoration {
  voltage_limit_lines,    ///< Dashed V_min and V_max.
  safe_temperature_line,  ///< The safe-temperature limit.
  transformation_bands,   ///< A_s…A_f and M_f…M_s, shifted by the present stress.
  saturation_zones,       ///< Time spans with the command beyond a limit.
  hot_zones,              ///< Time spans over the safe temperature.
  stress_zones,           ///< Time spans over the safe stress.
};

struct PlotSpec {
  QString name;                   ///< For menus and the export dialog: "Angle".
  QString y_title;                ///< "angle (deg)".
  QString cursor_name;            ///< The cursor's readout: "θ".
  QString cursor_unit;            ///< "°".
  std::vector<CurveSpec> curves;  ///< The first is the one pinned runs are overlaid with.
  YRange y_range = YRange::fixed;
  double y_min = 0.0;
  double y_max = 1.0;
  double y_step = 0.0;  ///< 0: Qwt chooses.
  std::vector<Decoration> decorations;
  int stretch = 4;  ///< Share of the panel's height.

  bool has(Decoration d) const;
};

/// Angle, voltage, temperature, martensite fraction: the stacked plots, top to bottom.
const std::vector<PlotSpec>& time_plot_specs();

/// The colour of the i-th run of a comparison (i < 4), in every plot and the 3D view; none is
/// the reference's orange.
QColor comparison_colour(std::size_t i);
/// Its name, for captions: "blue", "red", …
QString comparison_colour_name(std::size_t i);

/// The member a curve plots (its field must be in kSampleFields).
double Sample::*curve_member(const CurveSpec& c);

}  // namespace smarm::ui
