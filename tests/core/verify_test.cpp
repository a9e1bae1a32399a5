// --verify (core/study/verify.hpp): the perturbations, the spreads and the verdict's rule
// against hand-computed cases, and on the runs issue 24 measured: the two cells of the
// paper's gain plane a hair decides are sensitive, the paper's runs robust.
#include "core/study/verify.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/run_summary.hpp"
#include "core/study/sweep.hpp"

namespace smarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<NamedFigure> one(double x, const char* unit = "deg") { return {{"x", unit, x}}; }

RunMetrics metrics_of(const Scenario& s, double from_s) {
  Simulator sim(s);
  MetricsAccumulator m(from_s);
  sim.stream_to_end([&m](const Sample& x) { m.add(x); });
  return m.result();
}

Verdict verify(const Scenario& s, double from_s, const VerifySettings& v = {}) {
  return verify_run(s, metrics_of(s, from_s), from_s, v, v.perturbations);
}

// The gain plane: controller.K=2:20:20 × controller.Gamma=0.1:1:20 (the grid's own
// values, as parse_grid computes them).
Scenario tracking_at(double K, double Gamma) {
  Scenario s = load_preset("paper-tracking");
  s.controller.set("K", K);
  s.controller.set("Gamma", Gamma);
  return s;
}
double grid_value(double from, double to, int n, int i) {
  return from + (to - from) * static_cast<double>(i) / static_cast<double>(n - 1);
}

TEST(Verify, ASpreadIsTheRangeOverTheBaseRunAndItsPerturbations) {
  const Verdict v = spread_of({one(1.0), one(1.004), one(0.998), one(1.001)}, {});
  ASSERT_EQ(v.figures.size(), 1u);
  EXPECT_DOUBLE_EQ(v.figures[0].value, 1.0);
  EXPECT_DOUBLE_EQ(v.figures[0].low, 0.998);
  EXPECT_DOUBLE_EQ(v.figures[0].high, 1.004);
  EXPECT_NEAR(v.figures[0].spread(), 0.006, 1e-15);
  EXPECT_TRUE(v.robust());
}

TEST(Verify, RobustMeansBelowOnePercentOrAHundredthOfTheUnit) {
  // Small figures: 0.01 in the unit decides.
  EXPECT_TRUE(spread_of({one(0.5), one(0.509)}, {}).robust());
  EXPECT_FALSE(spread_of({one(0.5), one(0.51)}, {}).robust());  // not below: sensitive
  // Large ones: 1 % of the base run's value, whichever sign.
  EXPECT_TRUE(spread_of({one(200.0), one(201.9)}, {}).robust());
  EXPECT_FALSE(spread_of({one(200.0), one(202.0)}, {}).robust());
  EXPECT_TRUE(spread_of({one(-200.0), one(-198.1)}, {}).robust());
  // The cell K 16.21, Γ 0.1: 2.57° against 1.69°.
  const Verdict cell = spread_of({one(2.57), one(1.69)}, {});
  EXPECT_FALSE(cell.robust());
  EXPECT_EQ(cell.sensitive(), std::vector<std::string>{"x"});
}

TEST(Verify, AFigureDefinedInSomeRunsOnlyIsSensitiveAndInNoneIsNot) {
  const Verdict some = spread_of({one(3.0), one(kNaN)}, {});
  EXPECT_TRUE(std::isinf(some.figures[0].spread()));
  EXPECT_FALSE(some.robust());
  const Verdict none = spread_of({one(kNaN), one(kNaN)}, {});
  EXPECT_TRUE(std::isnan(none.figures[0].spread()));
  EXPECT_TRUE(none.robust());
}

TEST(Verify, AFailedPerturbationMakesTheResultSensitive) {
  Verdict v = spread_of({one(1.0), one(1.0)}, {});
  EXPECT_TRUE(v.robust());
  v.failures.push_back("rtol 1e-10, atol 1e-12: solver failed");
  EXPECT_FALSE(v.robust());
  EXPECT_NE(verdict_text(v).find("solver failed"), std::string::npos);
}

