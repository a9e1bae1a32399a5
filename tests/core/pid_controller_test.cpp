// The PID controller (docs/model.md §4.2): its law against the logged signals, its
// anti-windup against the same PID without one, the derivative on the measurement, a
// bumpless switch into it, and its parameters through the registry.
#include "core/control/pid_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

Scenario pid_step(std::string_view anti_windup = "back_calculation") {
  Scenario s = load_preset("step");
  s.controller = default_controller_settings("pid");
  const ControllerKind& kind = *find_controller_kind("pid");
  const auto& choices = kind.param("anti_windup")->choices;
  s.controller.set("anti_windup",
                   static_cast<double>(std::find(choices.begin(), choices.end(), anti_windup) -
                                       choices.begin()));
  return s;
}

double integral(const Sample& x) { return x.controller_state[0]; }
double filter(const Sample& x) { return x.controller_state[1]; }

TEST(PidController, IsAKindOfTheRegistry) {
  const ControllerKind* kind = find_controller_kind("pid");
  ASSERT_NE(kind, nullptr);
  EXPECT_TRUE(kind->needs_reference);
  EXPECT_EQ(kind->states, (std::vector<std::string_view>{"integral_V", "filter_rad"}));
  EXPECT_NE(controller_type_list().find("pid"), std::string::npos);
}

