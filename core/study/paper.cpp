#include "core/study/paper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/control/controller_registry.hpp"
#include "core/sim/metrics.hpp"

namespace smarm {
namespace {

// θ at the sample nearest to V within [t0, t1).
double theta_at_voltage(std::span<const Sample> s, double t0, double t1, double V) {
  const Sample* best = nullptr;
  for (const Sample& x : s) {
    if (x.t_s < t0 || x.t_s >= t1) continue;
    if (!best || std::abs(x.voltage_V - V) < std::abs(best->voltage_V - V)) best = &x;
  }
  return best ? best->theta_deg : std::numeric_limits<double>::quiet_NaN();
}

// T where θ first passes `theta` within [t0, t1).
double temperature_where_theta_passes(std::span<const Sample> s, double t0, double t1,
                                      double theta) {
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i].t_s < t0 || s[i].t_s >= t1) continue;
    if ((s[i - 1].theta_deg - theta) * (s[i].theta_deg - theta) <= 0.0) {
      const double f = (theta - s[i - 1].theta_deg) / (s[i].theta_deg - s[i - 1].theta_deg);
      return s[i - 1].temperature_C + f * (s[i].temperature_C - s[i - 1].temperature_C);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double theta_at(std::span<const Sample> s, double t) {
  const auto it =
      std::lower_bound(s.begin(), s.end(), t, [](const Sample& a, double x) { return a.t_s < x; });
  return it == s.end() ? s.back().theta_deg : it->theta_deg;
}

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

HysteresisFigures measure_hysteresis(std::span<const Sample> s, const Scenario& sc) {
  const SignalSpec& v = sc.controller.voltage;
  if (!find_controller_kind(sc.controller.type)->has_program || s.empty() ||
      !(v.type == SignalType::triangle || v.type == SignalType::sine)) {
    throw std::invalid_argument("the hysteresis figures need an open-loop periodic program");
  }
  const double P = v.period_s;
  const int cycles = static_cast<int>(std::floor((s.back().t_s - v.start_s) / P + 1e-9));
  if (cycles < 3) throw std::invalid_argument("the hysteresis figures need 3 cycles or more");
  HysteresisFigures h;
  h.cycles = cycles;
  h.voltage_min_V = std::numeric_limits<double>::infinity();
  h.voltage_max_V = -std::numeric_limits<double>::infinity();
  for (const Sample& x : s) {
    h.voltage_min_V = std::min(h.voltage_min_V, x.voltage_V);
    h.voltage_max_V = std::max(h.voltage_max_V, x.voltage_V);
  }
  // The third cycle: the loop the model repeats (the first is not closed, eq. 9).
  const double t0 = v.start_s + 2 * P;
  const double up = theta_at_voltage(s, t0, t0 + P / 2, h.at_voltage_V);
  const double down = theta_at_voltage(s, t0 + P / 2, t0 + P, h.at_voltage_V);
  h.loop_width_deg = down - up;
  h.rise_temperature_C = temperature_where_theta_passes(s, t0, t0 + P / 2, 30.0);
  h.fall_temperature_C = temperature_where_theta_passes(s, t0 + P / 2, t0 + P, 30.0);
  h.first_cycle_offset_deg = theta_at(s, v.start_s + P) - theta_at(s, v.start_s);
  const double last = v.start_s + (cycles - 1) * P;
  h.last_cycle_closure_deg = std::abs(theta_at(s, last + P) - theta_at(s, last));
  return h;
}

TrackingFigures measure_tracking(std::span<const Sample> s, const Scenario& sc) {
  TrackingFigures t;
  t.from_s = std::min(120.0, sc.duration_s / 2.0);
  const RunMetrics m = compute_metrics(s, t.from_s);
  t.rms_error_deg = m.rms_error_deg;
  t.max_error_deg = m.max_error_deg;
  t.voltage_min_V = std::numeric_limits<double>::infinity();
  t.voltage_max_V = -std::numeric_limits<double>::infinity();
  bool startup = true;
  for (const Sample& x : s) {
    t.voltage_min_V = std::min(t.voltage_min_V, x.voltage_V);
    t.voltage_max_V = std::max(t.voltage_max_V, x.voltage_V);
    if (startup && x.voltage_V >= sc.actuator.v_max_V) {
      t.startup_saturated_s = x.t_s;
    } else if (x.t_s > 0.0) {
      startup = false;
    }
    if (x.t_s < 60.0) t.peak_temperature_C = std::max(t.peak_temperature_C, x.temperature_C);
  }
  t.saturated_fraction = compute_metrics(s, 0.0).saturated_fraction;
  return t;
}

nlohmann::json to_json(const HysteresisFigures& h) {
  return {{"voltage_min_V", number(h.voltage_min_V)},
          {"voltage_max_V", number(h.voltage_max_V)},
          {"at_voltage_V", h.at_voltage_V},
          {"loop_width_deg", number(h.loop_width_deg)},
          {"rise_temperature_C", number(h.rise_temperature_C)},
          {"fall_temperature_C", number(h.fall_temperature_C)},
          {"first_cycle_offset_deg", number(h.first_cycle_offset_deg)},
          {"last_cycle_closure_deg", number(h.last_cycle_closure_deg)},
          {"cycles", h.cycles}};
}

nlohmann::json to_json(const TrackingFigures& t) {
  return {{"metrics_from_s", t.from_s},
          {"rms_error_deg", number(t.rms_error_deg)},
          {"max_error_deg", number(t.max_error_deg)},
          {"voltage_min_V", number(t.voltage_min_V)},
          {"voltage_max_V", number(t.voltage_max_V)},
          {"startup_saturated_s", t.startup_saturated_s},
          {"saturated_fraction", number(t.saturated_fraction)},
          {"startup_peak_temperature_C", number(t.peak_temperature_C)}};
}

}  // namespace smarm
