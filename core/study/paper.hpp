// The paper's experiments measured (docs/paper.md): the numbers `smarm paper` puts in its
// figures' captions and in summary.json, computed from the runs of the presets
// paper-hysteresis (Fig. 4) and paper-tracking (Figs 5–6).
#pragma once

#include <span>

#include <nlohmann/json_fwd.hpp>

#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

/// Fig. 4: the open-loop loop of θ against V.
struct HysteresisFigures {
  double voltage_min_V = 0.0;  ///< The loop's voltage range (the run's).
  double voltage_max_V = 0.0;
  double at_voltage_V = 2.8;            ///< Where the loop's width is measured.
  double loop_width_deg = 0.0;          ///< θ cooling − θ heating there, in the third cycle.
  double rise_temperature_C = 0.0;      ///< T where θ passes 30° heating (third cycle).
  double fall_temperature_C = 0.0;      ///< … and cooling.
  double first_cycle_offset_deg = 0.0;  ///< θ at the end of the first cycle (it started at 0).
  double last_cycle_closure_deg = 0.0;  ///< |θ at the end − θ at the start| of the last cycle.
  int cycles = 0;
};

/// Figs 5–6: the tracking run.
struct TrackingFigures {
  double from_s = 120.0;  ///< The second half, where the figures are measured.
  double rms_error_deg = 0.0;
  double max_error_deg = 0.0;
  double voltage_min_V = 0.0;  ///< Over the whole run.
  double voltage_max_V = 0.0;
  double startup_saturated_s = 0.0;  ///< How long V sits at its upper limit from t = 0.
  double saturated_fraction = 0.0;   ///< Of the whole run.
  double peak_temperature_C = 0.0;   ///< Of the start-up (t < 60 s).
};

/// Throws std::invalid_argument when the run is not a periodic loop of at least 3 cycles.
HysteresisFigures measure_hysteresis(std::span<const Sample> samples, const Scenario& s);
TrackingFigures measure_tracking(std::span<const Sample> samples, const Scenario& s);

nlohmann::json to_json(const HysteresisFigures& h);
nlohmann::json to_json(const TrackingFigures& t);

}  // namespace smarm
