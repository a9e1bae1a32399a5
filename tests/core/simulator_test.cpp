// Whole runs against the paper and docs/model.md §9, and the stepping API the GUI relies on.
#include "core/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <functional>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/scenario/presets.hpp"
#include "core/sim/metrics.hpp"
#include "tests/core/phase_invariants.hpp"

namespace smarm {
namespace {

// The adaptive law's one state, β̂ (V).
double beta_hat(const Sample& x) { return x.controller_state[0]; }

constexpr double kPi = std::numbers::pi;

// A fixture that fails a test on any CVODE warning and checks invariants of every run.
class SimulatorTest : public ::testing::Test {
 protected:
  std::vector<Sample> run(const Scenario& s) {
    Simulator sim(s);
    auto samples = sim.run_to_end();
    const SolverStats st = sim.stats();
    EXPECT_EQ(st.warnings, 0) << s.name << ": CVODE warned";
    check_invariants(s, samples);
    return samples;
  }

  static void check_invariants(const Scenario& s, const std::vector<Sample>& samples) {
    const double deg = 180.0 / kPi;
    for (const Sample& x : samples) {
      ASSERT_GE(x.stress_MPa, -1e-9) << "the wire pushed at t = " << x.t_s;
      ASSERT_GE(x.martensite, -1e-9);
      ASSERT_LE(x.martensite, 1.0 + 1e-9);
      ASSERT_GE(x.theta_deg, s.plant.theta_min_rad * deg - 1.0) << "through the lower stop";
      ASSERT_LE(x.theta_deg, s.plant.theta_max_rad * deg + 1.0) << "through the upper stop";
      ASSERT_GE(x.voltage_V, s.actuator.v_min_V);
      ASSERT_LE(x.voltage_V, s.actuator.v_max_V);
    }
    testing::expect_phase_invariants(s.plant, samples, s.name);
  }
};

// θ at the sample nearest to the given voltage, on the rising or falling half of a period.
double theta_at_voltage(const std::vector<Sample>& s, double t0, double t1, double V) {
  const Sample* best = nullptr;
  for (const Sample& x : s) {
    if (x.t_s < t0 || x.t_s >= t1) continue;
    if (!best || std::abs(x.voltage_V - V) < std::abs(best->voltage_V - V)) best = &x;
  }
  return best->theta_deg;
}

TEST_F(SimulatorTest, OpenLoopTriangleShowsAHysteresisLoop) {
  const auto s = run(load_preset("paper-hysteresis"));
  ASSERT_EQ(s.size(), 48001u);
  // Third period (240–360 s): the arm is higher on the cooling half at the same voltage.
  double widest = 0.0;
  for (double V : {2.4, 2.6, 2.8, 3.0}) {
    const double up = theta_at_voltage(s, 240.0, 300.0, V);
    const double down = theta_at_voltage(s, 300.0, 360.0, V);
    EXPECT_GT(down, up) << V;
    widest = std::max(widest, down - up);
  }
  EXPECT_GT(widest, 20.0);
  // θ rises on heating at about 100–130 °C and falls on cooling at about 90–60 °C.
  auto temperature_where_theta_crosses = [&](double t0, double t1, double theta) {
    for (std::size_t i = 1; i < s.size(); ++i) {
      if (s[i].t_s < t0 || s[i].t_s >= t1) continue;
      if ((s[i - 1].theta_deg - theta) * (s[i].theta_deg - theta) <= 0.0) return s[i].temperature_C;
    }
    return std::nan("");
  };
  const double T_rise = temperature_where_theta_crosses(240.0, 300.0, 30.0);
  const double T_fall = temperature_where_theta_crosses(300.0, 360.0, 30.0);
  EXPECT_GT(T_rise, 100.0);
  EXPECT_LT(T_rise, 135.0);
  EXPECT_GT(T_fall, 60.0);
  EXPECT_LT(T_fall, 95.0);
  // The rate form does not close the first cycle: the arm ends it about 7° up (docs/model.md §3).
  EXPECT_NEAR(theta_at_voltage(s, 110.0, 120.0, 0.0), 7.0, 3.0);
}

TEST_F(SimulatorTest, PaperTrackingPresetTracksTheSine) {
  const auto s = run(load_preset("paper-tracking"));
  const RunMetrics m = compute_metrics(s, 120.0);
  EXPECT_LT(m.rms_error_deg, 2.0);  // docs/model.md §9: about 1.0°
  EXPECT_LT(m.max_error_deg, 5.0);  // about 3.3°
  // After the start-up the wire stays within about 60–120 °C.
  EXPECT_LT(m.peak_temperature_C, 130.0);
  for (const Sample& x : s) {
    if (x.t_s >= 120.0) {
      ASSERT_GT(x.temperature_C, 50.0);
    }
  }
}

TEST_F(SimulatorTest, PaperTrackingStartUpIsViolent) {
  const auto s = run(load_preset("paper-tracking"));
  // V sits at the 10 V limit for most of the first second while β̂ winds up.
  for (const Sample& x : s) {
    if (x.t_s <= 0.8) {
      ASSERT_DOUBLE_EQ(x.voltage_V, 10.0) << x.t_s;
    }
  }
  double peak_T = 0.0;
  double peak_sigma = 0.0;
  for (const Sample& x : s) {
    if (x.t_s > 60.0) break;
    peak_T = std::max(peak_T, x.temperature_C);
    peak_sigma = std::max(peak_sigma, x.stress_MPa);
  }
  EXPECT_NEAR(peak_T, 350.0, 25.0);      // docs/model.md §9: about 350 °C
  EXPECT_NEAR(peak_sigma, 870.0, 80.0);  // and 870 MPa
}

TEST_F(SimulatorTest, FasterReferenceTracksClearlyWorse) {
  Scenario fast = load_preset("paper-tracking");
  fast.reference->period_s = 20.0;
  const double slow_rms = compute_metrics(run(load_preset("paper-tracking")), 120.0).rms_error_deg;
  const double fast_rms = compute_metrics(run(fast), 120.0).rms_error_deg;
  EXPECT_GT(fast_rms, 5.0);
  EXPECT_GT(fast_rms, 4.0 * slow_rms);
}

TEST_F(SimulatorTest, StepWithGentlerGainsSettles) {
  Scenario s = load_preset("step");
  s.controller.set("K", 5.0);
  s.controller.set("alpha", 1.0);
  s.controller.set("Gamma", 2.0);
  const auto samples = run(s);
  for (const Sample& x : samples) {
    if (x.t_s >= 50.0) {
      ASSERT_LT(std::abs(x.error_deg), 0.5) << x.t_s;
    }
  }
}

TEST_F(SimulatorTest, StepWithThePapersGainsLimitCycles) {
  const auto samples = run(load_preset("step"));
  double lo = 1e9;
  double hi = -1e9;
  for (const Sample& x : samples) {
    if (x.t_s < 30.0) continue;
    lo = std::min(lo, x.theta_deg);
    hi = std::max(hi, x.theta_deg);
  }
  EXPECT_GT(hi - lo, 4.0);  // hysteresis plus integral action: no settling
  EXPECT_LT(lo, 30.0);
  EXPECT_GT(hi, 30.0);
}

TEST_F(SimulatorTest, ResultsConvergeAsTheToleranceTightens) {
  Scenario s = load_preset("paper-tracking");
  s.duration_s = 90.0;
  auto theta_with = [&](double rtol) {
    Scenario t = s;
    t.solver.rtol = rtol;
    t.solver.atol = rtol * 1e-2;
    std::vector<double> theta;
    for (const Sample& x : run(t)) theta.push_back(x.theta_deg);
    return theta;
  };
  const auto ref = theta_with(1e-10);
  auto distance = [&](const std::vector<double>& a) {
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - ref[i]));
    return d;
  };
  const double d4 = distance(theta_with(1e-4));
  const double d6 = distance(theta_with(1e-6));
  const double d8 = distance(theta_with(1e-8));
  EXPECT_LT(d6, d4);
  EXPECT_LT(d8, d6);
  EXPECT_LT(d8, 5e-3);  // degrees
}

