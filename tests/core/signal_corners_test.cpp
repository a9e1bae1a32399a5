// Breakpoints of the reference and the voltage program that land within rounding of an
// output time, of each other or of the present must never stall or fail the solver
// (docs/model.md §6). Periods, starts and rise times are drawn on and near the output
// grid, where the rounding coincidences live, and anywhere in their valid ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/ode_system.hpp"

namespace smarm {
namespace {

// A value on the 10 ms output grid, nudged by a few rounding units either way, or anywhere.
double nasty_time(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_int_distribution<int> pick(0, 3);
  std::uniform_real_distribution<double> anywhere(lo, hi);
  const int k = static_cast<int>(std::round(anywhere(rng) * 100.0));
  double t = std::max(lo, k / 100.0);
  switch (pick(rng)) {
    case 0:
      return t;
    case 1:
      for (int i = 0; i < 2; ++i) t = std::nextafter(t, 0.0);
      return std::max(lo, t);
    case 2:
      return std::nextafter(t, 1e9);
    default:
      return anywhere(rng);
  }
}

void run_without_failure(const Scenario& s, const std::string& what) {
  Simulator sim(s);
  try {
    const auto samples = sim.run_to_end();
    ASSERT_FALSE(samples.empty());
    for (std::size_t i = 1; i < samples.size(); ++i) {
      ASSERT_GT(samples[i].t_s, samples[i - 1].t_s) << what << ": sample times must increase";
    }
    EXPECT_DOUBLE_EQ(samples.back().t_s, s.duration_s) << what;
  } catch (const SolverError& e) {
    FAIL() << what << ": solver failed at t = " << e.t_s() << " s: " << e.what();
  }
}

TEST(SignalCorners, RandomReferencesNeverFailTheSolver) {
  std::mt19937_64 rng(20261213);
  for (int trial = 0; trial < 120; ++trial) {
    Scenario s = load_preset("step");
    s.duration_s = nasty_time(rng, 2.0, 6.0);
    SignalSpec& r = *s.reference;
    const SignalType types[] = {SignalType::square, SignalType::triangle, SignalType::ramp,
                                SignalType::step};
    r.type = types[trial % 4];
    r.offset = 20.0;
    r.amplitude = 10.0;
    r.period_s = nasty_time(rng, kMinSignalTime_s, 3.0);
    r.start_s = nasty_time(rng, 0.0, 2.0);
    r.rise_time_s = nasty_time(rng, kMinSignalTime_s, 2.0);
    run_without_failure(s, "reference " + std::string(to_string(r.type)) + " period " +
                               std::to_string(r.period_s) + " start " + std::to_string(r.start_s) +
                               " rise " + std::to_string(r.rise_time_s) + " duration " +
                               std::to_string(s.duration_s));
  }
}

TEST(SignalCorners, RandomVoltageProgramsNeverFailTheSolver) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    Scenario s = load_preset("paper-hysteresis");
    s.duration_s = nasty_time(rng, 2.0, 6.0);
    SignalSpec& v = s.controller.voltage;
    const SignalType types[] = {SignalType::square, SignalType::triangle, SignalType::ramp};
    v.type = types[trial % 3];
    v.offset = 4.0;
    v.amplitude = 3.0;
    v.period_s = nasty_time(rng, kMinSignalTime_s, 3.0);
    v.start_s = nasty_time(rng, 0.0, 2.0);
    v.rise_time_s = nasty_time(rng, kMinSignalTime_s, 2.0);
    run_without_failure(s, "voltage " + std::string(to_string(v.type)) + " period " +
                               std::to_string(v.period_s) + " start " + std::to_string(v.start_s));
  }
}

// The cases of the bug report, exactly.
TEST(SignalCorners, TheReportedPeriodsAndStartsRun) {
  for (double period : {0.3, 1.1, 2.2, 1.0, 3.0}) {
    Scenario s = load_preset("step");
    s.duration_s = 20.0;
    s.reference->type = SignalType::square;
    s.reference->period_s = period;
    run_without_failure(s, "square period " + std::to_string(period));
  }
  Scenario ramp = load_preset("step");
  ramp.reference->type = SignalType::ramp;
  ramp.reference->start_s = 0.3;
  ramp.reference->rise_time_s = 0.6;
  run_without_failure(ramp, "ramp 0.3 + 0.6");
  Scenario step = load_preset("step");
  step.reference->start_s = 0.9999999999999999;
  run_without_failure(step, "step at 1 - 1 ulp");
  Scenario end = load_preset("step");
  end.duration_s = 0.1 + 0.2;  // 0.30000000000000004: one sample at the end, not two
  Simulator sim(end);
  const auto samples = sim.run_to_end();
  EXPECT_EQ(samples.size(), 31u);
}

}  // namespace
}  // namespace smarm
