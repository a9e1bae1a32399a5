// Sweeps: grid parsing, the product order, parallel runs equal to serial ones, failures.
#include "core/study/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <unistd.h>

#include <charconv>

#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/study/sweep_shard.hpp"

namespace smarm {
namespace {

nlohmann::json step_doc(double duration_s) {
  nlohmann::json doc = scenario_to_json(load_preset("step"));
  doc["duration_s"] = duration_s;
  return doc;
}

TEST(Sweep, GridIsNEvenlySpacedValuesInclusive) {
  const GridAxis a = parse_grid("controller.K=1:10:4");
  EXPECT_EQ(a.key, "controller.K");
  ASSERT_EQ(a.values.size(), 4u);
  EXPECT_DOUBLE_EQ(a.values[0], 1.0);
  EXPECT_DOUBLE_EQ(a.values[1], 4.0);
  EXPECT_DOUBLE_EQ(a.values[2], 7.0);
  EXPECT_DOUBLE_EQ(a.values[3], 10.0);
  EXPECT_EQ(parse_grid("reference.period_s=20:20:1").values, std::vector<double>{20.0});
  EXPECT_DOUBLE_EQ(parse_grid("x=0.1:0.3:3").values.back(), 0.3);
  for (const char* bad : {"controller.K", "controller.K=1:2", "controller.K=1:2:x", "=1:2:3",
                          "controller.K=1:2:0", "controller.K=1:2:2.5", "controller.K=1:2:1"}) {
    EXPECT_THROW(parse_grid(bad), ScenarioError) << bad;
  }
}

TEST(Sweep, TwoByThreeGivesSixRowsWithTheGridValues) {
  Sweep sw(step_doc(10.0), "step", {},
           {parse_grid("controller.K=2:10:2"), parse_grid("controller.Gamma=0.2:2:3")}, 0.0);
  ASSERT_EQ(sw.size(), 6u);
  std::atomic<bool> stop{false};
  const auto& rows = sw.run(2, stop);
  const double expected[6][2] = {{2, 0.2}, {2, 1.1}, {2, 2}, {10, 0.2}, {10, 1.1}, {10, 2}};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(rows[i].grid_values[0], expected[i][0]);
    EXPECT_NEAR(rows[i].grid_values[1], expected[i][1], 1e-12);
    EXPECT_TRUE(rows[i].finished);
    EXPECT_TRUE(rows[i].error.empty()) << rows[i].error;
    ASSERT_TRUE(rows[i].metrics);
  }
  // The row is the run with those values: the same as setting them by hand.
  nlohmann::json doc = step_doc(10.0);
  apply_override(doc, "controller.K=10");
  apply_override(doc, "controller.Gamma=1.1");
  Sweep single(doc, "step", {}, {parse_grid("controller.alpha=2:2:1")}, 0.0);
  const auto& one = single.run(1, stop);
  EXPECT_DOUBLE_EQ(one[0].metrics->rms_error_deg, rows[4].metrics->rms_error_deg);
}

TEST(Sweep, OneJobAndTwoJobsGiveTheSameNumbers) {
  const std::vector<GridAxis> axes = {parse_grid("controller.K=3:12:3"),
                                      parse_grid("controller.alpha=0.5:2:2")};
  std::atomic<bool> stop{false};
  Sweep a(step_doc(15.0), "step", {}, axes, 5.0);
  Sweep b(step_doc(15.0), "step", {}, axes, 5.0);
  const auto ra = a.run(1, stop);
  const auto rb = b.run(2, stop);
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].metrics->rms_error_deg, rb[i].metrics->rms_error_deg);
    EXPECT_EQ(ra[i].metrics->energy_J, rb[i].metrics->energy_J);
    EXPECT_EQ(ra[i].metrics->solver_steps, rb[i].metrics->solver_steps);
  }
}

