#include "core/control/signal.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/base/text.hpp"

namespace smarm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct TypeName {
  SignalType type;
  std::string_view name;
};
constexpr TypeName kTypeNames[] = {
    {SignalType::constant, "constant"}, {SignalType::step, "step"},
    {SignalType::sine, "sine"},         {SignalType::square, "square"},
    {SignalType::triangle, "triangle"}, {SignalType::ramp, "ramp"},
    {SignalType::chirp, "chirp"},       {SignalType::table, "table"}};

// Phase within the period in [0, 1), and the index of the period.
double cycle_phase(double tau, double period) { return tau / period - std::floor(tau / period); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

bool parse_number(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

// Whether a table may go from time a to time b, s: by at least kMinSignalTime_s. The times
// are decimals read into doubles, each within half an ulp of what was written, so two written
// 1 ms apart may differ by a little less (0.009 − 0.008 is 0.000999…9992 in binary). The step
// is measured to the rounding the three numbers carry: a few ulps of the largest.
bool table_step_allowed(double a, double b) {
  const double rounding = 4.0 * std::numeric_limits<double>::epsilon() *
                          std::max({std::abs(a), std::abs(b), kMinSignalTime_s});
  return b - a >= kMinSignalTime_s - rounding;
}

}  // namespace

std::string_view to_string(SignalType t) {
  for (const auto& tn : kTypeNames) {
    if (tn.type == t) return tn.name;
  }
  return "constant";
}

std::optional<SignalType> signal_type_from_string(std::string_view s) {
  for (const auto& tn : kTypeNames) {
    if (tn.name == s) return tn.type;
  }
  return std::nullopt;
}

std::optional<std::string> check(const SignalSpec& s) {
  for (auto [v, name] : {std::pair{s.offset, "offset"},
                         {s.amplitude, "amplitude"},
                         {s.period_s, "period_s"},
                         {s.start_s, "start_s"},
                         {s.rise_time_s, "rise_time_s"},
                         {s.start_frequency_Hz, "start_frequency_Hz"},
                         {s.end_frequency_Hz, "end_frequency_Hz"},
                         {s.sweep_time_s, "sweep_time_s"}}) {
    if (!std::isfinite(v)) return std::string(name) + ": must be a finite number";
  }
  const std::string within = "must be within ±" + num(kMaxSignalValue);
  for (auto [v, name] : {std::pair{s.offset, "offset"}, {s.amplitude, "amplitude"}}) {
    if (std::abs(v) > kMaxSignalValue)
      return std::string(name) + ": " + within + " (got " + num(v) + ")";
  }
  const std::string floor = num(kMinSignalTime_s) + " s";
  switch (s.type) {
    case SignalType::sine:
    case SignalType::square:
    case SignalType::triangle:
      if (!(s.period_s >= kMinSignalTime_s))
        return "period_s: must be at least " + floor + " (got " + num(s.period_s) + ")";
      break;
    case SignalType::ramp:
      if (!(s.rise_time_s >= kMinSignalTime_s))
        return "rise_time_s: must be at least " + floor + " (got " + num(s.rise_time_s) + ")";
      break;
    case SignalType::chirp:
      for (auto [f, name] : {std::pair{s.start_frequency_Hz, "start_frequency_Hz"},
                             {s.end_frequency_Hz, "end_frequency_Hz"}}) {
        if (f < 0.0 || f > kMaxSignalFrequency_Hz)
          return std::string(name) + ": must be in [0, " + num(kMaxSignalFrequency_Hz) +
                 "] Hz (got " + num(f) + ")";
      }
      if (!(s.sweep_time_s >= kMinSignalTime_s))
        return "sweep_time_s: must be at least " + floor + " (got " + num(s.sweep_time_s) + ")";
      break;
    case SignalType::table:
      if (s.points.empty()) return "points: a table needs at least one (time, value) point";
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (!std::isfinite(s.points[i].first) || !std::isfinite(s.points[i].second))
          return "points[" + std::to_string(i) + "]: must be finite numbers";
        if (std::abs(s.points[i].second) > kMaxSignalValue)
          return "points[" + std::to_string(i) + "]: the value " + within + " (got " +
                 num(s.points[i].second) + ")";
        if (i > 0 && !table_step_allowed(s.points[i - 1].first, s.points[i].first))
          return "points[" + std::to_string(i) + "]: times must increase by at least " + floor +
                 " (" + num(s.points[i].first) + " s after " + num(s.points[i - 1].first) + " s)";
      }
      break;
    case SignalType::constant:
    case SignalType::step:
      break;
  }
  return std::nullopt;
}

std::vector<std::pair<double, double>> parse_table_csv(std::string_view text) {
  std::vector<std::pair<double, double>> points;
  int line_no = 0;
  bool seen_data = false;
  // A spreadsheet's "CSV UTF-8" starts with a byte order mark: not part of the first line.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = trim(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const auto comma = line.find(',');
    double t = 0.0;
    double v = 0.0;
    const bool ok = comma != std::string_view::npos && parse_number(line.substr(0, comma), t) &&
                    parse_number(line.substr(comma + 1, line.find(',', comma + 1) - comma - 1), v);
    if (!ok) {
      if (!seen_data && points.empty()) {  // a header line
        seen_data = true;
        continue;
      }
      // The line itself is not quoted: the file may be one the scenario's author had no
      // business showing (docs/model.md §5).
      throw std::runtime_error("line " + std::to_string(line_no) +
                               ": expected 'time_s,value' with two numbers");
    }
    seen_data = true;
    if (!points.empty() && t <= points.back().first) {
      throw std::runtime_error("line " + std::to_string(line_no) + ": time " + num(t) +
                               " s does not increase (previous " + num(points.back().first) +
                               " s)");
    }
    points.emplace_back(t, v);
  }
  if (points.empty()) throw std::runtime_error("no (time, value) rows");
  return points;
}