TEST_F(SimulatorTest, XiIsContinuousAtFineResolution) {
  Scenario s = load_preset("paper-tracking");
  s.duration_s = 100.0;
  s.output_rate_hz = 2000.0;
  const auto samples = run(s);
  double worst = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    worst = std::max(worst, std::abs(samples[i].martensite - samples[i - 1].martensite));
  }
  // The fastest physical change here (the catch-up, 10 ms) moves ξ by a few hundredths
  // in 0.5 ms; a jump would be tenths.
  EXPECT_LT(worst, 0.05);
}

TEST_F(SimulatorTest, DitheringTheWireInsideTheRangeDoesNotDriftXi) {
  // The event-driven branch logic, not only the quasi-static one: at 2.3 V the wire settles
  // mid-transformation (ξ ≈ 0.5), then a ±5 mV square wave dithers T by a few mK around it.
  Scenario s;
  s.duration_s = 400.0;
  s.output_rate_hz = 20.0;
  s.controller = default_controller_settings("open_loop");
  s.controller.voltage.type = SignalType::square;
  s.controller.voltage.offset = 2.3;
  s.controller.voltage.amplitude = 0.005;
  s.controller.voltage.period_s = 1.0;
  s.reference.reset();
  Simulator sim(s);
  std::vector<Sample> out;
  sim.advance_to(150.0, out);
  const double xi_settled = out.back().martensite;
  ASSERT_GT(xi_settled, 0.2);
  ASSERT_LT(xi_settled, 0.8);
  const long events_before = sim.stats().events;
  sim.advance_to(400.0, out);
  double T_lo = 1e9;
  double T_hi = -1e9;
  for (const Sample& x : out) {
    if (x.t_s < 390.0) continue;
    T_lo = std::min(T_lo, x.temperature_C);
    T_hi = std::max(T_hi, x.temperature_C);
  }
  EXPECT_GT(T_hi - T_lo, 0.004);  // it does dither …
  EXPECT_LT(T_hi - T_lo, 0.05);
  // … but after the first excursions no reversal moves ξ, and such reversals are not even
  // events: 500 turns of dT/dt in 250 cycles, a handful of events.
  EXPECT_LT(sim.stats().events - events_before, 50);
  EXPECT_LT(std::abs(out.back().martensite - xi_settled), 1e-3);  // 250 cycles, no drift
  EXPECT_EQ(sim.stats().warnings, 0);
}

