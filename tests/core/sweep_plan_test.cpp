// A sweep's plan: its runs' values from the grids and the draws, the checks made before
// anything runs, its size limit and the slices its shards take.
#include "core/study/sweep_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/scenario/presets.hpp"
#include "core/study/sweep.hpp"

namespace smarm {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepPlan, RunsAreTheGridsProductWithTheLastAxisFastest) {
  SweepPlan plan;
  plan.grid = {{"controller.K", {1, 2, 3}}, {"controller.alpha", {0.5, 1}}};
  ASSERT_EQ(plan.size(), 6u);
  const std::vector<std::vector<double>> expected = {{1, 0.5}, {1, 1},   {2, 0.5},
                                                     {2, 1},   {3, 0.5}, {3, 1}};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(plan.values(i), expected[i]) << i;
  EXPECT_EQ(SweepPlan{}.size(), 0u);
}

// Each grid point runs the samples in turn; sample k draws the same values at every point
// (a point's runs differ from another's by the gridded key alone).
TEST(SweepPlan, EachPointRunsEverySampleAndASampleDrawsTheSameAtEveryPoint) {
  SweepPlan plan;
  plan.grid = {{"controller.K", {5, 10}}};
  plan.sampled = {{"controller.alpha", SampleAxis::Law::uniform, 1.0, 2.0},
                  {"controller.Gamma", SampleAxis::Law::uniform, 0.1, 0.3}};
  plan.samples = 3;
  plan.seed = 7;
  ASSERT_EQ(plan.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const auto v = plan.values(i);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[0], i < 3 ? 5.0 : 10.0) << i;
    EXPECT_GE(v[1], 1.0);
    EXPECT_LE(v[1], 2.0);
    EXPECT_GE(v[2], 0.1);
    EXPECT_LE(v[2], 0.3);
    const auto same_sample_at_the_other_point = plan.values((i + 3) % 6);
    EXPECT_EQ(v[1], same_sample_at_the_other_point[1]);
    EXPECT_EQ(v[2], same_sample_at_the_other_point[2]);
  }
  EXPECT_NE(plan.values(0)[1], plan.values(1)[1]);
  EXPECT_NE(plan.values(0)[1], plan.values(0)[2]);
  // Draws alone: one run per sample, each drawing what it draws at a grid's point.
  const double sample2 = plan.values(2)[1];
  plan.grid.clear();
  EXPECT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan.values(2)[0], sample2);
}

TEST(SweepPlan, IsParsedAndCheckedFromTheSpecs) {
  const Scenario base = load_preset("step");  // K = 10
  const SweepPlan plan =
      plan_sweep(base, {"controller.K=2:6:3", "duration_s=10:20:2"},
                 {"controller.alpha=uniform:1:3", "controller.Gamma=normal:10%"});
  ASSERT_EQ(plan.grid.size(), 2u);
  EXPECT_EQ(plan.grid[0].key, "controller.K");
  EXPECT_EQ(plan.grid[0].values, (std::vector<double>{2, 4, 6}));
  EXPECT_EQ(plan.grid[1].values, (std::vector<double>{10, 20}));
  ASSERT_EQ(plan.sampled.size(), 2u);
  EXPECT_EQ(plan.sampled[0].law, SampleAxis::Law::uniform);
  EXPECT_EQ(plan.sampled[0].a, 1.0);
  EXPECT_EQ(plan.sampled[0].b, 3.0);
  EXPECT_DOUBLE_EQ(plan.sampled[1].b, 0.02);  // 10 % of the preset's Γ = 0.2
  EXPECT_EQ(plan.samples, 0u);                // the caller's to set
  EXPECT_EQ(plan.seed, 1u);
  EXPECT_TRUE(plan.varies("duration_s"));
  EXPECT_TRUE(plan.varies("controller.alpha"));
  EXPECT_FALSE(plan.varies("controller.K_"));
  EXPECT_FALSE(plan_sweep(base, {"controller.K=1:2:2"}, {}).varies("duration_s"));

  EXPECT_EQ(
      error_of([&] { plan_sweep(base, {"controller.K=1:2:2"}, {"controller.K=normal:1:2"}); }),
      "--sample controller.K=normal:1:2: controller.K is also gridded");
  EXPECT_EQ(error_of([&] {
              plan_sweep(base, {}, {"controller.K=normal:1:2", "controller.K=uniform:1:2"});
            }),
            "--sample controller.K=uniform:1:2: controller.K is sampled twice");
  EXPECT_EQ(error_of([&] {
              plan_sweep(base, {"controller.K=1:2:2", "controller.K=1:3:2"}, {});
            }),
            "--grid controller.K=1:3:2: controller.K: is gridded twice");
  EXPECT_EQ(error_of([&] { plan_sweep(base, {"controller.Q=1:2:2"}, {}); }),
            "--grid controller.Q=1:2:2: controller.Q: is not a numeric key of the scenario (see "
            "docs/model.md §7)");
  // A bad grid is reported before any sample is looked at.
  EXPECT_EQ(error_of([&] { plan_sweep(base, {"controller.K=1:2"}, {"x=gauss:1"}); }),
            "--grid controller.K=1:2: controller.K: expected FROM:TO:N with three numbers");
}