Signal::Signal(SignalSpec spec, double scale) : spec_(std::move(spec)), scale_(scale) {
  if (auto err = check(spec_)) throw std::invalid_argument(*err);
}

double Signal::chirp_frequency(double tau) const {
  const double T = spec_.sweep_time_s;
  if (tau >= T) return spec_.end_frequency_Hz;
  return spec_.start_frequency_Hz + (spec_.end_frequency_Hz - spec_.start_frequency_Hz) * tau / T;
}

double Signal::chirp_phase(double tau) const {
  // Integral of 2π f over [0, τ]: linear sweep, then constant frequency (phase-continuous).
  const double T = spec_.sweep_time_s;
  const double f0 = spec_.start_frequency_Hz;
  const double f1 = spec_.end_frequency_Hz;
  if (tau <= T) return kTwoPi * (f0 * tau + 0.5 * (f1 - f0) * tau * tau / T);
  return kTwoPi * (0.5 * (f0 + f1) * T + f1 * (tau - T));
}

double Signal::value(double t) const {
  const SignalSpec& s = spec_;
  const double tau = std::max(t - s.start_s, 0.0);
  double v = s.offset;
  switch (s.type) {
    case SignalType::constant:
      break;
    case SignalType::step:
      if (t >= s.start_s) v += s.amplitude;
      break;
    case SignalType::sine:
      v += s.amplitude * std::sin(kTwoPi * tau / s.period_s);
      break;
    case SignalType::square:
      v += s.amplitude * (cycle_phase(tau, s.period_s) < 0.5 ? 1.0 : -1.0);
      break;
    case SignalType::triangle: {
      const double ph = cycle_phase(tau, s.period_s);
      v += s.amplitude * (ph < 0.5 ? -1.0 + 4.0 * ph : 3.0 - 4.0 * ph);
      break;
    }
    case SignalType::ramp:
      v += s.amplitude * std::min(tau / s.rise_time_s, 1.0);
      break;
    case SignalType::chirp:
      v += s.amplitude * std::sin(chirp_phase(tau));
      break;
    case SignalType::table: {
      const auto& p = s.points;
      if (tau <= p.front().first) {
        v += p.front().second;
      } else if (tau >= p.back().first) {
        v += p.back().second;
      } else {
        const auto hi = std::upper_bound(p.begin(), p.end(), tau,
                                         [](double x, const auto& pt) { return x < pt.first; });
        const auto lo = hi - 1;
        const double w = (tau - lo->first) / (hi->first - lo->first);
        v += lo->second + w * (hi->second - lo->second);
      }
      break;
    }
  }
  return v * scale_;
}

double Signal::rate(double t) const {
  const SignalSpec& s = spec_;
  if (t < s.start_s) return 0.0;
  const double tau = t - s.start_s;
  double r = 0.0;
  switch (s.type) {
    case SignalType::constant:
    case SignalType::step:
    case SignalType::square:
      break;
    case SignalType::sine:
      r = s.amplitude * kTwoPi / s.period_s * std::cos(kTwoPi * tau / s.period_s);
      break;
    case SignalType::triangle:
      r = s.amplitude * 4.0 / s.period_s * (cycle_phase(tau, s.period_s) < 0.5 ? 1.0 : -1.0);
      break;
    case SignalType::ramp:
      r = tau < s.rise_time_s ? s.amplitude / s.rise_time_s : 0.0;
      break;
    case SignalType::chirp:
      r = s.amplitude * std::cos(chirp_phase(tau)) * kTwoPi * chirp_frequency(tau);
      break;
    case SignalType::table: {
      const auto& p = s.points;
      if (tau < p.front().first || tau >= p.back().first) break;
      const auto hi = std::upper_bound(p.begin(), p.end(), tau,
                                       [](double x, const auto& pt) { return x < pt.first; });
      const auto lo = hi - 1;
      r = (hi->second - lo->second) / (hi->first - lo->first);
      break;
    }
  }
  return r * scale_;
}

Signal::ValueAndRate Signal::value_and_rate(double t) const {
  const SignalSpec& s = spec_;
  if (s.type != SignalType::sine || t < s.start_s) return {value(t), rate(t)};
  // As value() and rate() compute them: one angle, whose sine and cosine the compiler takes
  // in one call (sincos, which returns sin's and cos's results).
  const double angle = kTwoPi * (t - s.start_s) / s.period_s;
  const double v = s.offset + s.amplitude * std::sin(angle);
  const double r = s.amplitude * kTwoPi / s.period_s * std::cos(angle);
  return {v * scale_, r * scale_};
}

std::optional<double> Signal::next_breakpoint(double t) const {
  const SignalSpec& s = spec_;
  if (s.type == SignalType::constant) return std::nullopt;
  if (t < s.start_s) return s.start_s;
  // Every candidate is checked against t itself, not against τ = t − start_s: the sum
  // start_s + τ need not round back to t, and a breakpoint must lie strictly after t.
  const double tau = t - s.start_s;
  switch (s.type) {
    case SignalType::square:
    case SignalType::triangle: {
      const double half = 0.5 * s.period_s;
      double k = std::floor(tau / half);
      double next = s.start_s + k * half;
      while (next <= t) next = s.start_s + (++k) * half;
      return next;
    }
    case SignalType::ramp: {
      const double end = s.start_s + s.rise_time_s;
      if (end > t) return end;
      return std::nullopt;
    }
    case SignalType::table:
      for (const auto& pt : s.points) {
        if (s.start_s + pt.first > t) return s.start_s + pt.first;
      }
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

}  // namespace smarm
