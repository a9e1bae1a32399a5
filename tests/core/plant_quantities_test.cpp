// The derived quantities Help ▸ Model shows beside the plant's equations (docs/model.md
// §3.7), each against its formula worked out by hand at the spec's parameters.
#include "core/model/plant_quantities.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "core/base/units.hpp"

namespace smarm {
namespace {

constexpr double kPi = std::numbers::pi;

PhaseMemory held_at(double xi) {
  PhaseMemory m;
  m.hold(xi);
  return m;
}

TEST(PlantQuantities, HeatTransferTermsAreEquationsOneToSix) {
  const PlantParameters p;  // the spec's
  const PlantPoint x{.T_C = 100.0, .sigma_Pa = 100e6, .xi = 0.5, .voltage_V = 3.0};
  const PlantQuantities q = plant_quantities(p, x, held_at(0.5));
  EXPECT_NEAR(q.R_wire_ohm, 7.4, 1e-12);      // 20 Ω/m × 0.37 m
  EXPECT_NEAR(q.m_kg, 2.516e-4, 1e-15);       // 6.8e-4 kg/m × 0.37 m
  EXPECT_NEAR(q.V_w_m3, 1.813e-8, 1e-20);     // 4.9e-8 m² × 0.37 m
  EXPECT_NEAR(q.h_W_per_m2K, 30.0, 1e-12);    // 20 + 0.001 × 100²
  EXPECT_NEAR(q.P_el_W, 9.0 / 7.4, 1e-12);    // V²/R_wire
  EXPECT_NEAR(q.P_conv_W, 0.6535125, 1e-12);  // 30 × 290.45e-6 × 75
  EXPECT_NEAR(q.T0_K, 353.15, 1e-12);         // (72 + 88)/2 + 273.15
  EXPECT_NEAR(q.T0_sigma_K, 363.15, 1e-12);   // both shifted by 10 K at 100 MPa
  EXPECT_NEAR(q.dH_sigma_J_per_m3, 6.183e7 * 363.15 / 353.15, 1e-4);
  EXPECT_NEAR(q.L_sigma_J, 6.183e7 * 363.15 / 353.15 * 1.813e-8, 1e-12);
  // With ξ held: dT/dt = (P_el − P_conv)/(m c_p), m c_p = 0.080512 J/K.
  EXPECT_NEAR(q.dT_held_K_per_s, (9.0 / 7.4 - 0.6535125) / 0.080512, 1e-12);
}

TEST(PlantQuantities, PhaseTermsAreEquationsSevenAndEight) {
  const PlantParameters p;
  const PlantPoint x{.T_C = 100.0, .sigma_Pa = 100e6, .xi = 0.5};
  const PlantQuantities q = plant_quantities(p, x, held_at(0.5));
  EXPECT_NEAR(q.x_A_C, 90.0, 1e-12);  // 100 − 100 MPa / 10 MPa/K
  EXPECT_NEAR(q.x_M_C, 90.0, 1e-12);
  EXPECT_NEAR(q.a_A_per_K, kPi / 10.0, 1e-15);
  EXPECT_NEAR(q.b_A_per_Pa, -kPi / 10.0 / 1e7, 1e-22);
  EXPECT_NEAR(q.a_M_per_K, kPi / 10.0, 1e-15);
  EXPECT_NEAR(q.b_M_per_Pa, -kPi / 10.0 / 1e7, 1e-22);
  EXPECT_NEAR(q.A_s_sigma_C, 98.0, 1e-12);
  EXPECT_NEAR(q.A_f_sigma_C, 108.0, 1e-12);
  EXPECT_NEAR(q.M_s_sigma_C, 82.0, 1e-12);
  EXPECT_NEAR(q.M_f_sigma_C, 72.0, 1e-12);
}

TEST(PlantQuantities, TakeOverPointsAreWhereEachBranchMeetsTheHeldValue) {
  const PlantParameters p;
  // Heating moved ξ last, from ξ_M = 1 down to 0.5: the heating branch keeps its scale and
  // meets 0.5 half way through its range, x* = A_s + acos(0)/a_A = 88 + 5. The cooling branch
  // would start from here (ξ_A := 0.5): it meets ξ = 0.5 at the top of its range, M_s.
  PhaseMemory m;
  m.start(Direction::heating);
  m.hold(0.5);
  const PlantQuantities q = plant_quantities(p, PlantPoint{.xi = 0.5}, m);
  EXPECT_EQ(q.xi_h, 0.5);
  EXPECT_EQ(q.xi_M, 1.0);
  EXPECT_EQ(q.xi_A, 0.5);
  EXPECT_NEAR(q.take_over_A_C, 93.0, 1e-12);
  EXPECT_NEAR(q.take_over_M_C, 72.0, 1e-12);
  // Cooling moved it last, from ξ_A = 0.2 up to 0.6: (2·0.6 − 1.2)/0.8 = 0, so x*_M =
  // M_f + (π/2)/a_M = 67; heating would start from 0.6 (x*_A = A_s).
  PhaseMemory c;
  c.hold(0.2);
  c.start(Direction::cooling);
  c.hold(0.6);
  const PlantQuantities r = plant_quantities(p, PlantPoint{.xi = 0.6}, c);
  EXPECT_NEAR(r.xi_A, 0.2, 1e-15);
  EXPECT_NEAR(r.xi_M, 0.6, 1e-15);
  EXPECT_NEAR(r.take_over_M_C, 67.0, 1e-12);
  EXPECT_NEAR(r.take_over_A_C, 88.0, 1e-12);
}

TEST(PlantQuantities, TheShiftedRulesDrivesSeeTheStressRateOfATautWireOnly) {
  const PlantParameters p;
  // At rest (ω = 0) and taut, dσ/dt = Θ dT/dt (eq. 9 with ξ held): dx_A/dt = dT/dt (1 − Θ/C_A)
  // = 1.0055 dT/dt.
  const PlantPoint taut{.T_C = 80.0, .sigma_Pa = 50e6, .xi = 1.0, .voltage_V = 3.0};
  const PlantQuantities q = plant_quantities(p, taut, held_at(1.0));
  EXPECT_GT(q.dT_held_K_per_s, 0.0);
  EXPECT_NEAR(q.dx_A_K_per_s, 1.0055 * q.dT_held_K_per_s, 1e-12);
  EXPECT_NEAR(q.dx_M_K_per_s, 1.0055 * q.dT_held_K_per_s, 1e-12);
  // Slack (σ = 0 and heating would lower it): the stress holds, x moves with T.
  const PlantPoint slack{.T_C = 40.0, .sigma_Pa = 0.0, .xi = 1.0, .voltage_V = 3.0};
  const PlantQuantities s = plant_quantities(p, slack, held_at(1.0));
  EXPECT_EQ(s.dx_A_K_per_s, s.dT_held_K_per_s);
  // At σ = 0 with the arm pulled down (ω < 0 stretches the wire: dε/dt > 0) it is taut.
  PlantPoint pulled = slack;
  pulled.omega_rad_s = -1.0;
  const PlantQuantities t = plant_quantities(p, pulled, held_at(1.0));
  const double rate = 28e9 * 0.0075 / 0.37 + p.Theta_Pa_per_K * t.dT_held_K_per_s;
  EXPECT_NEAR(t.dx_A_K_per_s, t.dT_held_K_per_s - rate / 1e7, 1e-9);
}

TEST(PlantQuantities, ConstitutiveAndDynamicTermsAreEquationsNineToThirteen) {
  const PlantParameters p;
  const PlantPoint x{.sigma_Pa = 100e6, .theta_rad = 0.5, .omega_rad_s = 0.1, .xi = 0.25};
  const PlantQuantities q = plant_quantities(p, x, held_at(0.25));
  EXPECT_NEAR(q.E_Pa, 0.25 * 28e9 + 0.75 * 75e9, 1e-3);  // 63.25 GPa
  EXPECT_NEAR(q.Omega_Pa, -63.25e9 * 0.023, 1e-3);
  EXPECT_NEAR(q.eps_rate_per_s, -0.0075 * 0.1 / 0.37, 1e-15);
  EXPECT_NEAR(q.J_kgm2, 1.125e-4, 1e-16);                   // 0.015 × 0.15² / 3
  EXPECT_NEAR(q.tau_w_Nm, 4.9e-8 * 100e6 * 0.0075, 1e-15);  // 0.03675 N m
  EXPECT_EQ(q.tau_stop_Nm, 0.0);                            // between the stops
  PlantPoint pushing = x;
  pushing.sigma_Pa = -1e6;  // a wire cannot push
  EXPECT_EQ(plant_quantities(p, pushing, held_at(0.25)).tau_w_Nm, 0.0);
}

TEST(PlantQuantities, TheEndStopsPushOutAndNeverPull) {
  const PlantParameters p;  // k_stop 100 N m/rad, b_stop 0.2 N m s/rad, stops 0 and 85°
  auto stop = [&](double theta, double omega) {
    return plant_quantities(p, PlantPoint{.theta_rad = theta, .omega_rad_s = omega}, held_at(1.0))
        .tau_stop_Nm;
  };
  EXPECT_NEAR(stop(-0.01, 0.0), 1.0, 1e-12);   // 100 × 0.01 rad, up
  EXPECT_NEAR(stop(-0.01, -1.0), 1.2, 1e-12);  // moving in adds the damping
  EXPECT_EQ(stop(-0.001, 1.0), 0.0);           // leaving fast: would pull, does not
  const double top = 85.0 * units::kRadPerDeg;
  EXPECT_NEAR(stop(top + 0.01, 0.0), -1.0, 1e-12);  // down from the upper stop
  EXPECT_NEAR(stop(top + 0.01, 1.0), -1.2, 1e-12);
  EXPECT_EQ(stop(top + 0.001, -1.0), 0.0);
}

TEST(PlantQuantities, TheTableNamesEveryMemberOnce) {
  std::vector<double PlantQuantities::*> members;  // member pointers have no order: compare
  std::set<std::string_view> symbols;
  for (const PlantQuantityInfo& info : plant_quantity_table()) {
    EXPECT_EQ(std::find(members.begin(), members.end(), info.member), members.end()) << info.symbol;
    members.push_back(info.member);
    EXPECT_TRUE(symbols.insert(info.symbol).second) << info.symbol;
  }
  EXPECT_EQ(members.size(), sizeof(PlantQuantities) / sizeof(double));
}

}  // namespace
}  // namespace smarm
