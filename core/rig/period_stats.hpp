// The control loop's period on the PC, measured (docs/rig.md, "Timing"): the wall-clock
// time between two commands sent, and its jitter as mean, p99 and max.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace smarm {

/// Summary of the measured periods, ms (NaN when fewer than two commands were sent).
struct PeriodSummary {
  std::size_t count = 0;  ///< Periods measured.
  double mean_ms = 0.0;
  double stddev_ms = 0.0;
  double p99_ms = 0.0;  ///< 99th percentile (nearest rank).
  double max_ms = 0.0;
  double min_ms = 0.0;
};

class PeriodStats {
 public:
  void add(double period_ms) { periods_.push_back(period_ms); }
  std::size_t count() const { return periods_.size(); }
  PeriodSummary summary() const;

 private:
  std::vector<double> periods_;
};

/// "period mean 10.00 ms, sd 0.31, p99 10.92, max 12.40 (1999 periods)".
std::string describe(const PeriodSummary& s);

}  // namespace smarm
