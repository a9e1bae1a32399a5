// Heat transfer: eq. (1)–(6) against their closed forms, and the simulated steady state
// against the root of the heat balance.
#include "core/model/thermal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/sim/simulator.hpp"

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
  s.controller = default_controller_settings("open_loop");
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
  EXPECT_NEAR(expected, 134.6, 0.2);  // docs/model.md §9
  Simulator sim(constant_voltage(3.0, 60.0));
  const auto samples = sim.run_to_end();
  const Sample& end = samples.back();
  EXPECT_NEAR(end.temperature_C, expected, 2e-3);
  EXPECT_NEAR(end.martensite, 0.0, 1e-9);             // far above A_f + σ/C_A
  EXPECT_NEAR(end.theta_deg, 46.0, 2.0);              // docs/model.md §9: "about 46°"
  EXPECT_NEAR(end.energy_J, 9.0 / 7.4 * 60.0, 1e-6);  // ∫ V²/R dt at constant V
}

// With h2 = 0 and no latent heat, eq. (1) is linear and apart from the phase: from ambient at
// constant V, T = T_amb + ΔT (1 − exp(−t/τ)), ΔT = V²/(R h0 A_w), τ = m c_p/(h0 A_w). Every
// sample must be the solution at its own time, including the samples just before an event
// the solver found inside a step (the heating branch taking over at A_s, its end at A_f, the
// wire going taut): the run's samples are interpolated within the solver's steps.
TEST(Thermal, EverySampleIsTheSolutionAtItsOwnTimeAcrossEvents) {
  Scenario s = constant_voltage(3.0, 20.0);
  s.plant.h2_W_per_m2K3 = 0.0;
  Simulator sim(s);
  const auto samples = sim.run_to_end();
  ASSERT_EQ(samples.size(), 2001u);
  EXPECT_GE(sim.stats().events, 2);
  const double hA = 20.0 * 290.45e-6;
  const double dT = 9.0 / 7.4 / hA;
  const double tau = 6.8e-4 * 0.37 * 320.0 / hA;
  double worst = 0.0;
  for (const Sample& x : samples) {
    const double expected = 25.0 + dT * (1.0 - std::exp(-x.t_s / tau));
    worst = std::max(worst, std::abs(x.temperature_C - expected));
  }
  EXPECT_LT(worst, 1e-5) << "K, against the closed form";
  EXPECT_GT(samples.back().temperature_C, 25.0 + 0.7 * dT);  // past A_f: ξ = 0
  EXPECT_NEAR(samples.back().martensite, 0.0, 1e-12);
}

TEST(Thermal, SteadyTemperatureScalesWithVoltage) {
  for (double V : {1.0, 2.0, 4.0}) {
    Simulator sim(constant_voltage(V, 200.0));  // τ is about 14 s at 1 V
    EXPECT_NEAR(sim.run_to_end().back().temperature_C, steady_temperature(V), 5e-3) << V;
  }
}

// The wire's constants, written out here (docs/model.md §2).
constexpr double kMass_kg = 6.8e-4 * 0.37;
constexpr double kVolume_m3 = 4.9e-8 * 0.37;
constexpr double kDeltaH_J_per_m3 = 0.06183e9;

// ΔH(σ) V_w from eq. (6), in kelvin.
double latent_J(double sigma_Pa) {
  const double T0 = 0.5 * (72.0 + 88.0) + 273.15;
  const double T0s = 0.5 * (72.0 + sigma_Pa / 10e6 + 88.0 + sigma_Pa / 10e6) + 273.15;
  return kDeltaH_J_per_m3 * T0s / T0 * kVolume_m3;
}

// Heating at a constant 3 V with a wire that carries no stress (ε_L ≈ 0: the transformation
// strains nothing, and Θ dT/dt < 0 keeps the wire slack), so the transformation happens at
// the constant stress σ = 0 that eq. (4)–(6) describe.
Scenario unstressed_heating() {
  Scenario s = constant_voltage(3.0, 90.0);
  s.plant.latent_heat = true;
  s.plant.eps_L = 1e-12;
  return s;
}

