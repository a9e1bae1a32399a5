#include "core/study/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"

namespace smarm {
namespace {

// The text summary names the first few grazings' times (the JSON lists them all).
constexpr std::size_t kGrazingTimesShown = 8;

}  // namespace

void set_solver_figures(RunMetrics& metrics, const SolverStats& stats) {
  metrics.solver_steps = static_cast<double>(stats.steps);
  metrics.solver_events = static_cast<double>(stats.events);
}

RunSummary summarize(const Scenario& scenario, std::span<const Sample> samples,
                     double metrics_from_s, const SolverStats& stats, double wall_time_ms) {
  MetricsAccumulator metrics(metrics_from_s);
  for (const Sample& x : samples) metrics.add(x);
  return summarize(scenario, metrics, stats, wall_time_ms);
}

RunSummary summarize(const Scenario& scenario, const MetricsAccumulator& metrics,
                     const SolverStats& stats, double wall_time_ms) {
  RunSummary s;
  s.scenario = scenario.name;
  s.controller = scenario.controller.type;
  s.duration_s = scenario.duration_s;
  s.samples = static_cast<std::size_t>(metrics.samples_seen());
  s.metrics = metrics.result();
  s.solver = stats;
  set_solver_figures(s.metrics, stats);
  s.metrics.wall_time_ms = wall_time_ms;
  return s;
}

std::string summary_text(const RunSummary& s) {
  std::string out = s.scenario + ": " + s.controller + " controller, " + num(s.duration_s) +
                    " s, " + std::to_string(s.samples) +
                    " samples (metrics over t >= " + num(s.metrics.from_s) + " s)\n";
  char line[160];
  for (const MetricInfo& m : kMetrics) {
    const double v = s.metrics.*m.member;
    const FigureSpread* spread = s.verdict ? s.verdict->find(m.name) : nullptr;
    const std::string value = spread           ? value_with_spread(*spread)
                              : m.whole_number ? std::to_string(static_cast<long long>(v))
                                               : num(v);
    std::snprintf(line, sizeof line, "  %-20s %12s %s\n", std::string(m.name).c_str(),
                  value.c_str(), std::string(m.unit).c_str());
    out += line;
  }
  if (s.grazings && s.grazings->count > 0) {
    // The first few times: where a teacher can look for the instant a hair decided.
    std::string times;
    const auto& listed = s.grazings->listed;
    for (std::size_t i = 0; i < listed.size() && i < kGrazingTimesShown; ++i) {
      times += (i ? ", " : "") + num(listed[i].t_s);
    }
    if (static_cast<long>(std::min(listed.size(), kGrazingTimesShown)) < s.grazings->count) {
      times += ", …";
    }
    std::snprintf(line, sizeof line, "  %-20s %12ld at t = %s s\n", "grazings", s.grazings->count,
                  times.c_str());
    out += line;
  }
  if (s.verdict) out += "  verdict: " + verdict_text(*s.verdict) + "\n";
  if (s.csv) out += "  wrote " + *s.csv + "\n";
  for (const auto& f : s.figures) out += "  wrote " + f + "\n";
  return out;
}

nlohmann::json summary_json(const RunSummary& s) {
  nlohmann::json out = {
      {"scenario", s.scenario}, {"duration_s", s.duration_s}, {"metrics_from_s", s.metrics.from_s}};
  for (const MetricInfo& m : kMetrics) {
    const double v = s.metrics.*m.member;
    if (!std::isfinite(v)) {
      out[std::string(m.name)] = nullptr;
    } else if (m.whole_number) {
      out[std::string(m.name)] = static_cast<long long>(v);
    } else {
      out[std::string(m.name)] = v;
    }
  }
  out["samples"] = s.samples;
  const SolverStats& w = s.solver;
  out["solver"] = {{"steps", w.steps},
                   {"rhs_evals", w.rhs_evals},
                   {"jacobian_evals", w.jacobian_evals},
                   {"jacobian_rhs_evals", w.jacobian_rhs_evals},
                   {"newton_iters", w.newton_iters},
                   {"newton_failures", w.newton_failures},
                   {"error_test_failures", w.error_test_failures},
                   {"linear_setups", w.linear_setups},
                   {"switching_evals", w.switching_evals},
                   {"events", w.events},
                   {"restarts", w.restarts},
                   {"warnings", w.warnings}};
  if (s.grazings) out["grazings"] = grazings_json(*s.grazings);
  if (s.verdict) out["verify"] = verdict_json(*s.verdict);
  if (s.csv) out["csv"] = *s.csv;
  return out;
}

nlohmann::json grazings_json(const GrazingLog& g) {
  nlohmann::json by_kind = nlohmann::json::object();
  for (std::size_t k = 0; k < kGrazingKinds; ++k) {
    by_kind[std::string(to_string(static_cast<GrazingKind>(k)))] = g.by_kind[k];
  }
  nlohmann::json times = nlohmann::json::array();
  nlohmann::json listed = nlohmann::json::array();
  for (const Grazing& x : g.listed) {
    times.push_back(x.t_s);
    listed.push_back(
        {{"t_s", x.t_s}, {"kind", to_string(x.kind)}, {"turns", x.turns}, {"gap", x.gap}});
  }
  return {{"count", g.count},
          {"turns", g.turns},
          {"by_kind", by_kind},
          {"times_s", times},
          {"listed", listed}};
}

}  // namespace smarm
