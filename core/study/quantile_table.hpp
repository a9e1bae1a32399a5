// The spread of each metric over a Monte Carlo sweep's runs (mean and type-7 quantiles), and
// the table `smarm sweep` prints of it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/sim/metrics.hpp"
#include "core/study/sweep.hpp"

namespace smarm {

/// The p-quantile (p in [0, 1]) of `sorted` (ascending, not empty) by linear interpolation
/// between order statistics: type 7 of Hyndman and Fan, the default of R and NumPy. With
/// h = p·(n − 1), it is x[⌊h⌋] + (h − ⌊h⌋)·(x[⌊h⌋ + 1] − x[⌊h⌋]).
double quantile_type7(std::span<const double> sorted, double p);

/// The spread of a metric over the runs that finished without error (NaNs left out).
struct MetricSpread {
  const MetricInfo* metric;
  std::size_t runs = 0;  ///< Runs with a finite value; the figures are 0 when none.
  double mean = 0.0, p05 = 0.0, p50 = 0.0, p95 = 0.0;  ///< In the metric's unit.
};
/// One entry per metric of kMetrics, in its order.
std::vector<MetricSpread> metric_spread(const std::vector<SweepRow>& rows);

/// A header line ("metric runs mean p5 p50 p95 unit"), then a line per reproducible metric:
/// its name, the runs, the figures as num() writes them ("-" for a metric no run gave) and
/// its unit, in fixed-width columns. The wall time, which no rerun repeats, is left out as
/// from the sweep's CSV.
std::string quantile_table(const std::vector<MetricSpread>& spread);

}  // namespace smarm
