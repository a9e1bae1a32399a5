// The solver's figures of a run: a summary, a comparison and a sweep's row each report the
// work the simulator counted for that run, however the run was made.
#include "core/study/run_summary.hpp"

#include <gtest/gtest.h>

#include <atomic>

#include "core/scenario/presets.hpp"
#include "core/study/compare.hpp"
#include "core/study/sweep.hpp"

namespace smarm {
namespace {

TEST(SolverFigures, AreTheStepsAndEventsCounted) {
  SolverStats stats;
  stats.steps = 1234;
  stats.events = 7;
  stats.restarts = 8;
  stats.rhs_evals = 5000;
  RunMetrics m;
  m.rms_error_deg = 2.5;
  set_solver_figures(m, stats);
  EXPECT_EQ(m.solver_steps, 1234.0);
  EXPECT_EQ(m.solver_events, 7.0);
  EXPECT_EQ(m.rms_error_deg, 2.5);  // the other metrics are left alone
}

// The step preset's own run, made three more ways: as a summary, as the first of a
// comparison (its controller is the scenario's) and as a sweep's one row (K = 10 is the
// preset's gain). Each is the same run, so each reports the simulator's count.
TEST(SolverFigures, ASummaryAComparisonAndASweepRowReportTheSimulatorsCount) {
  Scenario s = load_preset("step");
  s.duration_s = 3.0;
  Simulator sim(s);
  const std::vector<Sample> samples = sim.run_to_end();
  const SolverStats stats = sim.stats();
  ASSERT_GT(stats.steps, 100);
  ASSERT_GT(stats.events, 0);

  const RunSummary summary = summarize(s, samples, 0.0, stats, 1.0);
  EXPECT_EQ(summary.metrics.solver_steps, static_cast<double>(stats.steps));
  EXPECT_EQ(summary.metrics.solver_events, static_cast<double>(stats.events));

  const auto runs =
      run_comparison(s, {s.controller, default_controller_settings("pid")}, 0.0, nullptr);
  ASSERT_TRUE(runs[0].metrics) << runs[0].error;
  EXPECT_EQ(runs[0].metrics->solver_steps, static_cast<double>(stats.steps));
  EXPECT_EQ(runs[0].metrics->solver_events, static_cast<double>(stats.events));
  ASSERT_TRUE(runs[1].metrics) << runs[1].error;
  EXPECT_EQ(runs[1].metrics->solver_steps, static_cast<double>(runs[1].stats.steps));

  Sweep sweep(scenario_to_json(s), "step", {}, {parse_grid("controller.K=10:10:1")}, 0.0);
  std::atomic<bool> stop{false};
  const auto& rows = sweep.run(1, stop);
  ASSERT_TRUE(rows[0].metrics) << rows[0].error;
  EXPECT_EQ(rows[0].metrics->solver_steps, static_cast<double>(stats.steps));
  EXPECT_EQ(rows[0].metrics->solver_events, static_cast<double>(stats.events));
}

}  // namespace
}  // namespace smarm
