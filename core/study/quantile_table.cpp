#include "core/study/quantile_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/base/text.hpp"

namespace smarm {
namespace {

// One line of the table: the metric's name and run count, four figures, the unit.
std::string row(const std::string& name, const std::string& runs, const std::string (&f)[4],
                const std::string& unit) {
  char line[256];
  std::snprintf(line, sizeof line, "%-20s %6s %12s %12s %12s %12s %s\n", name.c_str(), runs.c_str(),
                f[0].c_str(), f[1].c_str(), f[2].c_str(), f[3].c_str(), unit.c_str());
  return line;
}

}  // namespace

double quantile_type7(std::span<const double> sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::vector<MetricSpread> metric_spread(const std::vector<SweepRow>& rows) {
  std::vector<MetricSpread> out;
  for (const MetricInfo& m : kMetrics) {
    std::vector<double> v;
    for (const SweepRow& r : rows) {
      if (!r.finished || !r.metrics) continue;
      const double x = (*r.metrics).*m.member;
      if (std::isfinite(x)) v.push_back(x);
    }
    MetricSpread s{&m};
    s.runs = v.size();
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      double sum = 0.0;
      for (double x : v) sum += x;
      s.mean = sum / static_cast<double>(v.size());
      s.p05 = quantile_type7(v, 0.05);
      s.p50 = quantile_type7(v, 0.5);
      s.p95 = quantile_type7(v, 0.95);
    }
    out.push_back(s);
  }
  return out;
}

std::string quantile_table(const std::vector<MetricSpread>& spread) {
  std::string out = row("metric", "runs", {"mean", "p5", "p50", "p95"}, "unit");
  for (const MetricSpread& m : spread) {
    if (!m.metric->reproducible) continue;
    const std::string name(m.metric->name);
    const std::string unit(m.metric->unit);
    if (m.runs == 0) {
      out += row(name, "0", {"-", "-", "-", "-"}, unit);
    } else {
      out += row(name, std::to_string(m.runs), {num(m.mean), num(m.p05), num(m.p50), num(m.p95)},
                 unit);
    }
  }
  return out;
}

}  // namespace smarm
