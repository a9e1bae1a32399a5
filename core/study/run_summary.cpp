#include "core/study/run_summary.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/base/text.hpp"

namespace smarm {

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
  if (s.verdict) out["verify"] = verdict_json(*s.verdict);
  if (s.csv) out["csv"] = *s.csv;
  return out;
}

}  // namespace smarm
