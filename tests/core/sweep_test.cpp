// Sweeps: grid parsing, the product order, parallel runs equal to serial ones, failures.
#include "core/sweep.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/presets.hpp"
#include "core/scenario.hpp"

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
  for (const MetricInfo& m : kMetrics) expected << ',' << m.name;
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

}  // namespace
}  // namespace smarm
