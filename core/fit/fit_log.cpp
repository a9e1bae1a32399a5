#include "core/fit/fit_log.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/text.hpp"
#include "core/sim/sample.hpp"

namespace smarm {
namespace {

double column_value(const Sample& s, const std::string& column) {
  return s.*sample_field(column)->member;
}

[[noreturn]] void refuse(const std::string& source, long line, const std::string& what) {
  throw FitError(source + ": line " + std::to_string(line) + ": " + what);
}

std::string list_of(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

const std::vector<std::string>& fittable_columns() {
  static const std::vector<std::string> columns{"theta_deg", "temperature_C", "stress_MPa",
                                                "martensite", "omega_deg_s"};
  return columns;
}

FitData fit_data(const CsvLog& log, std::vector<FitOutput> outputs, const std::string& source,
                 double from_s, double to_s) {
  if (!log.has_column("voltage_V")) {
    throw FitError(source +
                   ": no 'voltage_V' column: the fit drives the plant with the log's "
                   "voltage");
  }
  const auto& allowed = fittable_columns();
  if (outputs.empty()) {
    for (const auto& c : allowed) {
      if (log.has_column(c)) outputs.push_back({c});
    }
  }
  for (const auto& o : outputs) {
    if (std::find(allowed.begin(), allowed.end(), o.column) == allowed.end()) {
      throw FitError("--fit-to: '" + excerpt(o.column) + "' is not an output a fit compares (" +
                     list_of(allowed) + ")");
    }
    if (!log.has_column(o.column)) {
      throw FitError(source + ": no '" + o.column + "' column to fit to");
    }
    if (!std::isnan(o.sigma) && !(o.sigma > 0.0 && std::isfinite(o.sigma))) {
      throw FitError("--fit-to: the noise of " + o.column + " must be a positive number");
    }
  }
  if (!(from_s < to_s)) throw FitError("--from must be before --to");

  FitData d;
  d.outputs = outputs;
  d.measured.resize(outputs.size());
  const auto& rows = log.samples;
  const auto line = [&](std::size_t i) { return i < log.lines.size() ? log.lines[i] : 0L; };
  if (rows.empty()) throw FitError(source + ": no data rows");
  d.t0_s = rows.front().t_s;
  bool started = false;
  for (std::size_t i = 0; i < rows.size() && rows[i].t_s <= to_s; ++i) {
    const Sample& s = rows[i];
    if (!std::isfinite(s.voltage_V)) refuse(source, line(i), "voltage_V is not a number");
    if (i > 0 && s.t_s - rows[i - 1].t_s < kMinSignalTime_s) {
      refuse(source, line(i), "t_s steps by less than 1 ms from the row before");
    }
    const bool in_window = s.t_s >= from_s;
    if (in_window && !started) {
      d.first = d.t_s.size();
      started = true;
    }
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      const double v = column_value(s, outputs[k].column);
      if (in_window && !std::isfinite(v)) {
        refuse(source, line(i), outputs[k].column + " is not a number");
      }
      d.measured[k].push_back(v);
    }
    d.t_s.push_back(s.t_s - d.t0_s);
    d.voltage_V.push_back(s.voltage_V);
  }
  if (!started || d.window_size() < kMinFitSamples) {
    throw FitError(source + ": " + std::to_string(started ? d.window_size() : 0) +
                   " samples in the window: a fit needs at least " +
                   std::to_string(kMinFitSamples));
  }
  return d;
}

SignalSpec voltage_program(const FitData& data, double tolerance_V) {
  SignalSpec spec;
  spec.type = SignalType::table;
  const auto& t = data.t_s;
  const auto& v = data.voltage_V;
  const std::size_t n = t.size();
  spec.points.emplace_back(t[0], v[0]);
  // The swing door: from the last corner, the slopes that keep every point since within the
  // tolerance narrow to an interval; a point outside it makes the one before it a corner.
  std::size_t anchor = 0;
  double lo = -INFINITY, hi = INFINITY;
  for (std::size_t j = 1; j < n; ++j) {
    const double dt = t[j] - t[anchor];
    const double slope = (v[j] - v[anchor]) / dt;
    if (j > anchor + 1 && (slope < lo || slope > hi)) {
      anchor = j - 1;
      spec.points.emplace_back(t[anchor], v[anchor]);
      lo = -INFINITY;
      hi = INFINITY;
      const double dt2 = t[j] - t[anchor];
      lo = std::max(lo, (v[j] - tolerance_V - v[anchor]) / dt2);
      hi = std::min(hi, (v[j] + tolerance_V - v[anchor]) / dt2);
      continue;
    }
    lo = std::max(lo, (v[j] - tolerance_V - v[anchor]) / dt);
    hi = std::min(hi, (v[j] + tolerance_V - v[anchor]) / dt);
  }
  if (n > 1) spec.points.emplace_back(t[n - 1], v[n - 1]);
  return spec;
}

}  // namespace smarm
