#include "core/metrics.hpp"

#include <algorithm>
#include <cmath>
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
  return m;
}

}  // namespace smarm
