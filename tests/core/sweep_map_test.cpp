// `smarm sweep --map` (core/study/sweep_map.hpp): what can be mapped, the keys' units from
// the tables of docs/model.md, and the cells laid out as the sweep's rows with the
// sensitive ones marked.
#include "core/study/sweep_map.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/scenario/presets.hpp"

namespace smarm {
namespace {

SweepPlan plan_of(std::vector<GridAxis> grid, std::vector<SampleAxis> sampled = {}) {
  const std::size_t samples = sampled.empty() ? 0 : 4;
  return SweepPlan{std::move(grid), std::move(sampled), samples, 1};
}

TEST(SweepMap, OnlyATwoAxisGridAndAMetricOfTheCsvMap) {
  const GridAxis k = parse_grid("controller.K=1:2:2");
  const GridAxis g = parse_grid("controller.Gamma=1:2:2");
  EXPECT_NO_THROW(check_sweep_map(plan_of({k, g}), "rms_error_deg"));
  EXPECT_THROW(check_sweep_map(plan_of({k}), "rms_error_deg"), std::invalid_argument);
  EXPECT_THROW(
      check_sweep_map(plan_of({k, g, parse_grid("controller.alpha=1:2:2")}), "rms_error_deg"),
      std::invalid_argument);
  EXPECT_THROW(check_sweep_map(plan_of({k, g}, {SampleAxis{"plant.T_amb_C"}}), "rms_error_deg"),
               std::invalid_argument);
  try {
    check_sweep_map(plan_of({k, g}), "rms");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--map rms: not a metric (one of rms_error_deg"),
              std::string::npos)
        << e.what();
  }
  // The wall time is not in a sweep's CSV either.
  EXPECT_THROW(check_sweep_map(plan_of({k, g}), "wall_time_ms"), std::invalid_argument);
}

TEST(SweepMap, TheAxesCarryTheUnitsOfTheModelsTables) {
  const Scenario s = load_preset("paper-tracking");
  // docs/model.md §2 (T_amb in °C, k_s in N m/rad) and §4.1 (K in V s/rad).
  EXPECT_EQ(key_unit(s, "plant.T_amb_C"), "°C");
  EXPECT_EQ(key_unit(s, "plant.k_s_Nm_per_rad"), "N m/rad");
  EXPECT_EQ(key_unit(s, "reference.period_s"), "s");
  EXPECT_EQ(key_unit(s, "plant.no_such_key"), "");
  EXPECT_NE(key_unit(s, "controller.K").find("V"), std::string::npos)
      << key_unit(s, "controller.K");
}

TEST(SweepMap, EachCellIsItsRowAndTheSensitiveOnesAreHatched) {
  nlohmann::json doc = scenario_to_json(load_preset("step"));
  doc["duration_s"] = 3.0;
  Sweep sw(doc, "test", {},
           {parse_grid("controller.K=2:6:3"), parse_grid("controller.Gamma=1:2:2")}, 0.0);
  const std::atomic<bool> stop{false};
  std::vector<SweepRow> rows = sw.run(1, stop);
  // A verdict by hand on the row of K 4, Γ 2 (index 1·2 + 1): that cell, and only it, hatched.
  rows[3].verdict =
      spread_of({{{"rms_error_deg", "deg", 1.0}}, {{"rms_error_deg", "deg", 2.0}}}, {});
  rows[2].verdict = spread_of({{{"rms_error_deg", "deg", 1.0}}}, {});
  const HeatMap map = sweep_heat_map(sw, rows, load_preset("step"), "max_error_deg");
  ASSERT_EQ(map.x, (std::vector<double>{2.0, 4.0, 6.0}));
  ASSERT_EQ(map.y, (std::vector<double>{1.0, 2.0}));
  ASSERT_EQ(map.value.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(map.value[i], rows[i].metrics->max_error_deg) << i;
    EXPECT_EQ(map.hatched[i], i == 3 ? 1 : 0) << i;
  }
  EXPECT_EQ(map.value_label, "max_error_deg (deg)");
  EXPECT_EQ(map.x_label.rfind("controller.K (", 0), 0u) << map.x_label;
  EXPECT_FALSE(map.verified);  // the sweep itself ran without --verify
  // A row that did not finish is a grey cell.
  rows[5].finished = false;
  rows[5].metrics.reset();
  EXPECT_TRUE(std::isnan(sweep_heat_map(sw, rows, load_preset("step"), "max_error_deg").value[5]));
}

}  // namespace
}  // namespace smarm
