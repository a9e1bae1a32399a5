#include "core/rig/period_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace smarm {

PeriodSummary PeriodStats::summary() const {
  PeriodSummary s;
  s.count = periods_.size();
  if (periods_.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean_ms = s.stddev_ms = s.p99_ms = s.max_ms = s.min_ms = nan;
    return s;
  }
  std::vector<double> sorted = periods_;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (const double p : sorted) sum += p;
  s.mean_ms = sum / static_cast<double>(sorted.size());
  double sq = 0.0;
  for (const double p : sorted) sq += (p - s.mean_ms) * (p - s.mean_ms);
  s.stddev_ms = sorted.size() > 1 ? std::sqrt(sq / static_cast<double>(sorted.size() - 1)) : 0.0;
  // Nearest rank: the smallest period with at least 99 % of them at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(sorted.size())));
  s.p99_ms = sorted[std::max<std::size_t>(rank, 1) - 1];
  s.max_ms = sorted.back();
  s.min_ms = sorted.front();
  return s;
}

std::string describe(const PeriodSummary& s) {
  if (s.count == 0) return "period: none measured";
  char buf[160];
  std::snprintf(buf, sizeof buf, "period mean %.2f ms, sd %.2f, p99 %.2f, max %.2f (%zu periods)",
                s.mean_ms, s.stddev_ms, s.p99_ms, s.max_ms, s.count);
  return buf;
}

}  // namespace smarm
