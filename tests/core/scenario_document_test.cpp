// The command line's scenario assembly and run summary, without running the binary.
#include "core/scenario/scenario_document.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/scenario/presets.hpp"
#include "core/study/run_summary.hpp"
#include "core/study/sweep.hpp"

namespace smarm {
namespace {

TEST(ScenarioDocument, AnErrorIsBlamedOnTheOverrideItIsAbout) {
  const std::vector<std::string> set = {"controller.K=2", "actuator.v_min_V=10"};
  const ScenarioDocument d = load_scenario_document("", "step", set);
  EXPECT_EQ(d.source, "preset step");
  try {
    parse_scenario_document(d, set);
    FAIL();
  } catch (const ScenarioError& e) {
    // v_min ≥ v_max is reported on a key beside the one set.
    EXPECT_EQ(e.where(), "--set actuator.v_min_V=10") << e.what();
  }
  EXPECT_THROW(load_scenario_document("", "", {}), ScenarioError);
  EXPECT_THROW(load_scenario_document("x.json", "step", {}), ScenarioError);
}

TEST(ScenarioDocument, GridKeysMustBeNumericKeysOfTheScenario) {
  const Scenario base = load_preset("step");
  EXPECT_NO_THROW(check_grid_keys(base, {parse_grid("controller.K=1:2:2")}, {}));
  try {
    check_grid_keys(base, {parse_grid("controller.KK=1:2:2")}, {"controller.KK=1:2:2"});
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.where(), "--grid controller.KK=1:2:2");
    EXPECT_EQ(e.key(), "controller.KK");
  }
  EXPECT_THROW(check_grid_keys(base, {parse_grid("name=1:2:2")}, {}), ScenarioError);
  EXPECT_THROW(check_grid_keys(
                   base, {parse_grid("controller.K=1:2:2"), parse_grid("controller.K=3:4:2")}, {}),
               ScenarioError);
}

TEST(RunSummary, TextAndJsonCarryEveryMetricOfTheTable) {
  const Scenario s = load_preset("step");
  std::vector<Sample> samples(3);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].t_s = static_cast<double>(i);
    samples[i].error_deg = 1.0;
    samples[i].energy_J = static_cast<double>(i);
  }
  SolverStats stats;
  stats.steps = 42;
  const RunSummary r = summarize(s, samples, 0.0, stats, 1.5);
  const std::string text = summary_text(r);
  const nlohmann::json j = summary_json(r);
  for (const MetricInfo& m : kMetrics) {
    EXPECT_NE(text.find(std::string(m.name)), std::string::npos) << m.name;
    EXPECT_TRUE(j.contains(std::string(m.name))) << m.name;
  }
  EXPECT_EQ(j["solver_steps"].get<long>(), 42);
  EXPECT_DOUBLE_EQ(j["rms_error_deg"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["energy_J"].get<double>(), 2.0);
  EXPECT_EQ(j["scenario"], "step");
}

}  // namespace
}  // namespace smarm