// A saturated hold lets T settle at the 10 V steady state for minutes; the command then
// leaves the limit continuously (no breakpoint, no settling) and the wire must cool back
// into martensite. With and without anti-windup, for several hold lengths.
TEST_F(SimulatorTest, ASaturatedHoldThenACoolDownTransformsBack) {
  for (const bool anti_windup : {false, true}) {
    for (const double hold_s : {20.0, 60.0, 200.0}) {
      Scenario s = load_preset("step");
      s.name = "hold " + std::to_string(hold_s) + " s, anti-windup " + (anti_windup ? "on" : "off");
      s.controller.set("anti_windup", anti_windup ? 1.0 : 0.0);
      s.reference->type = SignalType::square;  // 40° (out of reach: saturates) then 0°
      s.reference->offset = 20.0;
      s.reference->amplitude = 20.0;
      s.reference->period_s = 2.0 * hold_s;
      s.reference->start_s = 0.0;
      s.duration_s = 2.0 * hold_s;
      s.output_rate_hz = 20.0;
      const auto samples = run(s);
      EXPECT_GT(testing::expect_phase_invariants(s.plant, samples, s.name), 0) << s.name;
      // The hold did saturate and heat the wire to austenite, and the cool-down undid it.
      const Sample& held = samples[samples.size() / 2 - 1];
      EXPECT_TRUE(std::any_of(samples.begin(), samples.end(), [](const Sample& x) {
        return x.voltage_V == 10.0;
      })) << s.name;
      EXPECT_LT(held.martensite, 1e-6) << s.name;
      EXPECT_GT(samples.back().martensite, 1.0 - 1e-6) << s.name;
      EXPECT_LT(samples.back().theta_deg, 15.0) << s.name;
    }
  }
}

TEST_F(SimulatorTest, TheEndOfTheRunIsSampledOffTheGrid) {
  Scenario s = load_preset("step");
  s.duration_s = 10.05;
  s.output_rate_hz = 10.0;
  const auto samples = Simulator(s).run_to_end();
  ASSERT_EQ(samples.size(), 102u);
  EXPECT_DOUBLE_EQ(samples.back().t_s, 10.05);
  // A state of its own, 50 ms after the last grid sample (the wire cools meanwhile).
  EXPECT_NE(samples.back().temperature_C, samples[samples.size() - 2].temperature_C);
}

