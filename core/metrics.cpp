#include "core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/text.hpp"

namespace smarm {
namespace {

// Linear interpolation of a cumulative column at time t (the samples are time-ordered).
template <typename Field>
double cumulative_at(std::span<const Sample> s, double t, Field field) {
  if (t <= s.front().t_s) return field(s.front());
  const auto hi =
      std::lower_bound(s.begin(), s.end(), t, [](const Sample& a, double x) { return a.t_s < x; });
  if (hi == s.end()) return field(s.back());
  if (hi->t_s == t || hi == s.begin()) return field(*hi);
  const auto lo = hi - 1;
  const double w = (t - lo->t_s) / (hi->t_s - lo->t_s);
  return field(*lo) + w * (field(*hi) - field(*lo));
}

// Turns of the applied voltage: moves of more than `threshold` against the direction it
// last moved in (by more than `threshold`).
long reversals(std::span<const Sample> s, double from_s, double threshold) {
  long count = 0;
  int direction = 0;   // +1 rising, −1 falling, 0 not moved yet
  double extreme = 0;  // the furthest value in the present direction (the start value at 0)
  bool started = false;
  for (const Sample& x : s) {
    if (x.t_s < from_s) continue;
    const double v = x.voltage_V;
    if (!started) {
      extreme = v;
      started = true;
    } else if (direction > 0 ? v > extreme : direction < 0 ? v < extreme : false) {
      extreme = v;  // further the same way
    } else if (direction >= 0 && v < extreme - threshold) {
      count += direction > 0 ? 1 : 0;
      direction = -1;
      extreme = v;
    } else if (direction <= 0 && v > extreme + threshold) {
      count += direction < 0 ? 1 : 0;
      direction = 1;
      extreme = v;
    }
  }
  return count;
}

struct StepFigures {
  double overshoot_deg = std::numeric_limits<double>::quiet_NaN();
  double rise_time_s = std::numeric_limits<double>::quiet_NaN();
  double settling_time_s = std::numeric_limits<double>::quiet_NaN();
};

// The figures of a step response, when θ_d takes two values with one jump between them.
StepFigures step_figures(std::span<const Sample> s) {
  StepFigures f;
  std::size_t jump = 0;  // the first sample after the jump
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i].theta_ref_deg == s[i - 1].theta_ref_deg) continue;
    if (jump != 0 || std::isnan(s[i].theta_ref_deg) || std::isnan(s[i - 1].theta_ref_deg)) {
      return f;  // a second change, or no reference: not a step
    }
    jump = i;
  }
  if (jump == 0) return f;
  const double r0 = s[jump - 1].theta_ref_deg;
  const double r1 = s[jump].theta_ref_deg;
  const double sign = r1 > r0 ? 1.0 : -1.0;
  const double t_jump = s[jump].t_s;
  double past = 0.0;
  double t10 = std::numeric_limits<double>::quiet_NaN();
  double t90 = t10;
  double left_band = t_jump;  // the last time |e| was outside the band
  bool ever_outside = false;
  bool outside_at_end = false;
  for (std::size_t i = jump; i < s.size(); ++i) {
    const double progress = (s[i].theta_deg - r0) / (r1 - r0);
    if (std::isnan(t10) && progress >= 0.1) t10 = s[i].t_s;
    if (std::isnan(t90) && progress >= 0.9) t90 = s[i].t_s;
    past = std::max(past, sign * (s[i].theta_deg - r1));
    const bool outside = std::abs(r1 - s[i].theta_deg) > kSettlingBand_deg;
    if (outside) left_band = s[i].t_s;
    ever_outside = ever_outside || outside;
    outside_at_end = outside;
  }
  f.overshoot_deg = past;
  f.rise_time_s = t90 - t10;
  // Settled at the first sample after the last one outside the band.
  if (!outside_at_end) {
    const auto after = std::upper_bound(s.begin() + static_cast<long>(jump), s.end(), left_band,
                                        [](double t, const Sample& x) { return t < x.t_s; });
    f.settling_time_s = (ever_outside ? after->t_s : t_jump) - t_jump;
  }
  return f;
}

}  // namespace

RunMetrics compute_metrics(std::span<const Sample> samples, double from_s) {
  if (samples.empty() || samples.back().t_s < from_s) {
    throw std::invalid_argument("no samples at or after t = " + num(from_s) + " s");
  }
  RunMetrics m;
  m.from_s = from_s;
  double sum_sq = 0.0;
  double max_abs = 0.0;
  double peak_T = -std::numeric_limits<double>::infinity();
  for (const Sample& s : samples) {
    if (s.t_s < from_s) continue;
    ++m.samples;
    sum_sq += s.error_deg * s.error_deg;
    max_abs = std::max(max_abs, std::abs(s.error_deg));
    if (std::isnan(s.error_deg)) max_abs = s.error_deg;
    peak_T = std::max(peak_T, s.temperature_C);
    m.peak_stress_MPa = std::max(m.peak_stress_MPa, s.stress_MPa);
  }
  m.rms_error_deg = std::sqrt(sum_sq / static_cast<double>(m.samples));
  m.max_error_deg = std::isnan(m.rms_error_deg) ? m.rms_error_deg : max_abs;
  m.peak_temperature_C = peak_T;
  const double t0 = std::max(from_s, samples.front().t_s);
  const double t1 = samples.back().t_s;
  m.energy_J = samples.back().energy_J -
               cumulative_at(samples, t0, [](const Sample& s) { return s.energy_J; });
  const double saturated =
      samples.back().saturated_time_s -
      cumulative_at(samples, t0, [](const Sample& s) { return s.saturated_time_s; });
  m.saturated_fraction = t1 > t0 ? saturated / (t1 - t0) : 0.0;
  m.saturated_time_s = saturated;
  m.voltage_reversals = static_cast<double>(reversals(samples, from_s, kReversalThreshold_V));
  const StepFigures step = step_figures(samples);
  m.overshoot_deg = step.overshoot_deg;
  m.rise_time_s = step.rise_time_s;
  m.settling_time_s = step.settling_time_s;
  return m;
}

}  // namespace smarm
