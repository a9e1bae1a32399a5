// Near-grazings (core/sim/grazing_watch.hpp, docs/model.md §10): the turn of a switching
// function found from three steps against hand-computed parabolas, what counts as a graze
// and what does not, and the runs issue 24 names: the paper's rule grazes where the outcome
// is decided (docs/model.md §6: after t = 135 s on paper-tracking), the stress-shifted rule,
// which needs no jump, and a wire heated at a constant voltage do not.
#include "core/sim/grazing_watch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "core/control/controller_registry.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

GrazingGaps heating_drive(double g) {
  GrazingGaps gaps;
  gaps.heating_drive = g;
  return gaps;
}

// The watch fed g at t0, t0 + dt, … up to t1 as the heating branch's drive.
GrazingLog watch(const std::function<double(double)>& g, double t0, double t1, double dt) {
  GrazingWatch w;
  for (double t = t0; t <= t1 + 1e-12; t += dt) w.add(t, heating_drive(g(t)));
  return w.log();
}

TEST(GrazingWatch, ATurnIsTheVertexOfTheParabolaThroughThreeSteps) {
  // g = (t − 1.25)² + c at t = 0, 1, 2: the vertex at 1.25, the value c.
  const double c = 3e-9;
  const auto turn = turn_of({0.0, 1.0, 2.0}, {1.5625 + c, 0.0625 + c, 0.5625 + c});
  ASSERT_TRUE(turn);
  EXPECT_NEAR(turn->t_s, 1.25, 1e-12);
  EXPECT_NEAR(turn->value, c, 1e-12);
  // A maximum too: −(t − 0.5)² at t = 0, 1, 3 (uneven steps): vertex 0.5, value 0.
  const auto top = turn_of({0.0, 1.0, 3.0}, {-0.25, -0.25, -6.25});
  EXPECT_FALSE(top);  // flat to the middle point: not a turn there
  const auto peak = turn_of({0.0, 0.75, 3.0}, {-0.25, -0.0625, -6.25});
  ASSERT_TRUE(peak);
  EXPECT_NEAR(peak->t_s, 0.5, 1e-12);
  EXPECT_NEAR(peak->value, 0.0, 1e-12);
  // Monotone: no turn.
  EXPECT_FALSE(turn_of({0.0, 1.0, 2.0}, {-1.0, 0.5, 2.0}));
}

TEST(GrazingWatch, ADriveThatTurnsWithinAHairOfZeroGrazes) {
  // A drive rising to 2e-7 of its terms and falling back, sampled every 10 ms.
  const GrazingLog near =
      watch([](double t) { return -(t - 1.0) * (t - 1.0) - 2e-7; }, 0.0, 2.0, 0.01);
  EXPECT_EQ(near.count, 1);
  EXPECT_EQ(near.by_kind[static_cast<std::size_t>(GrazingKind::heating_drive)], 1);
  ASSERT_EQ(near.listed.size(), 1u);
  EXPECT_NEAR(near.listed[0].t_s, 1.0, 1e-9);
  EXPECT_NEAR(near.listed[0].gap, -2e-7, 1e-12);
  // Turning back at 1e-3 of its terms is far from a graze.
  EXPECT_EQ(watch([](double t) { return -(t - 1.0) * (t - 1.0) - 1e-3; }, 0.0, 2.0, 0.01).count, 0);
  // A crossing that goes on is a decision, not a graze.
  EXPECT_EQ(watch([](double t) { return 1e-3 * (t - 1.0); }, 0.0, 2.0, 0.01).count, 0);
  // A crossing at speed that a jump answers at once (the sawtooth): the solver restarts at
  // the crossing and the drive falls back. The jump turned it, not a hair: no graze.
  GrazingWatch tooth;
  for (double t = 0.0; t < 1.0; t += 0.01) tooth.add(t, heating_drive(1e-3 * (t - 1.0)));
  tooth.add(1.0, heating_drive(1e-11));
  tooth.restart();
  for (double t = 1.01; t < 2.0; t += 0.01) tooth.add(t, heating_drive(-1e-3 * (t - 1.0)));
  EXPECT_EQ(tooth.log().count, 0);
  // A crossing that only just crossed: the drive slowing down to turn 1e-8 beyond zero
  // (g = 1e-8 − (t − 1)², crossing at t = 1 − 1e-4), the solver restarting there.
  GrazingWatch just;
  const auto g = [](double t) { return 1e-8 - (t - 1.0) * (t - 1.0); };
  for (double t = 0.9; t < 0.9999 - 0.005; t += 0.01) just.add(t, heating_drive(g(t)));
  just.add(0.9999, heating_drive(g(0.9999)));
  just.restart();
  ASSERT_EQ(just.log().count, 1);
  EXPECT_NEAR(just.log().listed[0].t_s, 1.0, 1e-9);
  EXPECT_NEAR(just.log().listed[0].gap, 1e-8, 1e-12);
}

