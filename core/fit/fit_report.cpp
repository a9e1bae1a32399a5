#include "core/fit/fit_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"
#include "core/sim/sample.hpp"

namespace smarm {
namespace {

std::string format(const char* fmt, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

std::string pad(std::string s, std::size_t width) {
  // Pads by characters as shown (UTF-8 continuation bytes take no column).
  std::size_t shown = 0;
  for (const unsigned char c : s) shown += (c & 0xC0) != 0x80;
  if (shown < width) s.append(width - shown, ' ');
  return s;
}

std::string unit_of(const std::string& column) {
  const SampleField* f = sample_field(column);
  return f ? std::string(f->unit) : std::string();
}

}  // namespace

std::string value_with_interval(const FitEstimate& e) {
  if (!e.identified) return num(e.value) + " (not identified)";
  // Two significant digits of the interval, and the value to the same place.
  const int place = static_cast<int>(std::floor(std::log10(e.half_width_95))) - 1;
  const int decimals = std::max(0, -place);
  const std::string fmt = "%." + std::to_string(decimals) + "f";
  return format(fmt.c_str(), e.value) + " ± " + format(fmt.c_str(), e.half_width_95);
}

std::string fit_report_text(const FitProblem& problem, const FitResult& r,
                            const std::string& log_name) {
  const FitData& d = problem.data();
  std::string out = "fit of " + log_name + ": " + std::to_string(r.estimates.size()) +
                    " parameter(s) to " + std::to_string(d.window_size()) + " samples, " +
                    num(d.t_s[d.first] + d.t0_s) + " … " + num(d.t_s.back() + d.t0_s) + " s\n";
  out += "  parameter (95 % interval)\n";
  for (const auto& e : r.estimates) {
    out += "    " + pad(e.key, 28) + pad(value_with_interval(e) + " " + e.unit, 34) + "range " +
           num(e.lo) + " … " + num(e.hi) + (e.interval_method == "profile" ? "  (profile)" : "") +
           "\n";
  }
  out += "  output: residual RMS (noise used)\n";
  for (const auto& o : r.outputs) {
    const std::string u = unit_of(o.column);
    out += "    " + pad(o.column, 16) + pad(format("%.4g", o.rms_residual) + " " + u, 16) +
           "noise " + format("%.4g", o.sigma) + (o.sigma_given ? " (given)" : " (estimated)") +
           ", at the scenario's values " + format("%.4g", o.rms_at_start) + "\n";
  }
  if (r.estimates.size() > 1) {
    out += "  correlation\n";
    for (std::size_t a = 0; a < r.estimates.size(); ++a) {
      out += "    " + pad(r.estimates[a].key, 28);
      for (std::size_t b = 0; b <= a; ++b) {
        const double c = r.correlation[a][b];
        out += std::isfinite(c) ? format("%7.3f", c) : "      -";
      }
      out += "\n";
    }
  }
  for (const auto& w : r.warnings) out += "  warning: " + w + "\n";
  out += "  " + std::to_string(r.simulations) + " runs (" + std::to_string(r.starts) + " starts, " +
         std::to_string(r.iterations) + " iterations), " + format("%.1f", r.wall_s) +
         " s; Ceres: " + r.termination + "\n";
  return out;
}

nlohmann::json fit_report_json(const FitProblem& problem, const FitResult& r,
                               const std::string& log_name) {
  const FitData& d = problem.data();
  nlohmann::json j;
  j["log"] = log_name;
  j["samples"] = d.window_size();
  j["from_s"] = d.t_s[d.first] + d.t0_s;
  j["to_s"] = d.t_s.back() + d.t0_s;
  auto& params = j["parameters"] = nlohmann::json::array();
  for (const auto& e : r.estimates) {
    params.push_back({{"key", e.key},
                      {"value", e.value},
                      {"unit", e.unit},
                      {"half_width_95", number_or_null(e.half_width_95)},
                      {"interval", e.interval_method},
                      {"identified", e.identified},
                      {"at_bound", e.at_bound},
                      {"lo", e.lo},
                      {"hi", e.hi}});
  }
  auto& outs = j["outputs"] = nlohmann::json::array();
  for (const auto& o : r.outputs) {
    outs.push_back({{"column", o.column},
                    {"rms_residual", o.rms_residual},
                    {"sigma", o.sigma},
                    {"sigma_given", o.sigma_given},
                    {"rms_at_start", number_or_null(o.rms_at_start)}});
  }
  auto& corr = j["correlation"] = nlohmann::json::array();
  for (const auto& row : r.correlation) {
    auto& jr = corr.emplace_back(nlohmann::json::array());
    for (const double c : row) jr.push_back(number_or_null(c));
  }
  j["warnings"] = r.warnings;
  j["simulations"] = r.simulations;
  j["starts"] = r.starts;
  j["iterations"] = r.iterations;
  j["termination"] = r.termination;
  j["wall_s"] = r.wall_s;
  j["cost"] = r.cost;
  return j;
}

}  // namespace smarm
