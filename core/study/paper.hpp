// The paper's experiments measured (docs/paper.md): the numbers `smarm paper` puts in its
// figures' captions and in summary.json, computed from the runs of the presets
// paper-hysteresis (Fig. 4) and paper-tracking (Figs 5–6), each figure its own numbers.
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

/// Fig. 5: the tracking run's angle.
struct TrackingFigures {
  double from_s = 120.0;  ///< The second half, where the errors are measured.
  double rms_error_deg = 0.0;
  double max_error_deg = 0.0;
  double startup_s = 60.0;          ///< The start-up: the sine's first period, from t = 0.
  double peak_temperature_C = 0.0;  ///< The wire's peak in the start-up.
};

/// Fig. 6: the tracking run's voltage.
struct VoltageFigures {
  double v_min_limit_V = 0.0;  ///< The actuator's limits.
  double v_max_limit_V = 10.0;
  double voltage_min_V = 0.0;  ///< The range V covers over the whole run.
  double voltage_max_V = 0.0;
  double saturated_fraction = 0.0;  ///< Of the whole run with the command beyond a limit.
  double startup_s = 60.0;          ///< The start-up: the sine's first period, from t = 0.
  /// Time in the start-up with V held at V_max (the command above it), s, and at V_min.
  double startup_at_max_s = 0.0;
  double startup_at_min_s = 0.0;
};

/// Throws std::invalid_argument when the run is not a periodic loop of at least 3 cycles.
HysteresisFigures measure_hysteresis(std::span<const Sample> samples, const Scenario& s);
TrackingFigures measure_tracking(std::span<const Sample> samples, const Scenario& s);
/// The time at each limit is the logged saturated time (Sample::saturated_time_s, integrated
/// with the run), each increment given to the limit nearer the voltage then.
VoltageFigures measure_voltage(std::span<const Sample> samples, const Scenario& s);

nlohmann::json to_json(const HysteresisFigures& h);
nlohmann::json to_json(const TrackingFigures& t);
nlohmann::json to_json(const VoltageFigures& v);

}  // namespace smarm
