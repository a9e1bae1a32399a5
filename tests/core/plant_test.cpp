// The plant's right-hand side against eq. (9)–(13) evaluated independently.
#include "core/model/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smarm {
namespace {

// Puts the plant into a state that is heating and transforming at (T, σ).
Plant transforming_plant(PlantState& x, double V) {
  Plant plant{PlantParameters{}};
  x = {98.0, 100e6, 0.3, 0.05, 1.0};  // shifted temperature 88 °C = A_s: the branch takes over
  plant.settle_modes(x, V);
  x.T_C = 103.0;  // then heats on it to the middle of the range
  return plant;
}

TEST(Plant, StressRateSolvesTheImplicitRateFormExactly) {
  PlantState x;
  const double V = 6.0;
  Plant plant = transforming_plant(x, V);
  ASSERT_TRUE(plant.modes().phase.following);
  ASSERT_EQ(plant.modes().phase.branch, Direction::heating);
  const PlantRates r = plant.rates(x, V);
  const PlantParameters& p = plant.parameters();

  // dξ/dt along the motion, by finite differences of ξ(T, σ) on the active branch.
  const double h = 1e-6;
  auto xi_at = [&](double dt) {
    PlantState y = x;
    y.T_C += r.dT_C_per_s * dt;
    y.sigma_Pa += r.dsigma_Pa_per_s * dt;
    return plant.martensite_fraction(y);
  };
  const double xi_rate = (xi_at(h) - xi_at(-h)) / (2 * h);
  const double xi = plant.martensite_fraction(x);
  const double E = xi * p.E_M_Pa + (1 - xi) * p.E_A_Pa;  // eq. (10)
  const double Omega = -E * p.eps_L;
  const double eps_rate = -p.coupler_radius_m * x.omega_rad_s / p.wire_length_m;        // eq. (11)
  const double rhs = E * eps_rate + Omega * xi_rate + p.Theta_Pa_per_K * r.dT_C_per_s;  // eq. (9)
  EXPECT_NEAR(r.dsigma_Pa_per_s, rhs, 1e-6 * std::abs(rhs));
  EXPECT_NEAR(r.dxi_per_s, xi_rate, 1e-6 * std::abs(xi_rate));
  EXPECT_LT(r.dxi_per_s, 0.0);  // heating turns martensite into austenite
}

TEST(Plant, HoldingBranchLeavesOnlyElasticAndThermalTerms) {
  Plant plant{PlantParameters{}};
  PlantState x{50.0, 80e6, 0.4, -0.1, 1.0};  // below A_s: nothing transforms
  plant.settle_modes(x, 2.0);
  ASSERT_FALSE(plant.modes().phase.following);
  const PlantParameters& p = plant.parameters();
  const PlantRates r = plant.rates(x, 2.0);
  const double eps_rate = -p.coupler_radius_m * x.omega_rad_s / p.wire_length_m;
  EXPECT_NEAR(r.dsigma_Pa_per_s, p.E_M_Pa * eps_rate + p.Theta_Pa_per_K * r.dT_C_per_s, 1e-3);
  EXPECT_DOUBLE_EQ(r.dxi_per_s, 0.0);
}

TEST(Plant, JointDynamicsAreEquation12) {
  Plant plant{PlantParameters{}};
  const PlantParameters& p = plant.parameters();
  PlantState x{25.0, 150e6, 30.0 * std::numbers::pi / 180.0, 0.2, 1.0};
  plant.settle_modes(x, 0.0);
  const PlantRates r = plant.rates(x, 0.0);
  const double tau_w = p.wire_area_m2 * x.sigma_Pa * p.coupler_radius_m;  // eq. (13)
  const double J = p.link_mass_kg * p.link_length_m * p.link_length_m / 3.0;
  const double expected = (tau_w - p.k_s_Nm_per_rad * x.theta_rad -
                           (p.b_s_Nms_per_rad + p.c_Nms_per_rad) * x.omega_rad_s -
                           p.link_mass_kg * 9.81 * p.link_length_m / 2 * std::sin(x.theta_rad)) /
                          J;
  EXPECT_NEAR(r.domega_rad_per_s2, expected, 1e-9 * std::abs(expected));
  EXPECT_DOUBLE_EQ(r.dtheta_rad_per_s, 0.2);
}

TEST(Plant, SlackWireCarriesNoLoadAndCannotPush) {
  Plant plant{PlantParameters{}};
  PlantState x = plant.initial_state();
  x.T_C = 60.0;  // heating below A_s: Θ dT/dt < 0 would push
  plant.settle_modes(x, 3.0);
  EXPECT_TRUE(plant.modes().slack);
  const PlantRates r = plant.rates(x, 3.0);
  EXPECT_DOUBLE_EQ(r.dsigma_Pa_per_s, 0.0);
  EXPECT_DOUBLE_EQ(r.wire_torque_Nm, 0.0);
  EXPECT_GT(r.dT_C_per_s, 0.0);
}

TEST(Plant, EndStopsPushBackAndNeverPull) {
  Plant plant{PlantParameters{}};
  const PlantParameters& p = plant.parameters();
  PlantState x{25.0, 0.0, p.theta_max_rad + 0.01, 0.0, 1.0};
  plant.settle_modes(x, 0.0);
  EXPECT_EQ(plant.modes().contact, Contact::upper);
  EXPECT_NEAR(plant.rates(x, 0.0).stop_torque_Nm, -p.stop_stiffness_Nm_per_rad * 0.01, 1e-12);
  x.omega_rad_s = -10.0;  // leaving fast: damping would pull, the stop does not
  EXPECT_DOUBLE_EQ(plant.rates(x, 0.0).stop_torque_Nm, 0.0);
  PlantState y{25.0, 0.0, p.theta_min_rad - 0.02, 0.0, 1.0};
  plant.settle_modes(y, 0.0);
  EXPECT_EQ(plant.modes().contact, Contact::lower);
  EXPECT_GT(plant.rates(y, 0.0).stop_torque_Nm, 0.0);
}

}  // namespace
}  // namespace smarm