TEST(Sweep, AFailingRunKeepsItsRowAndTheOthersGoOn) {
  std::atomic<bool> stop{false};
  Sweep sw(step_doc(5.0), "step", {}, {parse_grid("controller.Gamma=-1:1:3")}, 0.0);
  const auto& rows = sw.run(2, stop);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NE(rows[0].error.find("controller.Gamma"), std::string::npos) << rows[0].error;
  EXPECT_FALSE(rows[0].metrics);
  EXPECT_NE(rows[1].error.find("controller.Gamma"), std::string::npos);  // Γ = 0
  EXPECT_TRUE(rows[2].error.empty());
  EXPECT_TRUE(rows[2].metrics);
  std::ostringstream csv;
  write_sweep_csv(csv, sw, rows);
  std::istringstream in(csv.str());
  std::string header;
  std::getline(in, header);
  // The gridded key, every metric of the table in its order, then the error.
  std::ostringstream expected;
  expected << "controller.Gamma";
  for (const MetricInfo& m : kMetrics)
    if (m.reproducible) expected << ',' << m.name;
  expected << ",error";
  EXPECT_EQ(header, expected.str());
  EXPECT_TRUE(header.starts_with("controller.Gamma,rms_error_deg,max_error_deg,"));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  EXPECT_EQ(n, 3);
}

TEST(Sweep, AStopRequestKeepsNoUnfinishedRow) {
  std::atomic<bool> stop{true};
  Sweep sw(step_doc(5.0), "step", {}, {parse_grid("controller.K=1:10:5")}, 0.0);
  const auto& rows = sw.run(2, stop);
  for (const auto& r : rows) EXPECT_FALSE(r.finished);
  std::ostringstream csv;
  write_sweep_csv(csv, sw, rows);
  const std::string text = csv.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);  // the header only
}