TEST(GrazingWatch, TurnsInQuickSuccessionAreOneGrazingAndAFunctionThatStopsApplyingForgets) {
  // Two turns 3 ms apart, then one 1 s later: two grazings, three turns. (The dips between
  // are turns away from zero, far from it.)
  GrazingWatch w;
  const double ts[] = {0.000, 0.001, 0.002, 0.004, 0.006, 0.007, 0.999, 1.000, 1.001};
  const double gs[] = {-1e-4, -1e-8, -1e-4, -1e-9, -1e-4, -2e-4, -1e-4, -1e-8, -1e-4};
  for (int i = 0; i < 9; ++i) w.add(ts[i], heating_drive(gs[i]));
  EXPECT_EQ(w.log().count, 2);
  EXPECT_EQ(w.log().turns, 3);
  ASSERT_EQ(w.log().listed.size(), 2u);
  EXPECT_EQ(w.log().listed[0].turns, 2);
  EXPECT_NEAR(w.log().listed[0].gap, -1e-9, 1e-15);  // the nearest of the two
  EXPECT_NEAR(w.log().listed[1].t_s, 1.0, 1e-12);
  // The same, with the drive not applying at the middle step: no three steps in a row.
  GrazingWatch gap;
  gap.add(0.0, heating_drive(-1e-4));
  gap.add(0.001, heating_drive(kNaN));
  gap.add(0.002, heating_drive(-1e-8));
  gap.add(0.003, heating_drive(-1e-4));
  EXPECT_EQ(gap.log().count, 0);
  // A restart forgets the steps before (the input may have stepped).
  GrazingWatch cut;
  cut.add(0.0, heating_drive(-1e-4));
  cut.add(0.001, heating_drive(-1e-8));
  cut.restart();
  cut.add(0.002, heating_drive(-1e-4));
  EXPECT_EQ(cut.log().count, 0);
}

TEST(GrazingWatch, TheLogCountsEveryGrazingAndListsTheFirstHundred) {
  GrazingWatch w;
  double t = 0.0;
  for (int i = 0; i < 150; ++i, t += 1.0) {
    w.add(t, heating_drive(-1e-4));
    w.add(t + 0.001, heating_drive(-1e-8));
    w.add(t + 0.002, heating_drive(-1e-4));
    w.restart();
  }
  EXPECT_EQ(w.log().count, 150);
  EXPECT_EQ(w.log().listed.size(), kMaxListedGrazings);
  EXPECT_NEAR(w.log().listed.back().t_s, 99.001, 1e-6);
}

TEST(GrazingGaps, AtTheStartOnlyTheHeatingTakeOverApplies) {
  // T = T_amb = 25 °C, σ = 0, ξ = 1 held with ξ_M = 1: the heating branch takes over at
  // x_A = A_s (eq. 7: ξ_M/2 (cos 0 + 1) = 1), 63 K away; neither branch pending or followed.
  const PlantParameters p;
  const Plant plant(p);
  const GrazingGaps g = plant.grazing_gaps(plant.initial_state(), 0.0);
  EXPECT_NEAR(g.heating_take_over_K, 25.0 - 88.0, 1e-9);
  EXPECT_TRUE(std::isnan(g.heating_drive));
  EXPECT_TRUE(std::isnan(g.cooling_drive));
}

TEST(GrazingRuns, ThePapersRuleGrazesWhereItsOutcomeIsDecided) {
  Simulator sim(load_preset("paper-tracking"));
  sim.run_to_end();
  const GrazingLog& g = sim.grazings();
  EXPECT_GT(g.count, 0);
  // docs/model.md §6: the other outcome of a grazing after t = 135 s under other step rules.
  bool around_135 = false;
  for (const Grazing& x : g.listed) {
    around_135 |= x.t_s > 125.0 && x.t_s < 140.0;
    EXPECT_LE(std::abs(x.gap), kGrazingDriveMargin);
  }
  EXPECT_TRUE(around_135);
  // The cell K 16.21, Γ 0.1 grazes within the metrics' window.
  Scenario cell = load_preset("paper-tracking");
  cell.controller.set("K", 2.0 + 18.0 * 15.0 / 19.0);
  cell.controller.set("Gamma", 0.1);
  Simulator cell_sim(cell);
  cell_sim.run_to_end();
  bool in_window = false;
  for (const Grazing& x : cell_sim.grazings().listed) in_window |= x.t_s >= 120.0;
  EXPECT_TRUE(in_window);
}

TEST(GrazingRuns, NeitherTheStressRuleNorAConstantVoltageGrazes) {
  // The stress-shifted rule never needs a jump (docs/model.md §3.2).
  Simulator stress(load_preset("paper-tracking-stress-rule"));
  stress.run_to_end();
  EXPECT_EQ(stress.grazings().count, 0);
  // 3 V: T rises to its steady 134.74 °C and settles without turning (docs/model.md §9).
  Scenario s;
  s.duration_s = 60.0;
  s.controller = default_controller_settings("open_loop");
  s.controller.voltage.type = SignalType::constant;
  s.controller.voltage.offset = 3.0;
  s.reference.reset();
  Simulator steady(s);
  steady.run_to_end();
  EXPECT_EQ(steady.grazings().count, 0);
}

}  // namespace
}  // namespace smarm
