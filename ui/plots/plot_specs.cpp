#include "ui/plots/plot_specs.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "core/scenario/scenario.hpp"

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

QColor mark_colour(Mark m) {
  switch (m) {
    case Mark::austenite_band:
      return QColor(255, 140, 40, 90);
    case Mark::martensite_band:
      return QColor(60, 120, 255, 80);
    case Mark::austenite_lines:
      return QColor(230, 120, 20);
    case Mark::martensite_lines:
      return QColor(40, 90, 220);
    case Mark::saturation_zone:
      return QColor(230, 60, 60, 45);
    case Mark::hot_zone:
      return QColor(255, 0, 0, 40);
    case Mark::stress_zone:
      return QColor(150, 0, 200, 35);
    case Mark::safe_temperature:
      return QColor(200, 0, 0);
    case Mark::voltage_limits:
      return QColor(110, 110, 110);
    case Mark::near_grazing:  // amber, as the Compare tab marks a sensitive run
      return QColor(230, 160, 0);
  }
  return Qt::black;
}

namespace {
struct NamedColour {
  QColor colour;
  const char* name;
};
// Okabe and Ito, "Color Universal Design" (2008): told apart under every common colour
// blindness. Their orange, vermilion, yellow and sky blue are left out: the first two are
// the reference's and the austenite marks' hue, yellow does not read on white, sky blue is
// the martensite band's.
const NamedColour kComparison[] = {{QColor(0, 114, 178), "blue"},
                                   {QColor(0, 158, 115), "green"},
                                   {QColor(204, 121, 167), "pink"},
                                   {QColor(0, 0, 0), "black"}};
static_assert(std::size(kComparison) == static_cast<std::size_t>(kCompareColours));

const NamedColour& named(int slot) {
  return kComparison[static_cast<std::size_t>(slot) % std::size(kComparison)];
}
}  // namespace

QColor comparison_colour(int slot) { return named(slot).colour; }

QString comparison_colour_name(int slot) { return named(slot).name; }

}  // namespace smarm::ui
