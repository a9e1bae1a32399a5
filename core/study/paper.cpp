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
  t.startup_s = std::min(t.startup_s, sc.duration_s);
  const RunMetrics m = compute_metrics(s, t.from_s);
  t.rms_error_deg = m.rms_error_deg;
  t.max_error_deg = m.max_error_deg;
  for (const Sample& x : s) {
    if (x.t_s < t.startup_s) t.peak_temperature_C = std::max(t.peak_temperature_C, x.temperature_C);
  }
  return t;
}

VoltageFigures measure_voltage(std::span<const Sample> s, const Scenario& sc) {
  VoltageFigures v;
  v.v_min_limit_V = sc.actuator.v_min_V;
  v.v_max_limit_V = sc.actuator.v_max_V;
  v.startup_s = std::min(v.startup_s, sc.duration_s);
  v.voltage_min_V = std::numeric_limits<double>::infinity();
  v.voltage_max_V = -std::numeric_limits<double>::infinity();
  for (const Sample& x : s) {
    v.voltage_min_V = std::min(v.voltage_min_V, x.voltage_V);
    v.voltage_max_V = std::max(v.voltage_max_V, x.voltage_V);
  }
  const double middle_V = 0.5 * (v.v_min_limit_V + v.v_max_limit_V);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const Sample& a = s[i - 1];
    const Sample& b = s[i];
    if (a.t_s >= v.startup_s) break;
    // The part of this step inside the start-up.
    const double share = std::clamp((v.startup_s - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
    const double saturated = share * (b.saturated_time_s - a.saturated_time_s);
    if (0.5 * (a.voltage_V + b.voltage_V) > middle_V) {
      v.startup_at_max_s += saturated;
    } else {
      v.startup_at_min_s += saturated;
    }
  }
  v.saturated_fraction = s.empty() ? 0.0 : compute_metrics(s, 0.0).saturated_fraction;
  return v;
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
          {"startup_s", t.startup_s},
          {"startup_peak_temperature_C", number(t.peak_temperature_C)}};
}

nlohmann::json to_json(const VoltageFigures& v) {
  return {{"v_min_limit_V", v.v_min_limit_V},
          {"v_max_limit_V", v.v_max_limit_V},
          {"voltage_min_V", number(v.voltage_min_V)},
          {"voltage_max_V", number(v.voltage_max_V)},
          {"saturated_fraction", number(v.saturated_fraction)},
          {"startup_s", v.startup_s},
          {"startup_at_max_s", number(v.startup_at_max_s)},
          {"startup_at_min_s", number(v.startup_at_min_s)}};
}

}  // namespace smarm
