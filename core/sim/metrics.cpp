#include "core/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/base/text.hpp"

namespace smarm {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

MetricsAccumulator::MetricsAccumulator(double from_s)
    : from_s_(from_s), peak_T_(-std::numeric_limits<double>::infinity()), t10_(kNaN), t90_(kNaN) {
  m_.from_s = from_s;
}

void MetricsAccumulator::add(const Sample& s) {
  const bool first = seen_ == 0;
  ++seen_;
  if (first) first_ = s;
  const Sample previous = first ? s : last_;
  last_ = s;

  // The step figures look at the whole run, from its jump.
  if (!first && !not_a_step_ && s.theta_ref_deg != previous.theta_ref_deg) {
    if (jumped_ || std::isnan(s.theta_ref_deg) || std::isnan(previous.theta_ref_deg)) {
      not_a_step_ = true;  // a second change, or no reference
    } else {
      jumped_ = true;
      r0_ = previous.theta_ref_deg;
      r1_ = s.theta_ref_deg;
      t_jump_ = s.t_s;
      settled_at_ = s.t_s;
    }
  }
  if (jumped_ && !not_a_step_) {
    const double progress = (s.theta_deg - r0_) / (r1_ - r0_);
    if (std::isnan(t10_) && progress >= 0.1) t10_ = s.t_s;
    if (std::isnan(t90_) && progress >= 0.9) t90_ = s.t_s;
    past_ = std::max(past_, (r1_ > r0_ ? 1.0 : -1.0) * (s.theta_deg - r1_));
    const bool outside = std::abs(r1_ - s.theta_deg) > kSettlingBand_deg;
    if (!outside && outside_now_) settled_at_ = s.t_s;
    ever_outside_ = ever_outside_ || outside;
    outside_now_ = outside;
  }

  if (s.t_s < from_s_) return;
  // Where the window opens: the cumulative columns there, interpolated from the sample
  // before (none before: the first sample's).
  if (!any_in_window_) {
    any_in_window_ = true;
    if (first || previous.t_s >= from_s_ || s.t_s == from_s_) {
      energy_at_from_ = s.energy_J;
      saturated_at_from_ = s.saturated_time_s;
    } else {
      const double w = (from_s_ - previous.t_s) / (s.t_s - previous.t_s);
      energy_at_from_ = previous.energy_J + w * (s.energy_J - previous.energy_J);
      saturated_at_from_ =
          previous.saturated_time_s + w * (s.saturated_time_s - previous.saturated_time_s);
    }
    extreme_ = s.voltage_V;
  } else {
    // Turns of the applied voltage: moves of more than the threshold against the direction
    // it last moved in (by more than the threshold).
    const double v = s.voltage_V;
    if (direction_ > 0 ? v > extreme_ : direction_ < 0 ? v < extreme_ : false) {
      extreme_ = v;  // further the same way
    } else if (direction_ >= 0 && v < extreme_ - kReversalThreshold_V) {
      reversals_ += direction_ > 0 ? 1 : 0;
      direction_ = -1;
      extreme_ = v;
    } else if (direction_ <= 0 && v > extreme_ + kReversalThreshold_V) {
      reversals_ += direction_ < 0 ? 1 : 0;
      direction_ = 1;
      extreme_ = v;
    }
  }
  ++m_.samples;
  sum_sq_ += s.error_deg * s.error_deg;
  max_abs_ = std::max(max_abs_, std::abs(s.error_deg));
  if (std::isnan(s.error_deg)) max_abs_ = s.error_deg;
  peak_T_ = std::max(peak_T_, s.temperature_C);
  m_.peak_stress_MPa = std::max(m_.peak_stress_MPa, s.stress_MPa);
}

RunMetrics MetricsAccumulator::result() const {
  if (!any_in_window_) {
    throw std::invalid_argument("no samples at or after t = " + num(from_s_) + " s");
  }
  RunMetrics m = m_;
  m.rms_error_deg = std::sqrt(sum_sq_ / static_cast<double>(m.samples));
  m.max_error_deg = std::isnan(m.rms_error_deg) ? m.rms_error_deg : max_abs_;
  m.peak_temperature_C = peak_T_;
  const double t0 = std::max(from_s_, first_.t_s);
  const double t1 = last_.t_s;
  m.energy_J = last_.energy_J - energy_at_from_;
  const double saturated = last_.saturated_time_s - saturated_at_from_;
  m.saturated_fraction = t1 > t0 ? saturated / (t1 - t0) : 0.0;
  m.saturated_time_s = saturated;
  m.voltage_reversals = static_cast<double>(reversals_);
  m.overshoot_deg = m.rise_time_s = m.settling_time_s = kNaN;
  if (jumped_ && !not_a_step_) {
    m.overshoot_deg = past_;
    m.rise_time_s = t90_ - t10_;
    // Settled at the first sample after the last one outside the band (never outside: at
    // the jump); still outside at the end: not settled.
    if (!outside_now_) m.settling_time_s = (ever_outside_ ? settled_at_ : t_jump_) - t_jump_;
  }
  return m;
}

RunMetrics compute_metrics(std::span<const Sample> samples, double from_s) {
  MetricsAccumulator acc(from_s);
  for (const Sample& s : samples) acc.add(s);
  return acc.result();
}

}  // namespace smarm