TEST(Verify, TheValueIsPrintedToThePlaceOfItsSpread) {
  FigureSpread f{
      .name = "rms_error_deg", .unit = "deg", .value = 0.97612, .low = 0.9741, .high = 0.9788};
  EXPECT_EQ(value_with_spread(f), "0.976 ± 0.005");  // 0.0047 rounded up
  f.low = f.high = f.value;
  EXPECT_EQ(value_with_spread(f), "0.97612 ± 0");
  f.low = 1.69;
  f.high = 2.57;
  f.value = 2.57;
  EXPECT_EQ(value_with_spread(f), "2.6 ± 0.9");
}

TEST(Verify, ThePerturbationsAreTolerancesStepRuleAndJitter) {
  const Scenario base = load_preset("paper-tracking");
  const Scenario tight = perturbed_scenario(base, 0, 1);
  EXPECT_DOUBLE_EQ(tight.solver.rtol, base.solver.rtol / 10.0);
  EXPECT_DOUBLE_EQ(tight.solver.atol, base.solver.atol / 10.0);
  EXPECT_EQ(tight.plant, base.plant);
  const Scenario rule = perturbed_scenario(base, 1, 1);
  EXPECT_EQ(rule.solver.step_growth, 1.5);  // CVODE's own rule
  EXPECT_EQ(rule.plant, base.plant);
  Scenario cvode_rule = base;
  cvode_rule.solver.step_growth = 1.5;
  EXPECT_EQ(perturbed_scenario(cvode_rule, 1, 1).solver.step_growth, 1.1);

  const Scenario jittered = perturbed_scenario(base, 2, 1);
  EXPECT_EQ(jittered.solver, base.solver);
  int moved = 0;
  for (const PlantParameterInfo& p : plant_parameter_table()) {
    const double a = base.plant.*p.member;
    const double b = jittered.plant.*p.member;
    EXPECT_LE(std::abs(b - a), 1e-6 * std::abs(a) * (1 + 1e-12)) << p.key;
    moved += a != b;
    if (a == 0.0) {
      EXPECT_EQ(b, 0.0) << p.key;  // relative: θ_min stays at 0
    }
  }
  EXPECT_GE(moved, static_cast<int>(plant_parameter_table().size()) - 2);
  for (const char* gain : {"K", "alpha", "Gamma"}) {
    const double a = base.controller[gain];
    const double b = jittered.controller[gain];
    EXPECT_NE(a, b) << gain;
    EXPECT_LE(std::abs(b - a), 1e-6 * a * (1 + 1e-12)) << gain;
  }
  // A flag or a choice is not jittered.
  const ControllerKind* kind = find_controller_kind(base.controller.type);
  for (const ControllerParam& p : kind->params) {
    if (p.kind != ParamKind::number) {
      EXPECT_EQ(jittered.controller[p.key], base.controller[p.key]);
    }
  }
}

TEST(Verify, TheSameSeedGivesTheSameJitterAndAnotherSeedAnother) {
  const Scenario base = load_preset("paper-tracking");
  EXPECT_EQ(perturbed_scenario(base, 2, 7), perturbed_scenario(base, 2, 7));
  EXPECT_NE(perturbed_scenario(base, 2, 7), perturbed_scenario(base, 2, 8));
  EXPECT_NE(perturbed_scenario(base, 2, 7), perturbed_scenario(base, 3, 7));
}