// Monte Carlo draws follow their laws: the sample mean and spread of 20 000 draws against
// the law's own (the standard errors are 0.014 and 0.01 here: the bounds are 4σ).
TEST(Sweep, DrawsFollowTheirLaws) {
  const nlohmann::json base = scenario_to_json(load_preset("step"));
  const SampleAxis normal{"controller.K", SampleAxis::Law::normal, 5.0, 2.0};
  const SampleAxis uniform{"controller.K", SampleAxis::Law::uniform, 1.0, 3.0};
  const SampleAxis lognormal{"controller.K", SampleAxis::Law::lognormal, 4.0, 0.5};
  constexpr int n = 20000;
  double sum = 0, sum_sq = 0, usum = 0, umin = 1e9, umax = -1e9;
  std::vector<double> logs;
  for (int i = 0; i < n; ++i) {
    const double x = draw(normal, 42, i, 0);
    sum += x;
    sum_sq += x * x;
    const double u = draw(uniform, 42, i, 1);
    usum += u;
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    logs.push_back(draw(lognormal, 42, i, 2));
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 5.0, 4 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 2.0, 4 * 2.0 / std::sqrt(2.0 * n));
  EXPECT_NEAR(usum / n, 2.0, 4 * (2.0 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_GE(umin, 1.0);
  EXPECT_LE(umax, 3.0);
  std::nth_element(logs.begin(), logs.begin() + n / 2, logs.end());
  EXPECT_NEAR(logs[n / 2], 4.0, 0.05);  // the median of a lognormal is e^μ
  // A draw is a function of (seed, sample, axis) alone; another seed draws another number.
  EXPECT_EQ(draw(normal, 42, 17, 0), draw(normal, 42, 17, 0));
  EXPECT_NE(draw(normal, 42, 17, 0), draw(normal, 43, 17, 0));
  EXPECT_NE(draw(normal, 42, 17, 0), draw(normal, 42, 17, 1));

  // The relative forms take the scenario's value: K = 10 in the step preset.
  const SampleAxis r = parse_sample("controller.K=normal:10%", base);
  EXPECT_EQ(r.a, 10.0);
  EXPECT_DOUBLE_EQ(r.b, 1.0);
  const SampleAxis ru = parse_sample("controller.K=uniform:10%", base);
  EXPECT_DOUBLE_EQ(ru.a, 9.0);
  EXPECT_DOUBLE_EQ(ru.b, 11.0);
  EXPECT_NEAR(parse_sample("controller.K=lognormal:10%", base).b, std::log(1.1), 1e-15);
  for (const char* bad :
       {"controller.K=gauss:1:2", "controller.K=normal:1", "controller.K=normal:1:-2",
        "controller.K=uniform:3:1", "controller.K=lognormal:-1:1", "controller.K=normal:150%",
        "controller.KK=normal:1:2", "normal:1:2"}) {
    EXPECT_THROW(parse_sample(bad, base), ScenarioError) << bad;
  }
}

TEST(Sweep, ShardsAreContiguousDisjointAndCoverTheSweep) {
  for (std::size_t total : {0u, 1u, 7u, 400u, 10000u}) {
    for (std::size_t count : {1u, 2u, 3u, 4u, 9u, 1000u}) {
      std::size_t next = 0;
      for (std::size_t k = 1; k <= count; ++k) {
        const auto [begin, end] = shard_range(k, count, total);
        EXPECT_EQ(begin, next) << k << "/" << count << " of " << total;
        EXPECT_LE(end - begin, total / count + 1);
        next = end;
      }
      EXPECT_EQ(next, total);
    }
  }
}

// Shards of a Monte Carlo sweep over a grid merge into exactly the CSV of the whole sweep,
// bit for bit; the pieces' draws do not depend on the split.
TEST(Sweep, ShardsMergeIntoTheWholeSweepBitForBit) {
  const nlohmann::json doc = step_doc(4.0);
  SweepPlan plan;
  plan.grid = {parse_grid("controller.K=5:10:2")};
  plan.sampled = {parse_sample("controller.alpha=uniform:0.5:2", doc),
                  parse_sample("plant.h0_W_per_m2K=normal:10%", doc)};
  plan.samples = 4;
  plan.seed = 9;
  std::atomic<bool> stop{false};
  Sweep whole(doc, "step", {}, plan, 0.0);
  ASSERT_EQ(whole.size(), 8u);
  std::ostringstream expected;
  write_sweep_csv(expected, whole, whole.run(2, stop));

  // Named by the process too: another build's tests may run at once on this machine.
  const auto dir =
      std::filesystem::temp_directory_path() / ("smarm_sweep_shards_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> files;
  for (std::size_t k = 3; k >= 1; --k) {  // any order
    Sweep part(doc, "step", {}, plan, 0.0);
    const ShardHead head = shard_head(part, k, 3);
    const auto& rows = part.run(1, stop, {}, head.begin, head.end);
    files.push_back(dir / ("shard" + std::to_string(k) + ".csv"));
    std::ofstream out(files.back());
    write_shard_csv(out, shard_file(part, rows, head));
  }
  std::ostringstream merged;
  merge_sweep_shards(files, merged);
  EXPECT_EQ(merged.str(), expected.str());
  // A shard missing, given twice, or cut short is refused by name.
  auto error_of = [&](std::vector<std::filesystem::path> f) {
    std::ostringstream sink;
    try {
      merge_sweep_shards(f, sink);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of({files[0], files[2]}), "shard 2/3 is missing");
  EXPECT_EQ(error_of({files[0], files[1], files[1], files[2]}), "shard 2/3 is given twice");
  {
    std::ofstream cut(dir / "cut.csv");
    std::ifstream in(files[1]);
    std::string line;
    for (int i = 0; i < 3; ++i) std::getline(in, line), cut << line << '\n';  // no row
  }
  EXPECT_NE(error_of({files[0], dir / "cut.csv", files[2]}).find("shard 2/3 has 0 of its"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

// Issue 30, case 7: a key's draws depend on the seed, the sample and the key, not on where
// its --sample stands: the sweep in either order writes the same bytes.
TEST(Sweep, ReorderedSampleOptionsWriteTheSameRows) {
  const Scenario base = load_preset("step");
  const std::vector<std::string> specs = {"controller.alpha=uniform:0.5:2",
                                          "plant.h0_W_per_m2K=normal:10%",
                                          "controller.Gamma=lognormal:0.1:0.3"};
  auto csv_of = [&](const std::vector<std::string>& samples) {
    SweepPlan plan = plan_sweep(base, {"controller.K=5:10:2"}, samples);
    plan.samples = 3;
    plan.seed = 4;
    std::atomic<bool> stop{false};
    Sweep sw(step_doc(1.0), "step", {}, plan, 0.0);
    std::ostringstream out;
    write_sweep_csv(out, sw, sw.run(2, stop));
    return std::pair(out.str(), sw.identity());
  };
  const auto [abc, id_abc] = csv_of(specs);
  const auto [cab, id_cab] = csv_of({specs[2], specs[0], specs[1]});
  const auto [bca, id_bca] = csv_of({specs[1], specs[2], specs[0]});
  EXPECT_EQ(cab, abc);
  EXPECT_EQ(bca, abc);
  EXPECT_EQ(id_cab, id_abc);  // the same sweep: its shards merge whatever the order
  // The columns: the grid's keys in their order, then the sampled keys by name.
  EXPECT_TRUE(
      abc.starts_with("controller.K,controller.alpha,controller.Gamma,"
                      "plant.h0_W_per_m2K,rms_error_deg,"))
      << abc.substr(0, 80);
  // Alone, a key draws what it draws beside others.
  SweepPlan alone = plan_sweep(base, {}, {specs[0]});
  alone.samples = 3;
  alone.seed = 4;
  SweepPlan all = plan_sweep(base, {}, specs);
  all.samples = 3;
  all.seed = 4;
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(alone.values(k)[0], all.values(k)[0]) << k;
  EXPECT_EQ(alone.values(1)[0], draw(alone.sampled[0], 4, 1, draw_stream("controller.alpha")));
}

// Issue 30, case 7: the key columns had 10 significant digits, so a row's run could not be
// made again. Each is the shortest text that reads back as the run's value.
TEST(Sweep, KeyColumnsAreExactAndRerunTheRow) {
  SweepPlan plan;
  plan.grid = {parse_grid("controller.K=1:2:4")};  // 1, 4/3, 5/3, 2
  plan.sampled = {parse_sample("controller.alpha=normal:1:0.3", step_doc(1.0))};
  plan.samples = 2;
  plan.seed = 11;
  std::atomic<bool> stop{false};
  Sweep sw(step_doc(2.0), "step", {}, plan, 0.0);
  const auto& rows = sw.run(2, stop);
  std::ostringstream csv;
  write_sweep_csv(csv, sw, rows);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);  // the header
  for (std::size_t i = 0; std::getline(in, line); ++i) {
    ASSERT_LT(i, rows.size());
    std::istringstream cells(line);
    for (std::size_t k = 0; k < 2; ++k) {
      std::string cell;
      std::getline(cells, cell, ',');
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      ASSERT_TRUE(ec == std::errc() && ptr == cell.data() + cell.size()) << cell;
      EXPECT_EQ(v, rows[i].grid_values[k]) << "row " << i << " column " << k << ": " << cell;
      char shortest[32];
      const auto end = std::to_chars(shortest, shortest + sizeof shortest, v).ptr;
      EXPECT_EQ(cell, std::string(shortest, end));
    }
  }
  EXPECT_TRUE(csv.str().find("\n1.3333333333333333,") != std::string::npos) << csv.str();
  // Row 3 (K = 4/3, the second draw) made again from its CSV text alone: the same run.
  std::istringstream again(csv.str());
  for (int i = 0; i <= 4; ++i) std::getline(again, line);
  const std::string k_text = line.substr(0, line.find(','));
  const std::string rest = line.substr(k_text.size() + 1);
  const std::string alpha_text = rest.substr(0, rest.find(','));
  nlohmann::json doc = step_doc(2.0);
  apply_override(doc, "controller.K=" + k_text);
  apply_override(doc, "controller.alpha=" + alpha_text);
  Sweep single(doc, "step", {}, {parse_grid("controller.Gamma=0.2:0.2:1")}, 0.0);
  const auto& one = single.run(1, stop);
  ASSERT_TRUE(one[0].metrics && rows[3].metrics);
  EXPECT_EQ(one[0].metrics->rms_error_deg, rows[3].metrics->rms_error_deg);
  EXPECT_EQ(one[0].metrics->energy_J, rows[3].metrics->energy_J);
  EXPECT_EQ(one[0].metrics->solver_steps, rows[3].metrics->solver_steps);
}

// Issue 30, case 8: a value that is not a finite number (a sweep built by hand: the parsers
// refuse them) is the row's error by name, not "must be a number, got a string".
TEST(Sweep, ARunOfAValueThatIsNotFiniteFailsByName) {
  std::atomic<bool> stop{false};
  Sweep sw(step_doc(1.0), "step", {},
           {GridAxis{"controller.K",
                     {std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::quiet_NaN(), 5.0}}},
           0.0);
  const auto& rows = sw.run(1, stop);
  EXPECT_EQ(rows[0].error, "step: controller.K: the sweep's value is not a finite number");
  EXPECT_EQ(rows[1].error, rows[0].error);
  EXPECT_TRUE(rows[2].error.empty()) << rows[2].error;
}

}  // namespace
}  // namespace smarm