TEST_F(SimulatorTest, SteppingInChunksGivesTheSameSamples) {
  const Scenario s = load_preset("step");
  const auto whole = Simulator(s).run_to_end();
  Simulator sim(s);
  std::vector<Sample> chunked;
  for (double t = 0.0137; t < s.duration_s; t += 0.731) sim.advance_to(t, chunked);
  sim.advance_to(s.duration_s, chunked);
  ASSERT_EQ(chunked.size(), whole.size());
  for (std::size_t i = 0; i < whole.size(); ++i) {
    ASSERT_EQ(chunked[i].t_s, whole[i].t_s);
    ASSERT_NEAR(chunked[i].theta_deg, whole[i].theta_deg, 1e-9) << whole[i].t_s;
  }
  EXPECT_NEAR(sim.time_s(), 60.0, 1e-12);
}

TEST_F(SimulatorTest, OutputRateSetsTheSampleGrid) {
  Scenario s = load_preset("step");
  s.duration_s = 2.0;
  s.output_rate_hz = 25.0;
  const auto samples = Simulator(s).run_to_end();
  ASSERT_EQ(samples.size(), 51u);
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_DOUBLE_EQ(samples[i].t_s, i / 25.0);
}

TEST_F(SimulatorTest, GainChangeTakesEffectFromTheCurrentTime) {
  const Scenario s = load_preset("paper-tracking");
  const auto baseline = Simulator(s).run_to_end();
  Simulator sim(s);
  std::vector<Sample> out;
  sim.advance_to(100.0, out);
  ControllerSettings c = s.controller;
  c.set("K", 3.0);
  sim.set_controller(c);
  sim.advance_to(140.0, out);
  // Before the change: the same run.
  for (std::size_t i = 0; i <= 10000; ++i) ASSERT_EQ(out[i].theta_deg, baseline[i].theta_deg);
  // After it, the command is β̂ + 3 r, with r = ė + α e from the logged signals.
  const double deg = kPi / 180.0;
  int checked = 0;
  for (const Sample& x : out) {
    if (x.t_s <= 100.0 || x.voltage_V <= 0.0 || x.voltage_V >= 10.0) continue;
    const double ref_rate = 15.0 * 2 * kPi / 60.0 * std::cos(2 * kPi * x.t_s / 60.0);  // deg/s
    const double r = (ref_rate - x.omega_deg_s) * deg + 2.0 * x.error_deg * deg;
    ASSERT_NEAR(x.voltage_V, beta_hat(x) + 3.0 * r, 1e-6) << x.t_s;
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_NE(out.back().theta_deg, baseline[14000].theta_deg);
}

TEST_F(SimulatorTest, InvalidLiveChangeIsRefusedAndChangesNothing) {
  const Scenario s = load_preset("step");
  const auto baseline = Simulator(s).run_to_end();
  Simulator sim(s);
  std::vector<Sample> out;
  sim.advance_to(10.0, out);
  ControllerSettings bad = s.controller;
  bad.set("Gamma", -1.0);
  EXPECT_THROW(sim.set_controller(bad), ScenarioError);
  bad = default_controller_settings("sliding_mode");
  bad.set("phi", 0.0);
  EXPECT_THROW(sim.set_controller(bad), ScenarioError);
  ActuatorSettings bad_limits = s.actuator;
  bad_limits.v_max_V = -1.0;
  EXPECT_THROW(sim.set_actuator(bad_limits), ScenarioError);
  PlantParameters bad_plant = s.plant;
  bad_plant.A_f_C = 80.0;
  try {
    sim.set_plant_parameters(bad_plant);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "plant.A_f_C");
  }
  sim.advance_to(60.0, out);
  ASSERT_EQ(out.size(), baseline.size());
  EXPECT_NEAR(out.back().theta_deg, baseline.back().theta_deg, 1e-9);
}

