#include "ui/plots/plot_specs.hpp"

#include <algorithm>
#include <stdexcept>

namespace smarm::ui {

bool PlotSpec::has(Decoration d) const {
  return std::find(decorations.begin(), decorations.end(), d) != decorations.end();
}

const std::vector<PlotSpec>& time_plot_specs() {
  static const std::vector<PlotSpec> specs = {
      {"Angle",
       "angle (deg)",
       "θ",
       "°",
       {{"theta_deg", "θ", QColor(20, 90, 200)},
        {"theta_ref_deg", "θ_d (reference)", QColor(240, 120, 0), Qt::DashLine, true}},
       YRange::stops,
       0.0,
       0.0,
       15.0,
       {},
       4},
      {"Voltage",
       "voltage (V)",
       "V",
       "V",
       {{"voltage_V", "V", QColor(20, 140, 60)}},
       YRange::voltage_limits,
       0.0,
       0.0,
       0.0,
       {Decoration::voltage_limit_lines, Decoration::saturation_zones},
       4},
      {"Temperature",
       "temperature (°C)",
       "T",
       "°C",
       {{"temperature_C", "T", QColor(200, 30, 30)}},
       YRange::temperature,
       0.0,
       0.0,
       0.0,
       {Decoration::transformation_bands, Decoration::safe_temperature_line, Decoration::hot_zones,
        Decoration::stress_zones},
       4},
      {"Martensite fraction",
       "martensite ξ (–)",
       "ξ",
       "",
       {{"martensite", "ξ", QColor(120, 50, 160)}},
       YRange::fixed,
       -0.05,
       1.05,
       0.25,
       {},
       5},
  };
  return specs;
}

double Sample::*curve_member(const CurveSpec& c) {
  const SampleField* f = sample_field(c.field);
  if (!f) throw std::logic_error("plot spec names no sample field: " + std::string(c.field));
  return f->member;
}

namespace {
struct NamedColour {
  QColor colour;
  const char* name;
};
const NamedColour kComparison[] = {{QColor(20, 90, 200), "blue"},
                                   {QColor(210, 40, 40), "red"},
                                   {QColor(30, 150, 70), "green"},
                                   {QColor(140, 70, 190), "purple"}};
}  // namespace

QColor comparison_colour(std::size_t i) { return kComparison[i % std::size(kComparison)].colour; }

QString comparison_colour_name(std::size_t i) {
  return kComparison[i % std::size(kComparison)].name;
}

}  // namespace smarm::ui
