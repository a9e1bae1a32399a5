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

/// What the plots draw besides the runs' curves, each in a colour of its own.
enum class Mark {
  austenite_band,    ///< A_s…A_f on the temperature plot (translucent).
  martensite_band,   ///< M_f…M_s on the temperature plot (translucent).
  austenite_lines,   ///< A_s and A_f on the ξ–T plot.
  martensite_lines,  ///< M_s and M_f on the ξ–T plot.
  saturation_zone,   ///< Time spans with the command beyond a limit (translucent).
  hot_zone,          ///< Time spans over the safe temperature (translucent).
  stress_zone,       ///< Time spans over the safe stress (translucent).
  safe_temperature,  ///< The safe-temperature line.
  voltage_limits,    ///< The V_min and V_max lines.
  near_grazing,      ///< The triangles on the time axis at the run's near-grazings.
};
/// Every mark, for the tests that keep the comparison palette clear of them.
inline constexpr Mark kMarks[] = {
    Mark::austenite_band,  Mark::martensite_band, Mark::austenite_lines, Mark::martensite_lines,
    Mark::saturation_zone, Mark::hot_zone,        Mark::stress_zone,     Mark::safe_temperature,
    Mark::voltage_limits,  Mark::near_grazing};
/// A mark's colour, with the opacity it is drawn at.
QColor mark_colour(Mark m);

/// The colour `slot` of the comparison palette (slot < kCompareColours: Scenario::
/// compare_colours), in every plot, table and the 3D view: Okabe and Ito's colours for
/// colour-blind viewers (blue, bluish green, reddish purple, black), none near the reference's
/// orange or any mark's colour (a test measures the distances).
QColor comparison_colour(int slot);
/// Its name, for captions and tooltips: "blue", "green", "pink", "black".
QString comparison_colour_name(int slot);

/// The member a curve plots (its field must be in kSampleFields).
double Sample::*curve_member(const CurveSpec& c);

}  // namespace smarm::ui