TEST_F(SimulatorTest, ResetRestoresTheInitialState) {
  const Scenario s = load_preset("step");
  Simulator sim(s);
  std::vector<Sample> first;
  sim.advance_to(20.0, first);
  sim.reset();
  EXPECT_DOUBLE_EQ(sim.time_s(), 0.0);
  const Sample x = sim.current_sample();
  EXPECT_DOUBLE_EQ(x.temperature_C, s.plant.T_amb_C);
  EXPECT_DOUBLE_EQ(x.theta_deg, 0.0);
  EXPECT_DOUBLE_EQ(x.martensite, 1.0);
  EXPECT_DOUBLE_EQ(beta_hat(x), 0.0);
  std::vector<Sample> second;
  sim.advance_to(20.0, second);
  ASSERT_EQ(second.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(second[i].theta_deg, first[i].theta_deg);
}

TEST_F(SimulatorTest, ParameterAndReferenceChangesMidRunKeepTheStateContinuous) {
  Simulator sim(load_preset("paper-tracking"));
  std::vector<Sample> out;
  sim.advance_to(150.0, out);
  const Sample before = sim.current_sample();
  PlantParameters p = sim.scenario().plant;
  p.T_amb_C = 35.0;
  p.A_s_C = 85.0;
  sim.set_plant_parameters(p);
  SignalSpec step;
  step.type = SignalType::step;
  step.offset = 20.0;
  step.amplitude = 20.0;
  step.start_s = 160.0;
  sim.set_reference(step);
  const Sample after = sim.current_sample();
  EXPECT_DOUBLE_EQ(after.theta_deg, before.theta_deg);
  EXPECT_DOUBLE_EQ(after.temperature_C, before.temperature_C);
  EXPECT_NEAR(after.martensite, before.martensite, 1e-12);
  sim.advance_to(200.0, out);
  check_invariants(sim.scenario(), out);
  EXPECT_NEAR(out.back().theta_ref_deg, 40.0, 1e-12);
  EXPECT_EQ(sim.stats().warnings, 0);
}

TEST_F(SimulatorTest, SwitchingToOpenLoopIsBumpless) {
  Simulator sim(load_preset("paper-tracking"));
  std::vector<Sample> out;
  sim.advance_to(130.0, out);
  ControllerSettings ol = default_controller_settings("open_loop");
  ol.voltage.type = SignalType::constant;
  ol.voltage.offset = 2.0;
  sim.set_controller(ol);
  EXPECT_DOUBLE_EQ(sim.current_sample().voltage_V, 2.0);
  ControllerSettings back = load_preset("paper-tracking").controller;
  sim.set_controller(back);
  // β̂ starts where u = β̂ + K r is the 2 V applied a moment ago.
  EXPECT_NEAR(sim.current_sample().voltage_V, 2.0, 1e-12);
  EXPECT_NEAR(sim.current_sample().command_V, 2.0, 1e-12);
  sim.advance_to(160.0, out);
  EXPECT_EQ(out.back().t_s, 160.0);
}

TEST_F(SimulatorTest, AntiWindupBleedsTheSaturationExcessOutOfBetaHat) {
  Scenario s = load_preset("paper-tracking");
  s.duration_s = 60.0;
  Scenario aw = s;
  aw.controller.set("anti_windup", true ? 1.0 : 0.0);
  const auto plain = run(s);
  const auto limited = run(aw);
  auto max_of = [](const std::vector<Sample>& v, auto f) {
    double m = -1e9;
    for (const auto& x : v) m = std::max(m, std::invoke(f, x));
    return m;
  };
  // Without it β̂ winds up far past the 10 V limit (to about 18 V); with it, it stays near.
  EXPECT_GT(max_of(plain, beta_hat), 15.0);
  EXPECT_LT(max_of(limited, beta_hat), 10.5);
  EXPECT_LT(max_of(limited, &Sample::temperature_C), max_of(plain, &Sample::temperature_C));
  // dβ̂/dt = r/Γ − (u − V)/T_t, checked by central differences on the log.
  const double deg = kPi / 180.0;
  const double h = 0.01;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < limited.size(); ++i) {
    const Sample& x = limited[i];
    if (x.command_V - x.voltage_V < 0.05 || limited[i - 1].command_V < 10.0 ||
        limited[i + 1].command_V < 10.0) {
      continue;
    }
    const double ref_rate = 15.0 * 2 * kPi / 60.0 * std::cos(2 * kPi * x.t_s / 60.0);
    const double r = (ref_rate - x.omega_deg_s) * deg + 2.0 * x.error_deg * deg;
    const double expected = r / 0.2 - (x.command_V - x.voltage_V) / 0.1;
    const double rate = (beta_hat(limited[i + 1]) - beta_hat(limited[i - 1])) / (2 * h);
    EXPECT_NEAR(rate, expected, 0.05 * std::abs(expected) + 0.05) << x.t_s;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace smarm
