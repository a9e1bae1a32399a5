// The sweep summary's quantiles: type-7 quantiles and means against hand-computed values,
// and the table printed of them.
#include "core/study/quantile_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace smarm {
namespace {

// h = p·(n − 1); the quantile is x[⌊h⌋] + (h − ⌊h⌋)·(x[⌊h⌋ + 1] − x[⌊h⌋]).
TEST(QuantileTable, Type7QuantilesOfSmallSamplesByHand) {
  const std::vector<double> four = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile_type7(four, 0.5), 2.5);    // h = 1.5
  EXPECT_DOUBLE_EQ(quantile_type7(four, 0.05), 1.15);  // h = 0.15
  EXPECT_DOUBLE_EQ(quantile_type7(four, 0.95), 3.85);  // h = 2.85
  EXPECT_DOUBLE_EQ(quantile_type7(four, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_type7(four, 1.0), 4.0);
  const std::vector<double> five = {2, 4, 8, 16, 32};
  EXPECT_DOUBLE_EQ(quantile_type7(five, 0.5), 8.0);    // h = 2: an order statistic
  EXPECT_DOUBLE_EQ(quantile_type7(five, 0.05), 2.4);   // h = 0.2
  EXPECT_DOUBLE_EQ(quantile_type7(five, 0.95), 28.8);  // h = 3.8: 16 + 0.8 · 16
  const std::vector<double> two = {1, 3};
  EXPECT_DOUBLE_EQ(quantile_type7(two, 0.25), 1.5);
  const std::vector<double> one = {7};
  for (double p : {0.0, 0.05, 0.5, 0.95, 1.0}) EXPECT_EQ(quantile_type7(one, p), 7.0) << p;
}

TEST(QuantileTable, TheSpreadOfAMetricIsItsQuantiles) {
  std::vector<SweepRow> rows(101);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].finished = true;
    rows[i].metrics = RunMetrics{};
    rows[i].metrics->rms_error_deg = static_cast<double>(100 - i) + 1.0;  // 1 … 101, shuffled
  }
  rows[3].metrics.reset();  // a failed run is left out …
  rows[3].error = "failed";
  rows.push_back(rows[0]);  // … and a NaN
  rows.back().metrics->rms_error_deg = std::nan("");
  const auto spread = metric_spread(rows);
  const auto rms = std::find_if(spread.begin(), spread.end(), [](const MetricSpread& m) {
    return m.metric->name == "rms_error_deg";
  });
  ASSERT_NE(rms, spread.end());
  EXPECT_EQ(rms->runs, 100u);
  // 1 … 101 without 98 (row 3): type-7 quantiles of the 100 values left.
  std::vector<double> v;
  for (int x = 1; x <= 101; ++x)
    if (x != 98) v.push_back(x);
  const auto q = [&](double p) {
    const double h = p * 99.0;
    const auto lo = static_cast<std::size_t>(h);
    return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
  };
  EXPECT_DOUBLE_EQ(rms->p50, q(0.5));
  EXPECT_DOUBLE_EQ(rms->p05, q(0.05));
  EXPECT_DOUBLE_EQ(rms->p95, q(0.95));
  EXPECT_NEAR(rms->mean, (101.0 * 102.0 / 2.0 - 98.0) / 100.0, 1e-12);
}

// Four runs with rms errors 4, 1, 3, 2 (as finished, in any order), every other metric 0
// but the settling time, which none reached; a fifth run failed and a sixth was stopped.
TEST(QuantileTable, PrintsEachReproducibleMetricsRunsMeanAndQuantiles) {
  std::vector<SweepRow> rows(6);
  const double rms[] = {4, 1, 3, 2};
  for (std::size_t i = 0; i < 4; ++i) {
    rows[i].finished = true;
    rows[i].metrics = RunMetrics{};
    rows[i].metrics->rms_error_deg = rms[i];
    rows[i].metrics->settling_time_s = std::nan("");
    rows[i].metrics->wall_time_ms = 10.0 * static_cast<double>(i);
  }
  rows[4].finished = true;
  rows[4].error = "solver failed";
  rows[5].metrics = RunMetrics{};  // stopped: not finished
  rows[5].metrics->rms_error_deg = 100.0;
  const std::string table = quantile_table(metric_spread(rows));
  const std::string header =
      "metric                 runs         mean           p5          p50          p95 unit\n";
  ASSERT_TRUE(table.starts_with(header)) << table;
  // mean 2.5; p5 1.15, p50 2.5, p95 3.85 as by hand above.
  EXPECT_NE(table.find("\nrms_error_deg             4          2.5         1.15          2.5"
                       "         3.85 deg\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("\nmax_error_deg             4            0            0            0"
                       "            0 deg\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("\nsettling_time_s           0            -            -            -"
                       "            - s\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("\nsaturated_fraction        4            0            0            0"
                       "            0 \n"),
            std::string::npos)
      << table;
  EXPECT_EQ(table.find("wall_time_ms"), std::string::npos);
  // A line per reproducible metric, in the order of kMetrics, after the header.
  std::size_t lines = 0;
  std::size_t at = header.size();
  for (const MetricInfo& m : kMetrics) {
    if (!m.reproducible) continue;
    ++lines;
    EXPECT_EQ(table.compare(at, m.name.size(), m.name), 0) << m.name;
    at = table.find('\n', at) + 1;
  }
  EXPECT_EQ(at, table.size());
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), static_cast<long>(lines + 1));
}

}  // namespace
}  // namespace smarm
