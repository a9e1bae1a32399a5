// The controller in discrete time (docs/rig.md, eqs. R1–R3), against hand computations.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/control/controller_registry.hpp"
#include "core/rig/sampled_controller.hpp"

namespace smarm {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

ControllerSettings pi_law(double Kp, double Ki) {
  ControllerSettings c = default_controller_settings("pid");
  c.set("Kp", Kp);
  c.set("Ki", Ki);
  c.set("Kd", 0.0);
  c.set("anti_windup", 0.0);  // none
  return c;
}

SignalSpec constant_deg(double deg) {
  SignalSpec s;
  s.type = SignalType::constant;
  s.offset = deg;
  return s;
}

TEST(SampledController, IntegratesTheLawsStateWithTheMeasurementHeld) {
  // e = 10° held: u(0) = Kp e, u(1 s) = Kp e + Ki e · 1 s.
  SampledController law(pi_law(2.0, 3.0), ActuatorSettings{}, constant_deg(10.0), 10.0);
  const double e = 10.0 * kRad;
  const auto s0 = law.sample(0.0, 0.0);
  EXPECT_NEAR(s0.command_V, 2.0 * e, 1e-12);
  EXPECT_DOUBLE_EQ(s0.theta_ref_deg, 10.0);
  const auto s1 = law.sample(1.0, 0.0);
  EXPECT_NEAR(s1.command_V, 2.0 * e + 3.0 * e, 1e-12);
  EXPECT_NEAR(law.state()[0], 3.0 * e, 1e-12);
  // θ now at the reference: the integral holds, the proportional part goes.
  law.sample(1.5, 10.0);
  const auto s2 = law.sample(2.0, 10.0);
  EXPECT_NEAR(s2.command_V, 3.0 * e + 3.0 * e * 0.5, 1e-12);
}

TEST(SampledController, ClampsToTheRigsLimitAndTheActuators) {
  ActuatorSettings a;
  a.v_max_V = 10.0;
  SampledController rig_limited(pi_law(100.0, 0.0), a, constant_deg(30.0), 2.5);
  const auto s = rig_limited.sample(0.0, 0.0);
  EXPECT_GT(s.command_V, 2.5);
  EXPECT_DOUBLE_EQ(s.applied_V, 2.5);
  a.v_max_V = 1.5;
  SampledController actuator_limited(pi_law(100.0, 0.0), a, constant_deg(30.0), 2.5);
  EXPECT_DOUBLE_EQ(actuator_limited.sample(0.0, 0.0).applied_V, 1.5);
  // Below the reference: the command goes negative, the voltage stops at v_min.
  a.v_min_V = 0.5;
  SampledController low(pi_law(100.0, 0.0), a, constant_deg(-30.0), 2.5);
  EXPECT_LT(low.sample(0.0, 0.0).command_V, 0.0);
  EXPECT_DOUBLE_EQ(low.sample(0.01, 0.0).applied_V, 0.5);
  a.v_min_V = 3.0;
  a.v_max_V = 10.0;
  EXPECT_THROW(SampledController(pi_law(1.0, 0.0), a, constant_deg(0.0), 2.5),
               std::invalid_argument);
}

TEST(SampledController, EstimatesTheRateWithTheDocumentedFilter) {
  // θ = 10 t deg at 100 Hz, τ = 20 ms: β = τ/(τ + Δt) = 2/3 and ω̂_k = 10 (1 − β^k).
  SampledController law(pi_law(1.0, 0.0), ActuatorSettings{}, constant_deg(0.0), 10.0, 0.02);
  EXPECT_DOUBLE_EQ(law.sample(0.0, 0.0).omega_deg_s, 0.0);
  for (int k = 1; k <= 20; ++k) {
    const auto s = law.sample(k * 0.01, 10.0 * k * 0.01);
    EXPECT_NEAR(s.omega_deg_s, 10.0 * (1.0 - std::pow(2.0 / 3.0, k)), 1e-9) << k;
  }
}

TEST(SampledController, RefusesAProgramAndTimesThatGoBack) {
  EXPECT_THROW(SampledController(default_controller_settings("open_loop"), ActuatorSettings{},
                                 constant_deg(0.0), 10.0),
               std::invalid_argument);
  SampledController law(pi_law(1.0, 0.0), ActuatorSettings{}, constant_deg(0.0), 10.0);
  law.sample(1.0, 0.0);
  EXPECT_THROW(law.sample(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(law.sample(2.0, std::nan("")), std::invalid_argument);
}

TEST(SampledController, ASwitchOfLawIsBumpless) {
  SampledController law(pi_law(2.0, 3.0), ActuatorSettings{}, constant_deg(10.0), 10.0);
  law.sample(0.0, 0.0);
  const double before = law.sample(1.0, 0.0).applied_V;
  ControllerSettings adaptive = default_controller_settings("adaptive");
  law.set_controller(adaptive);
  // The next sample, 10 ms later on the same measurement, starts from the voltage applied.
  EXPECT_NEAR(law.sample(1.01, 0.0).applied_V, before, 0.05);
}

}  // namespace
}  // namespace smarm
