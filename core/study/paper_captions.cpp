#include "core/study/paper_captions.hpp"

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"

namespace smarm {

std::string hysteresis_caption(const HysteresisFigures& h) {
  return "Paper: the arm's open-loop input–output behaviour is a hysteresis loop. This model, V "
         "a triangle " +
         fixed(h.voltage_min_V, 1) + " → " + fixed(h.voltage_max_V, 1) + " V, " +
         std::to_string(h.cycles) +
         " cycles (light to dark, as the legend numbers them): θ passes 30° at T = " +
         fixed(h.rise_temperature_C, 0) + " °C heating and " + fixed(h.fall_temperature_C, 0) +
         " °C cooling; at " + fixed(h.at_voltage_V, 1) + " V the cooling branch is " +
         fixed(h.loop_width_deg, 1) +
         "° above the heating one (third cycle). The rate form of eq. (9) leaves the first "
         "cycle " +
         fixed(h.first_cycle_offset_deg, 1) + "° up; the last cycle closes to within " +
         fixed(h.last_cycle_closure_deg, 2) + "°.";
}

std::string tracking_caption(const TrackingFigures& t) {
  return "Paper: the adaptive controller compensates the unknown hysteresis and tracks the sine "
         "θ_d = 30° + 15° sin(2π t / 60 s) satisfactorily. This model: RMS error " +
         fixed(t.rms_error_deg, 2) + "°, peak " + fixed(t.max_error_deg, 2) + "° over t ≥ " +
         fixed(t.from_s, 0) +
         " s (reference implementation: about 1.0° and 3.3°). The start-up is violent: in the "
         "first " +
         fixed(t.startup_s, 0) + " s the wire reaches " + fixed(t.peak_temperature_C, 0) + " °C.";
}

std::string voltage_caption(const VoltageFigures& v) {
  return "Paper: the control voltage is restricted to " + fixed(v.v_min_limit_V, 0) + "–" +
         fixed(v.v_max_limit_V, 0) +
         " V to avoid overheating the wire, which adds a saturation nonlinearity. This model: V "
         "from " +
         fixed(v.voltage_min_V, 2) + " to " + fixed(v.voltage_max_V, 2) + " V, at a limit " +
         fixed(100.0 * v.saturated_fraction, 1) + " % of the run (red spans); in the first " +
         fixed(v.startup_s, 0) + " s it is held at " + fixed(v.v_max_limit_V, 0) + " V for " +
         fixed(v.startup_at_max_s, 1) + " s and at " + fixed(v.v_min_limit_V, 0) + " V for " +
         fixed(v.startup_at_min_s, 1) + " s.";
}

std::vector<PaperFigure> paper_figures(const HysteresisFigures& h, const TrackingFigures& t,
                                       const VoltageFigures& v) {
  PaperFigure fig4{kPaperFigureNames[0], PaperRun::hysteresis, {}};
  fig4.request.layout = FigureLayout::xy;
  fig4.request.title = "Fig. 4: open-loop hysteresis of the arm (preset paper-hysteresis)";
  fig4.request.caption = hysteresis_caption(h);
  PaperFigure fig5{kPaperFigureNames[1], PaperRun::tracking, {}};
  fig5.request.only_time_plot = 0;
  fig5.request.title =
      "Fig. 5: joint angle tracking (preset paper-tracking, K = 10, α = 2, Γ = 0.2)";
  fig5.request.caption = tracking_caption(t);
  PaperFigure fig6{kPaperFigureNames[2], PaperRun::tracking, {}};
  fig6.request.only_time_plot = 1;
  fig6.request.title = "Fig. 6: control input (preset paper-tracking)";
  fig6.request.caption = voltage_caption(v);
  return {fig4, fig5, fig6};
}

nlohmann::json paper_summary(const HysteresisFigures& h, const TrackingFigures& t,
                             const VoltageFigures& v) {
  return {{std::string(kPaperFigureNames[0]), to_json(h)},
          {std::string(kPaperFigureNames[1]), to_json(t)},
          {std::string(kPaperFigureNames[2]), to_json(v)}};
}

}  // namespace smarm
