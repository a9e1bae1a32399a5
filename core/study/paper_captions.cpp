#include "core/study/paper_captions.hpp"

#include <cstdio>

namespace smarm {
namespace {

// A number with a fixed count of decimals, as a caption quotes it.
std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string hysteresis_caption(const HysteresisFigures& h) {
  return "Paper: the arm's open-loop input-output behaviour is a hysteresis loop. This model, V "
         "a triangle " +
         fixed(h.voltage_min_V, 1) + " -> " + fixed(h.voltage_max_V, 1) + " V, " +
         std::to_string(h.cycles) +
         " cycles (light to dark): theta passes 30 deg at T = " + fixed(h.rise_temperature_C, 0) +
         " °C heating and " + fixed(h.fall_temperature_C, 0) + " °C cooling; at " +
         fixed(h.at_voltage_V, 1) + " V the cooling branch is " + fixed(h.loop_width_deg, 1) +
         " deg above the heating one (third cycle). The rate form of eq. (9) leaves the first "
         "cycle " +
         fixed(h.first_cycle_offset_deg, 1) + " deg up; the last cycle closes to within " +
         fixed(h.last_cycle_closure_deg, 2) + " deg.";
}

std::string tracking_caption(const TrackingFigures& t) {
  return "Paper: the adaptive controller compensates the unknown hysteresis and tracks the sine "
         "30 + 15 sin(2 pi t / 60 s) deg satisfactorily. This model: RMS error " +
         fixed(t.rms_error_deg, 2) + " deg, peak " + fixed(t.max_error_deg, 2) +
         " deg over t >= " + fixed(t.from_s, 0) +
         " s (reference implementation: about 1.0 and 3.3 deg). The start-up is violent: V sits "
         "at its limit for " +
         fixed(t.startup_saturated_s, 2) + " s and the wire reaches " +
         fixed(t.peak_temperature_C, 0) + " °C.";
}

std::string voltage_caption(const TrackingFigures& t) {
  return "Paper: the control voltage is restricted to 0-10 V to avoid overheating the wire, which "
         "adds a saturation nonlinearity. This model: V from " +
         fixed(t.voltage_min_V, 2) + " to " + fixed(t.voltage_max_V, 2) + " V, at a limit " +
         fixed(100.0 * t.saturated_fraction, 1) + " % of the run (red spans).";
}

std::vector<PaperFigure> paper_figures(const HysteresisFigures& h, const TrackingFigures& t) {
  PaperFigure fig4{kPaperFigureNames[0], PaperRun::hysteresis, {}};
  fig4.request.layout = FigureLayout::xy;
  fig4.request.title = "Fig. 4: open-loop hysteresis of the arm (preset paper-hysteresis)";
  fig4.request.caption = hysteresis_caption(h);
  PaperFigure fig5{kPaperFigureNames[1], PaperRun::tracking, {}};
  fig5.request.only_time_plot = 0;
  fig5.request.title =
      "Fig. 5: joint angle tracking (preset paper-tracking, K = 10, alpha = 2, Gamma = 0.2)";
  fig5.request.caption = tracking_caption(t);
  PaperFigure fig6{kPaperFigureNames[2], PaperRun::tracking, {}};
  fig6.request.only_time_plot = 1;
  fig6.request.title = "Fig. 6: control input (preset paper-tracking)";
  fig6.request.caption = voltage_caption(t);
  return {fig4, fig5, fig6};
}

}  // namespace smarm