TEST(SweepPlan, TakesAtMostAMillionRuns) {
  const auto axis = [](std::size_t n) { return GridAxis{"k", std::vector<double>(n, 1.0)}; };
  SweepPlan plan;
  plan.grid = {axis(1000), axis(1000)};
  EXPECT_NO_THROW(check_sweep_size(plan));
  plan.grid[1] = axis(1001);
  EXPECT_EQ(error_of([&] { check_sweep_size(plan); }),
            "--grid/--samples: 1.001e+06 runs; a sweep takes at most a million");
  // 10²⁰ runs (five axes of 10⁴) would wrap a 64-bit count around; the limit still holds.
  plan.grid = {axis(10000), axis(10000), axis(10000), axis(10000), axis(10000)};
  EXPECT_EQ(error_of([&] { check_sweep_size(plan); }),
            "--grid/--samples: 1e+20 runs; a sweep takes at most a million");
  // The draws multiply the grid's points.
  plan.grid = {axis(1000)};
  plan.sampled = {{"x", SampleAxis::Law::normal, 0.0, 1.0}};
  plan.samples = 1000;
  EXPECT_NO_THROW(check_sweep_size(plan));
  plan.samples = 1001;
  EXPECT_THROW(check_sweep_size(plan), ScenarioError);
}

TEST(SweepPlan, ShardKOfNTakesTheRunsFromFloorOfKMinusOneTimesTotalOverN) {
  using Range = std::pair<std::size_t, std::size_t>;
  // 10 runs in 3 shards: ⌊0⌋, ⌊10/3⌋ = 3, ⌊20/3⌋ = 6, 10.
  EXPECT_EQ(shard_range(1, 3, 10), Range(0, 3));
  EXPECT_EQ(shard_range(2, 3, 10), Range(3, 6));
  EXPECT_EQ(shard_range(3, 3, 10), Range(6, 10));
  // More shards than runs: some shards are empty.
  EXPECT_EQ(shard_range(1, 3, 1), Range(0, 0));
  EXPECT_EQ(shard_range(2, 3, 1), Range(0, 0));
  EXPECT_EQ(shard_range(3, 3, 1), Range(0, 1));
  // The largest sweep in the most shards: no overflow of k · total.
  EXPECT_EQ(shard_range(1000000, 1000000, 1000000), Range(999999, 1000000));
}

TEST(SweepTally, CountsTheFinishedRunsAndTheFailedOnes) {
  std::vector<SweepRow> rows(5);
  rows[0].finished = true;
  rows[1].finished = true;
  rows[1].error = "solver failed";
  rows[2].finished = false;  // stopped before it ended: neither
  rows[3].finished = true;
  rows[3].error = "bad value";
  rows[4].finished = true;
  const SweepTally t = tally(rows);
  EXPECT_EQ(t.finished, 4u);
  EXPECT_EQ(t.failed, 2u);
  EXPECT_EQ(tally({}).finished, 0u);
}