TEST(Verify, NothingPerturbedGivesZeroSpread) {
  Scenario s = load_preset("step");
  s.duration_s = 5.0;
  // No perturbation: the base run alone.
  const Verdict none = verify(s, 0.0, {.perturbations = 0});
  ASSERT_FALSE(none.figures.empty());
  for (const FigureSpread& f : none.figures) {
    if (std::isfinite(f.value)) {
      EXPECT_EQ(f.spread(), 0.0) << f.name;
    }
  }
  EXPECT_TRUE(none.robust());
  // The identity: the same scenario run again is the same bits.
  const RunMetrics m = metrics_of(s, 0.0);
  const Verdict same = spread_of({metric_figures(m), metric_figures(metrics_of(s, 0.0))}, {});
  for (const FigureSpread& f : same.figures) {
    if (std::isfinite(f.value)) {
      EXPECT_EQ(f.spread(), 0.0) << f.name;
    }
  }
  // The solver's work is not a figure of the model: it differs under any perturbation.
  EXPECT_EQ(none.find("solver_steps"), nullptr);
  EXPECT_EQ(none.find("wall_time_ms"), nullptr);
  EXPECT_NE(none.find("rms_error_deg"), nullptr);
}

TEST(Verify, TheSummaryPrintsEachMetricWithItsSpreadAndTheVerdict) {
  Scenario s = load_preset("step");
  s.duration_s = 5.0;
  const RunMetrics m = metrics_of(s, 0.0);
  RunSummary summary;
  summary.scenario = s.name;
  summary.metrics = m;
  summary.verdict = spread_of({metric_figures(m), metric_figures(m)}, {.perturbations = 1});
  const std::string text = summary_text(summary);
  EXPECT_NE(text.find(" ± 0 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("verdict: robust (1 perturbation, seed 1)"), std::string::npos) << text;
  const nlohmann::json j = summary_json(summary);
  EXPECT_EQ(j["verify"]["robust"], true);
  EXPECT_EQ(j["verify"]["spreads"]["rms_error_deg"], 0.0);
}

// The measurements (`smarm sweep --preset paper-tracking --grid controller.K=2:20:20
// --grid controller.Gamma=0.1:1:20 --metrics-from 120`, defaults against tight tolerances).
TEST(VerifySlow, TheTwoCellsAHairDecidesAreSensitive) {
  struct Cell {
    int k, gamma;
  };
  for (const Cell c : {Cell{15, 0}, Cell{10, 1}}) {
    const double K = grid_value(2, 20, 20, c.k);
    const double Gamma = grid_value(0.1, 1, 20, c.gamma);
    SCOPED_TRACE("K " + std::to_string(K) + ", Gamma " + std::to_string(Gamma));
    const Verdict v = verify(tracking_at(K, Gamma), 120.0);
    EXPECT_FALSE(v.robust()) << verdict_text(v);
    const auto names = v.sensitive();
    EXPECT_NE(std::find(names.begin(), names.end(), "rms_error_deg"), names.end())
        << verdict_text(v);
    // The issue saw the two outcomes 0.8° apart in each.
    EXPECT_GT(v.find("rms_error_deg")->spread(), 0.3);
  }
  // …and the issue's own numbers for them: K 16.21052632 and K 11.47368421.
  EXPECT_FALSE(verify(tracking_at(16.21052632, 0.1), 120.0).robust());
  EXPECT_FALSE(verify(tracking_at(11.47368421, grid_value(0.1, 1, 20, 1)), 120.0).robust());
}

// The spread of the paper's tracking error is small (below 0.05°) under either branch rule;
// what it is made of differs. Under the stress-shifted rule the run is robust. Under the
// paper's rule the solver's perturbations agree to the convergence table's 0.01° (docs/model.md
// §6), and the jitter of 1e-6 moves the error by about 0.013°: that run is the model's
// ill-conditioned one (docs/model.md §10), not a solver's artefact.
TEST(VerifySlow, ThePaperRunsSpreadLittleAndTheStressRuleRunIsRobust) {
  for (const char* preset : {"paper-tracking", "paper-tracking-stress-rule"}) {
    SCOPED_TRACE(preset);
    const Verdict v = verify(load_preset(preset), 120.0);
    EXPECT_LT(v.find("rms_error_deg")->spread(), 0.05) << verdict_text(v);
    EXPECT_LT(v.find("max_error_deg")->spread(), 0.05) << verdict_text(v);
  }
  const Verdict stress = verify(load_preset("paper-tracking-stress-rule"), 120.0);
  EXPECT_TRUE(stress.robust()) << verdict_text(stress);
  // The solver's two perturbations alone (no jitter): the convergence table's agreement.
  const Verdict solver = verify(load_preset("paper-tracking"), 120.0, {.perturbations = 2});
  EXPECT_LT(solver.find("rms_error_deg")->spread(), 0.01) << verdict_text(solver);
  EXPECT_LT(solver.find("max_error_deg")->spread(), 0.01) << verdict_text(solver);
}

// The two regimes the issue found outside the convergence table (docs/model.md §10): latent
// heat at a 40 s period, where the tightest tolerances differ by 0.55° and the solver's own
// perturbations move the RMS error by 0.3°, and 30 °C air, where CVODE's lazier step rule is
// 0.15° from the limit. Neither converges as the spec asks (0.1°): both must be flagged.
TEST(VerifySlow, TheRegimesThatDoNotConvergeAreFlagged) {
  Scenario latent = load_preset("paper-tracking");
  latent.plant.latent_heat = true;
  latent.reference->period_s = 40.0;
  const Verdict solver_only = verify(latent, 120.0, {.perturbations = 2});
  EXPECT_FALSE(solver_only.robust()) << verdict_text(solver_only);
  EXPECT_GT(solver_only.find("rms_error_deg")->spread(), 0.1) << verdict_text(solver_only);
  Scenario air = load_preset("paper-tracking");
  air.plant.T_amb_C = 30.0;
  const Verdict v = verify(air, 120.0);
  EXPECT_FALSE(v.robust()) << verdict_text(v);
  const auto names = v.sensitive();
  EXPECT_NE(std::find(names.begin(), names.end(), "rms_error_deg"), names.end()) << verdict_text(v);
}

// A small grid of the gain plane about the paper's point, twice: the same verdicts and
// spreads; and each row's verdict is the verdict of that run alone.
TEST(VerifySlow, ASweepsVerdictsAreTheSameTwiceAndTheSingleRunsOnes) {
  nlohmann::json doc = scenario_to_json(load_preset("paper-tracking"));
  doc["duration_s"] = 150.0;
  const std::vector<GridAxis> axes{parse_grid("controller.K=10:16.21052632:2"),
                                   parse_grid("controller.Gamma=0.1:0.2:2")};
  std::vector<std::string> tables;
  std::vector<SweepRow> rows;
  for (int pass = 0; pass < 2; ++pass) {
    Sweep sw(doc, "test", {}, axes, 120.0);
    sw.set_verify(VerifySettings{});
    const std::atomic<bool> stop{false};
    rows = sw.run(2, stop);
    std::ostringstream csv;
    write_sweep_csv(csv, sw, rows);
    tables.push_back(csv.str());
  }
  EXPECT_EQ(tables[0], tables[1]);
  EXPECT_NE(tables[0].find("rms_error_deg_spread"), std::string::npos);
  EXPECT_NE(tables[0].find(",robust,error"), std::string::npos);
  std::size_t sensitive = 0;
  for (const SweepRow& row : rows) {
    ASSERT_TRUE(row.verdict) << row.error;
    Scenario s = scenario_from_json(doc, "test");
    s.controller.set("K", row.grid_values[0]);
    s.controller.set("Gamma", row.grid_values[1]);
    const Verdict alone = verify(s, 120.0);
    EXPECT_EQ(row.verdict->robust(), alone.robust()) << row.grid_values[0];
    EXPECT_EQ(row.verdict->find("rms_error_deg")->spread(), alone.find("rms_error_deg")->spread());
    sensitive += !alone.robust();
  }
  EXPECT_EQ(tally(rows).sensitive, sensitive);
}

}  // namespace
}  // namespace smarm
