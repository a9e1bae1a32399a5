// Heat transfer: eq. (1)–(6) against their closed forms, and the simulated steady state
// against the root of the heat balance.
#include "core/thermal.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/simulator.hpp"

namespace smarm {
namespace {

// Root of V²/R_wire = (h0 + h2 T²) A_w (T − T_amb), by bisection (independent of the core).
double steady_temperature(double V) {
  const double R = 20.0 * 0.37;
  const double Aw = 290.45e-6;
  auto f = [&](double T) { return V * V / R - (20.0 + 0.001 * T * T) * Aw * (T - 25.0); };
  double lo = 25.0;
  double hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Scenario constant_voltage(double V, double duration_s) {
  Scenario s;
  s.duration_s = duration_s;
  s.controller.type = ControllerType::open_loop;
  s.controller.voltage.type = SignalType::constant;
  s.controller.voltage.offset = V;
  s.reference.reset();
  return s;
}

TEST(Thermal, ConvectionAndHeatBalance) {
  const PlantParameters p;
  EXPECT_DOUBLE_EQ(convection_W_per_m2K(p, 100.0), 20.0 + 0.001 * 100.0 * 100.0);
  EXPECT_DOUBLE_EQ(net_heating_power_W(p, 0.0, p.T_amb_C), 0.0);
  EXPECT_NEAR(net_heating_power_W(p, 3.0, p.T_amb_C), 9.0 / 7.4, 1e-12);
  EXPECT_NEAR(net_heating_power_W(p, 0.0, 125.0),
              -(20.0 + 0.001 * 125.0 * 125.0) * 290.45e-6 * 100.0, 1e-12);
}

TEST(Thermal, SteadyTemperatureAtConstantVoltageIsTheHeatBalanceRoot) {
  const double expected = steady_temperature(3.0);
  EXPECT_NEAR(expected, 134.6, 0.2);  // model-spec §4
  Simulator sim(constant_voltage(3.0, 60.0));
  const auto samples = sim.run_to_end();
  const Sample& end = samples.back();
  EXPECT_NEAR(end.temperature_C, expected, 2e-3);
  EXPECT_NEAR(end.martensite, 0.0, 1e-9);             // far above A_f + σ/C_A
  EXPECT_NEAR(end.theta_deg, 46.0, 2.0);              // model-spec §4: "about 46°"
  EXPECT_NEAR(end.energy_J, 9.0 / 7.4 * 60.0, 1e-6);  // ∫ V²/R dt at constant V
}

TEST(Thermal, SteadyTemperatureScalesWithVoltage) {
  for (double V : {1.0, 2.0, 4.0}) {
    Simulator sim(constant_voltage(V, 200.0));  // τ is about 14 s at 1 V
    EXPECT_NEAR(sim.run_to_end().back().temperature_C, steady_temperature(V), 5e-3) << V;
  }
}

TEST(Thermal, LatentHeatBellMatchesEquations4To6) {
  PlantParameters p;
  p.latent_heat = true;
  PhaseMemory heating;
  heating.following = true;
  const double rho = 6.8e-4 / 4.9e-8;
  const double dH = 0.06183e9 / rho;  // J/kg
  const double ln100 = std::log(100.0);
  // Centre of the heating range at zero stress: the bell's peak.
  EXPECT_NEAR(effective_specific_heat_J_per_kgK(p, heating, 93.0, 0.0), 320.0 + dH * ln100 / 10.0,
              1e-9);
  // At the edge of the range exp(−η) = exp(−ln 100) = 1/100.
  EXPECT_NEAR(effective_specific_heat_J_per_kgK(p, heating, 98.0, 0.0),
              320.0 + dH * ln100 / 10.0 / 100.0, 1e-9);
  // Outside the range, or while no branch transforms, plain c_p (eq. 1).
  EXPECT_DOUBLE_EQ(effective_specific_heat_J_per_kgK(p, heating, 80.0, 0.0), 320.0);
  PhaseMemory holding = heating;
  holding.following = false;
  EXPECT_DOUBLE_EQ(effective_specific_heat_J_per_kgK(p, holding, 93.0, 0.0), 320.0);
  // Under stress the range shifts by σ/C_A and ΔH scales by T°(σ)/T° in kelvin (eq. 6).
  const double sigma = 100e6;
  const double T0 = 0.5 * (72.0 + 88.0) + 273.15;
  const double T0s = 0.5 * (72.0 + 10.0 + 88.0 + 10.0) + 273.15;
  EXPECT_NEAR(effective_specific_heat_J_per_kgK(p, heating, 103.0, sigma),
              320.0 + dH * T0s / T0 * ln100 / 10.0, 1e-9);
  // Cooling uses the martensite range M_f … M_s.
  PhaseMemory cooling = heating;
  cooling.direction = Direction::cooling;
  EXPECT_NEAR(effective_specific_heat_J_per_kgK(p, cooling, 67.0, 0.0), 320.0 + dH * ln100 / 10.0,
              1e-9);
  p.latent_heat = false;
  EXPECT_DOUBLE_EQ(effective_specific_heat_J_per_kgK(p, heating, 93.0, 0.0), 320.0);
}

TEST(Thermal, LatentHeatSlowsHeatingThroughTheRangeOnly) {
  Scenario plain = constant_voltage(3.0, 90.0);
  Scenario latent = plain;
  latent.plant.latent_heat = true;
  const auto a = Simulator(plain).run_to_end();
  const auto b = Simulator(latent).run_to_end();
  auto first_time_above = [](const std::vector<Sample>& s, double T) {
    for (const auto& x : s) {
      if (x.temperature_C >= T) return x.t_s;
    }
    return 1e9;
  };
  // Below A_s nothing transforms: identical heating.
  EXPECT_NEAR(first_time_above(a, 85.0), first_time_above(b, 85.0), 1e-6);
  // Through the range the wire absorbs latent heat and needs longer.
  EXPECT_GT(first_time_above(b, 120.0), first_time_above(a, 120.0) + 0.5);
  // The steady state does not depend on it.
  EXPECT_NEAR(a.back().temperature_C, b.back().temperature_C, 0.05);
}

}  // namespace
}  // namespace smarm