// Issue 30, case 7: laws that drew nothing, the impossible or what a key cannot take were
// accepted, and every row then failed or drew a constant without a word.
TEST(SweepPlan, RefusesDrawsAKeyCannotTakeBeforeAnythingRuns) {
  Scenario base = load_preset("step");  // reference.offset_deg = 0
  EXPECT_EQ(error_of([&] { plan_sweep(base, {}, {"reference.offset_deg=normal:10%"}); }),
            "--sample reference.offset_deg=normal:10%: reference.offset_deg: is 0 in the "
            "scenario, and 10% of 0 is no spread (give the law's numbers: normal:MEAN:SD, "
            "uniform:LO:HI or lognormal:MEDIAN:SIGMA)");
  EXPECT_NE(error_of([&] {
              plan_sweep(base, {}, {"reference.offset_deg=uniform:5%"});
            }).find("is 0 in the scenario"),
            std::string::npos);
  base.reference->offset = -5.0;
  EXPECT_EQ(error_of([&] { plan_sweep(base, {}, {"reference.offset_deg=lognormal:10%"}); }),
            "--sample reference.offset_deg=lognormal:10%: reference.offset_deg: is -5 in the "
            "scenario, and a lognormal draw is positive (give normal:10% or uniform:10%)");
  // normal:10% of a negative value spreads by 10 % of its size.
  const SweepPlan negative = plan_sweep(base, {}, {"reference.offset_deg=normal:10%"});
  EXPECT_EQ(negative.sampled[0].a, -5.0);
  EXPECT_DOUBLE_EQ(negative.sampled[0].b, 0.5);
  // A key of whole numbers: a draw is not one; a grid of whole values is.
  EXPECT_EQ(error_of([&] { plan_sweep(base, {}, {"solver.max_steps=normal:10%"}); }),
            "--sample solver.max_steps=normal:10%: solver.max_steps: takes whole numbers, and a "
            "draw is not one (give it a --grid instead)");
  EXPECT_EQ(error_of([&] { plan_sweep(base, {"solver.max_steps=1000:2000:4"}, {}); }),
            "--grid solver.max_steps=1000:2000:4: solver.max_steps: takes whole numbers, and the "
            "grid's 1333.33 is not one");
  EXPECT_EQ(plan_sweep(base, {"solver.max_steps=1000:3000:3"}, {}).grid[0].values,
            (std::vector<double>{1000, 2000, 3000}));
}

// Issue 30, case 8: infinite or NaN draws reached the runs as "must be a number, got a
// string". A law whose draws can overflow is refused; one that cannot draws finite numbers.
TEST(SweepPlan, RefusesLawsWhoseDrawsReachInfinity) {
  const Scenario base = load_preset("step");
  EXPECT_EQ(error_of([&] { plan_sweep(base, {}, {"controller.K=normal:0:1e308"}); }),
            "--sample controller.K=normal:0:1e308: controller.K: the draws would reach infinity "
            "(MEAN ± 8.66 SD must be finite numbers)");
  EXPECT_EQ(error_of([&] { plan_sweep(base, {}, {"controller.K=lognormal:1:100"}); }),
            "--sample controller.K=lognormal:1:100: controller.K: the draws would reach 0 or "
            "infinity (MEDIAN·e^(±8.66 SIGMA) must be positive finite numbers)");
  // Box–Muller's |z| stays below 8.66: 20 000 draws near the limits are all finite.
  SweepPlan plan = plan_sweep(base, {},
                              {"controller.K=normal:0:2e307", "controller.alpha=lognormal:1:80",
                               "controller.Gamma=uniform:-1e308:1e308"});
  plan.samples = 20000;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    for (const double v : plan.values(i)) ASSERT_TRUE(std::isfinite(v)) << i;
    ASSERT_GT(plan.values(i)[0], 0.0) << i;  // controller.alpha, the first by name
  }
}

// Issue 30, case 8: FROM + (TO − FROM)·i/(N − 1) overflowed for 1e308:-1e308:3.
TEST(SweepPlan, AGridBetweenHugeValuesOfBothSignsIsFinite) {
  EXPECT_EQ(parse_grid("controller.K=1e308:-1e308:3").values,
            (std::vector<double>{1e308, 0.0, -1e308}));
  EXPECT_EQ(parse_grid("controller.K=-1.7e308:1.7e308:2").values,
            (std::vector<double>{-1.7e308, 1.7e308}));
}

}  // namespace
}  // namespace smarm
