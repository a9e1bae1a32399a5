// The branch memory read back from ξ's samples (docs/model.md §3.7): the same as the memory
// the quasi-static phase model keeps, and the scales that reproduce a simulated run's ξ on
// its branches (eq. 7–8) wherever ξ moves.
#include "core/model/sampled_phase_memory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/base/units.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

void expect_same(const PhaseMemory& read, const PhaseMemory& kept, int step) {
  EXPECT_EQ(read.xi, kept.xi) << "step " << step;
  EXPECT_EQ(read.last_moved, kept.last_moved) << "step " << step;
  // A scale only matters once its branch has moved ξ; before that both read the present ξ.
  for (const Direction d : {Direction::heating, Direction::cooling}) {
    EXPECT_EQ(read.scale(d), kept.scale(d)) << "step " << step;
  }
}

TEST(SampledPhaseMemory, AtTheStartIsThePlantsStart) {
  const SampledPhaseMemory m;
  EXPECT_EQ(m.memory().xi, 1.0);
  EXPECT_FALSE(m.memory().last_moved.has_value());
  EXPECT_EQ(m.memory().scale(Direction::heating), 1.0);
}

TEST(SampledPhaseMemory, AgreesWithTheQuasiStaticModelThroughRandomReversals) {
  const PlantParameters p;
  QuasiStaticPhase q(p, 25.0);
  SampledPhaseMemory read;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> target(50.0, 110.0);
  std::uniform_real_distribution<double> stress(0.0, 150e6);
  double T = 25.0;
  int step = 0;
  for (int leg = 0; leg < 200; ++leg) {
    const double to = target(rng);
    const double sigma = stress(rng);
    // Slowly, so that a branch moves ξ in many steps.
    for (int k = 1; k <= 40; ++k, ++step) {
      read.add(q.step(T + (to - T) * k / 40.0, sigma));
      expect_same(read.memory(), q.memory(), step);
    }
    T = to;
  }
  EXPECT_TRUE(q.memory().last_moved.has_value());
}

TEST(SampledPhaseMemory, IgnoresALogsMissingValues) {
  SampledPhaseMemory m;
  m.add(0.8);
  m.add(std::nan(""));
  m.add(0.8);
  EXPECT_EQ(m.memory().xi, 0.8);
  EXPECT_EQ(m.memory().last_moved, Direction::heating);
}

// The simulator keeps its memory to itself. What it shows: while the heating branch follows,
// ξ is eq. (7) at the sample's T and σ with the branch's scale ξ_M, and while the cooling
// branch follows, eq. (8) with ξ_A; those must be the scales read back. A branch surely
// follows at a sample when ξ moved its way in the intervals on both sides and T and x moved
// its way too (no turn in between that could have released it, docs/model.md §3.2).
TEST(SampledPhaseMemory, ItsScalesPutASimulatedRunsXiOnItsBranches) {
  Scenario s = load_preset("paper-tracking");  // partial transformations, reversals inside
  s.duration_s = 120.0;
  Simulator sim(s);
  const std::vector<Sample> samples = sim.run_to_end();
  auto x_of = [&](const Sample& x, Direction d) {
    return shifted_temperature_C(s.plant, d, x.temperature_C, x.stress_MPa * units::kPaPerMPa);
  };
  SampledPhaseMemory read;
  read.add(samples[0].martensite);
  int checked = 0;
  int partial = 0;
  for (std::size_t i = 1; i + 1 < samples.size(); ++i) {
    const Sample& a = samples[i - 1];
    const Sample& x = samples[i];
    const Sample& b = samples[i + 1];
    read.add(x.martensite);
    const PhaseMemory& m = read.memory();
    for (const Direction d : {Direction::heating, Direction::cooling}) {
      const double way = d == Direction::heating ? 1.0 : -1.0;  // x rises heating
      const bool follows =
          way * (a.martensite - x.martensite) > 0.0 && way * (x.martensite - b.martensite) > 0.0 &&
          way * (x.temperature_C - a.temperature_C) > 0.0 &&
          way * (b.temperature_C - x.temperature_C) > 0.0 &&
          way * (x_of(x, d) - x_of(a, d)) > 0.0 && way * (x_of(b, d) - x_of(x, d)) > 0.0;
      if (!follows) continue;
      const double scale = d == Direction::heating ? m.xi_M : m.xi_A;
      const double branch =
          branch_value(s.plant, d, scale, x.temperature_C, x.stress_MPa * units::kPaPerMPa).xi;
      EXPECT_NEAR(x.martensite, branch, 1e-9) << "t = " << x.t_s;
      ++checked;
      if (scale > 1e-6 && scale < 1.0 - 1e-6) ++partial;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(partial, 50);  // scales other than the full ones were read back and checked
}

}  // namespace
}  // namespace smarm