TEST(Thermal, LatentHeatOfAFullTransformationAtConstantStressMatchesEquations4To6) {
  const auto samples = Simulator(unstressed_heating()).run_to_end();
  for (const Sample& x : samples) ASSERT_EQ(x.stress_MPa, 0.0) << x.t_s;
  ASSERT_LT(samples.back().martensite, 1e-12);
  // dξ/dt form: the whole ΔH V_w is absorbed, exactly.
  EXPECT_NEAR(samples.back().latent_heat_J, -latent_J(0.0), 1e-6 * latent_J(0.0));
  // Eq. (4)–(6): m ∫ ΔH/ρ ln(100)/w e^(−η) dT over the range is (1 − 1/100) ΔH V_w.
  const double bell_J = (1.0 - 0.01) * kDeltaH_J_per_m3 * kVolume_m3;
  EXPECT_NEAR(-samples.back().latent_heat_J / bell_J, 1.0, 0.011);
  // And the heating through the range takes as long as with the bell, to about 1 %: the bell
  // model integrated here, m (c_p + c_bell(T)) dT/dt = V²/R − h A_w (T − T_amb).
  auto bell_cp = [](double T) {
    const double w = 10.0;
    const double eta = 2.0 * std::log(100.0) / w * std::abs(T - 93.0);
    const double rho = 6.8e-4 / 4.9e-8;
    return T < 88.0 || T > 98.0 ? 0.0
                                : kDeltaH_J_per_m3 / rho * std::log(100.0) / w * std::exp(-eta);
  };
  auto q = [](double T) { return 9.0 / 7.4 - (20.0 + 0.001 * T * T) * 290.45e-6 * (T - 25.0); };
  double T = 88.0;
  double t_bell = 0.0;
  const double dt = 1e-4;
  while (T < 98.0) {
    auto f = [&](double T_) { return q(T_) / (kMass_kg * (320.0 + bell_cp(T_))); };
    const double k1 = f(T), k2 = f(T + dt / 2 * k1), k3 = f(T + dt / 2 * k2), k4 = f(T + dt * k3);
    T += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t_bell += dt;
  }
  auto time_at = [&](double T_) {
    for (std::size_t i = 1; i < samples.size(); ++i) {
      if (samples[i].temperature_C >= T_) {
        const double f = (T_ - samples[i - 1].temperature_C) /
                         (samples[i].temperature_C - samples[i - 1].temperature_C);
        return samples[i - 1].t_s + f * (samples[i].t_s - samples[i - 1].t_s);
      }
    }
    return 1e9;
  };
  EXPECT_NEAR((time_at(98.0) - time_at(88.0)) / t_bell, 1.0, 0.015);
}

// The heat balance closes over a closed-loop run with latent heat, in warm air (the hardest
// regime the tests cover): m c_p ΔT = ∫ V²/R dt − ∫ h A_w (T − T_amb) dt + latent, and the
// latent energy is ΔH(σ) V_w times the ξ travelled.
TEST(Thermal, EnergyIsConservedWithLatentHeatInClosedLoop) {
  Scenario s;
  s.duration_s = 240.0;
  s.plant.latent_heat = true;
  s.plant.T_amb_C = 30.0;
  s.reference->type = SignalType::sine;
  s.reference->offset = 30.0;
  s.reference->amplitude = 15.0;
  s.reference->period_s = 60.0;
  const auto x = Simulator(s).run_to_end();
  double convected = 0.0;
  double travelled = 0.0;
  double latent_sum = 0.0;
  double worst = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    auto conv = [&](const Sample& y) {
      return (20.0 + 0.001 * y.temperature_C * y.temperature_C) * 290.45e-6 *
             (y.temperature_C - 30.0);
    };
    convected += 0.5 * (conv(x[i]) + conv(x[i - 1])) * (x[i].t_s - x[i - 1].t_s);
    const double dxi = x[i].martensite - x[i - 1].martensite;
    travelled += std::abs(dxi);
    latent_sum += latent_J(0.5 * (x[i].stress_MPa + x[i - 1].stress_MPa) * 1e6) * dxi;
    const double stored = kMass_kg * 320.0 * (x[i].temperature_C - x[0].temperature_C);
    const double balance = x[i].energy_J - convected + x[i].latent_heat_J;
    worst = std::max(worst, std::abs(stored - balance));
  }
  EXPECT_GT(travelled, 4.0) << "the run transforms back and forth";
  EXPECT_LT(worst, 1e-3 * x.back().energy_J) << "J: heat balance";
  EXPECT_NEAR(x.back().latent_heat_J, latent_sum, 0.01 * travelled * latent_J(0.0));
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