TEST(PidController, RefusesWhatItCannotRun) {
  auto refused = [](std::string_view key, double v) {
    ControllerSettings c = default_controller_settings("pid");
    c.set(key, v);
    const auto err = check(c);
    return err && err->key == key;
  };
  EXPECT_TRUE(refused("Kp", -1.0));
  EXPECT_TRUE(refused("Tf_s", 0.0));         // the derivative's filter divides by it
  EXPECT_TRUE(refused("anti_windup", 3.0));  // one of three choices
  const auto error_key = [](const std::string& text) {
    try {
      scenario_from_json(nlohmann::json::parse(text), "t.json");
    } catch (const ScenarioError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_key(R"({"controller": {"type": "pid", "anti_windup": "sometimes"}})"),
            "controller.anti_windup");
  EXPECT_EQ(error_key(R"({"controller": {"type": "pid", "anti_windup": true}})"),
            "controller.anti_windup");  // a choice is named, not a flag
  EXPECT_EQ(error_key(R"({"controller": {"type": "pid", "K": 10}})"), "controller.K");
}

// u = K_p e + I + K_d (m − m_f)/T_f, from the logged e, θ and the two states.
TEST(PidController, TheCommandIsTheParallelLaw) {
  const Scenario s = pid_step();
  const double Kp = s.controller["Kp"], Kd = s.controller["Kd"], Tf = s.controller["Tf_s"];
  int checked = 0;
  for (const Sample& x : Simulator(s).run_to_end()) {
    const double m = -x.theta_deg * kRad;  // derivative on the measurement
    const double u = Kp * x.error_deg * kRad + integral(x) + Kd * (m - filter(x)) / Tf;
    ASSERT_NEAR(x.command_V, u, 1e-9 * std::max(1.0, std::abs(u))) << x.t_s;
    ++checked;
  }
  EXPECT_GT(checked, 5000);
}

// The derivative acts on −θ, so the step of θ_d at 1 s moves the command by K_p Δe only.
TEST(PidController, ADerivativeOnTheMeasurementGivesTheStepNoKick) {
  for (const bool on_measurement : {true, false}) {
    Scenario s = pid_step();
    s.controller.set("derivative_on_measurement", on_measurement ? 1.0 : 0.0);
    s.duration_s = 1.02;
    s.output_rate_hz = 1000.0;
    const auto out = Simulator(s).run_to_end();
    const Sample& after = out[1001];  // t = 1.001 s, just after the step
    ASSERT_NEAR(after.t_s, 1.001, 1e-12);
    const double proportional = s.controller["Kp"] * after.error_deg * kRad;
    const double kick = after.command_V - proportional - integral(after);
    if (on_measurement) {
      EXPECT_LT(std::abs(kick), 0.05) << "no kick";
    } else {
      // K_d Δe / T_f ≈ 12 × 0.52 / 0.05 V, decaying with T_f.
      EXPECT_GT(kick, 50.0) << "the kick";
    }
  }
}

// On a step that saturates the 10 V limit, the integral of a PID without anti-windup winds
// up and θ overshoots further; back-calculation and clamping both hold it down.
TEST(PidController, AntiWindupCutsTheOvershootOfASaturatingStep) {
  auto run = [](std::string_view aw) {
    Scenario s = pid_step(aw);
    s.controller.set("Kd", 0.0);  // a plain PI: the windup is the integral's alone
    s.controller.set("Ki", 8.0);
    const auto out = Simulator(s).run_to_end();
    return std::pair{compute_metrics(out, 0.0), out};
  };
  const auto [none, none_run] = run("none");
  const auto [back, back_run] = run("back_calculation");
  const auto [clamp, clamp_run] = run("clamping");
  ASSERT_GT(none.saturated_time_s, 0.5) << "the step must saturate the actuator";
  EXPECT_GT(none.overshoot_deg, back.overshoot_deg + 1.0);
  EXPECT_GT(none.overshoot_deg, clamp.overshoot_deg + 1.0);
  // Without anti-windup the integral passes the 10 V the wire could use.
  double peak_I = 0.0, peak_I_back = 0.0;
  for (const Sample& x : none_run) peak_I = std::max(peak_I, integral(x));
  for (const Sample& x : back_run) peak_I_back = std::max(peak_I_back, integral(x));
  EXPECT_GT(peak_I, peak_I_back);
  for (const auto* out : {&none_run, &back_run, &clamp_run}) {
    for (const Sample& x : *out) {
      ASSERT_GE(x.voltage_V, 0.0);
      ASSERT_LE(x.voltage_V, 10.0);
    }
  }
}

// Back-calculation: dI/dt = K_i e − (u − V)/T_t while saturated, by central differences.
TEST(PidController, BackCalculationBleedsTheExcessWithTheActuatorsTrackingTime) {
  Scenario s = pid_step();
  s.actuator.anti_windup_time_s = 0.5;
  const auto out = Simulator(s).run_to_end();
  const double Ki = s.controller["Ki"];
  int checked = 0;
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    const Sample& x = out[i];
    if (x.command_V - x.voltage_V < 0.5 || out[i - 1].command_V < 10.0 ||
        out[i + 1].command_V < 10.0) {
      continue;
    }
    const double expected = Ki * x.error_deg * kRad - (x.command_V - x.voltage_V) / 0.5;
    const double rate = (integral(out[i + 1]) - integral(out[i - 1])) / 0.02;
    EXPECT_NEAR(rate, expected, 0.02 * std::abs(expected) + 0.02) << x.t_s;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// Clamping: while the command is beyond a limit and e pushes it further, I holds.
TEST(PidController, ClampingHoldsTheIntegralWhileSaturated) {
  const auto out = Simulator(pid_step("clamping")).run_to_end();
  int held = 0;
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    const Sample& x = out[i];
    if (x.command_V > 10.05 && out[i - 1].command_V > 10.0 && out[i + 1].command_V > 10.0 &&
        x.error_deg > 0.1) {
      EXPECT_EQ(integral(out[i + 1]), integral(out[i - 1])) << x.t_s;
      ++held;
    }
  }
  EXPECT_GT(held, 10);
}

// Switching to the PID mid-run starts its integral where its first command is the voltage
// applied now; the voltage is continuous across the switch.
TEST(PidController, SwitchingToItMidRunIsBumpless) {
  Simulator sim(load_preset("paper-tracking"));
  std::vector<Sample> out;
  sim.advance_to(130.0, out);
  const double V_before = sim.current_sample().voltage_V;
  ASSERT_GT(V_before, 0.1);
  ASSERT_LT(V_before, 9.9);
  sim.set_controller(default_controller_settings("pid"));
  EXPECT_NEAR(sim.current_sample().voltage_V, V_before, 1e-9);
  EXPECT_EQ(sim.current_sample().controller_kind,
            static_cast<int>(find_controller_kind("pid") - controller_kinds().data()));
  out.clear();
  sim.advance_to(130.05, out);
  EXPECT_NEAR(out.front().voltage_V, V_before, 0.05);
}

}  // namespace
}  // namespace smarm
