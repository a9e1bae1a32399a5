// Phase transformation: eq. (7)–(8) as the paper prints them (with the bounds of docs/model.md
// §3.2), and the three requirements of docs/model.md §3 on the branch memory.
#include "core/model/phase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace smarm {
namespace {

constexpr double kPi = std::numbers::pi;

// Eq. (7) and (8) written out here, independently of the core, with the paper's constants.
double eq7(double xi_M, double T, double sigma) {
  const double a_A = kPi / (98.0 - 88.0);
  const double b_A = -a_A / 10e6;
  return xi_M / 2.0 * (std::cos(a_A * (T - 88.0) + b_A * sigma) + 1.0);
}
double eq8(double xi_A, double T, double sigma) {
  const double a_M = kPi / (72.0 - 62.0);
  const double b_M = -a_M / 10e6;
  return (1.0 - xi_A) / 2.0 * std::cos(a_M * (T - 62.0) + b_M * sigma) + (1.0 + xi_A) / 2.0;
}

TEST(Phase, HeatingBranchIsEquation7InsideItsStressShiftedRange) {
  const PlantParameters p;
  for (double sigma : {0.0, 50e6, 200e6}) {
    const double lo = 88.0 + sigma / 10e6;
    for (double f = 0.05; f < 1.0; f += 0.1) {
      const double T = lo + 10.0 * f;
      for (double xi_M : {1.0, 0.6}) {
        EXPECT_NEAR(xi_heating(p, xi_M, T, sigma).xi, eq7(xi_M, T, sigma), 1e-14);
      }
    }
    // Outside the range the branch leaves ξ at its ends: ξ_M below, 0 above.
    EXPECT_DOUBLE_EQ(xi_heating(p, 0.7, lo - 1.0, sigma).xi, 0.7);
    EXPECT_DOUBLE_EQ(xi_heating(p, 0.7, lo + 11.0, sigma).xi, 0.0);
  }
}

TEST(Phase, CoolingBranchIsEquation8InsideItsStressShiftedRange) {
  const PlantParameters p;
  for (double sigma : {0.0, 80e6}) {
    const double lo = 62.0 + sigma / 10e6;  // M_f + σ/C_M ≤ T ≤ M_s + σ/C_M
    for (double f = 0.05; f < 1.0; f += 0.1) {
      const double T = lo + 10.0 * f;
      for (double xi_A : {0.0, 0.3}) {
        EXPECT_NEAR(xi_cooling(p, xi_A, T, sigma).xi, eq8(xi_A, T, sigma), 1e-14);
      }
    }
    EXPECT_DOUBLE_EQ(xi_cooling(p, 0.3, lo - 1.0, sigma).xi, 1.0);
    EXPECT_DOUBLE_EQ(xi_cooling(p, 0.3, lo + 11.0, sigma).xi, 0.3);
  }
}

TEST(Phase, PartialDerivativesMatchFiniteDifferences) {
  const PlantParameters p;
  const double h_T = 1e-6;
  const double h_s = 1e2;
  for (double T : {90.0, 93.0, 96.5}) {
    const auto b = xi_heating(p, 0.9, T, 20e6);
    EXPECT_NEAR(b.dxi_dT, (eq7(0.9, T + h_T, 20e6) - eq7(0.9, T - h_T, 20e6)) / (2 * h_T), 1e-7);
    EXPECT_NEAR(b.dxi_dsigma, (eq7(0.9, T, 20e6 + h_s) - eq7(0.9, T, 20e6 - h_s)) / (2 * h_s),
                1e-13);
  }
  for (double T : {63.0, 67.0, 71.0}) {
    const auto b = xi_cooling(p, 0.2, T, 0.0);
    EXPECT_NEAR(b.dxi_dT, (eq8(0.2, T + h_T, 0) - eq8(0.2, T - h_T, 0)) / (2 * h_T), 1e-7);
  }
}

TEST(Phase, TakeOverIsWhereTheBranchMeetsTheHeldValue) {
  const PlantParameters p;
  EXPECT_NEAR(xi_heating(p, 0.9, take_over_C(p, Direction::heating, 0.9, 0.37), 0.0).xi, 0.37,
              1e-12);
  EXPECT_NEAR(xi_cooling(p, 0.1, take_over_C(p, Direction::cooling, 0.1, 0.37), 0.0).xi, 0.37,
              1e-12);
  // At the branches' ends they never take over.
  EXPECT_TRUE(std::isinf(take_over_C(p, Direction::heating, 0.9, 0.0)));
  EXPECT_TRUE(std::isinf(take_over_C(p, Direction::cooling, 0.1, 1.0)));
  // A branch whose scale is the held value takes over at the start of its range.
  EXPECT_DOUBLE_EQ(take_over_C(p, Direction::heating, 0.5, 0.5), 88.0);
  EXPECT_DOUBLE_EQ(take_over_C(p, Direction::cooling, 0.5, 0.5), 72.0);
}

// Sweeps T linearly from a to b in small steps, returning ξ at the end.
double sweep(QuasiStaticPhase& q, double a, double b, double sigma = 0.0) {
  const int n = static_cast<int>(std::abs(b - a) / 0.01) + 1;
  double xi = q.xi();
  for (int i = 1; i <= n; ++i) xi = q.step(a + (b - a) * i / n, sigma);
  return xi;
}

TEST(Phase, FullLoopReproducesEquations7And8) {
  const PlantParameters p;
  QuasiStaticPhase q(p, 25.0);
  sweep(q, 25.0, 93.0);
  EXPECT_NEAR(q.xi(), eq7(1.0, 93.0, 0.0), 1e-12);
  sweep(q, 93.0, 120.0);
  EXPECT_NEAR(q.xi(), 0.0, 1e-12);
  // Cooling from full austenite: eq. (8) with ξ_A = 0.
  sweep(q, 120.0, 67.0);
  EXPECT_NEAR(q.xi(), eq8(0.0, 67.0, 0.0), 1e-12);
  sweep(q, 67.0, 25.0);
  EXPECT_NEAR(q.xi(), 1.0, 1e-12);
}

TEST(Phase, PartialLoopsWithReversalsOutsideTheRangesFollowTheScaledBranches) {
  const PlantParameters p;
  QuasiStaticPhase q(p, 25.0);
  sweep(q, 25.0, 93.0);  // half way: ξ = 0.5
  ASSERT_NEAR(q.xi(), 0.5, 1e-9);
  sweep(q, 93.0, 80.0);  // reversal inside the heating range, then out of it: ξ holds
  EXPECT_NEAR(q.xi(), 0.5, 1e-12);
  // Cooling through the martensite range scales eq. (8) from ξ_A = 0.5.
  sweep(q, 80.0, 67.0);
  EXPECT_NEAR(q.xi(), eq8(0.5, 67.0, 0.0), 1e-12);
  sweep(q, 67.0, 40.0);  // reversal below the martensite range
  EXPECT_NEAR(q.xi(), 1.0, 1e-12);
  // Heating again: eq. (7) with ξ_M = 1.
  sweep(q, 40.0, 95.0);
  EXPECT_NEAR(q.xi(), eq7(1.0, 95.0, 0.0), 1e-12);

  // A cooling reversal inside the martensite range scales the next heating branch.
  QuasiStaticPhase r(p, 25.0);
  sweep(r, 25.0, 120.0);
  sweep(r, 120.0, 67.0);  // ξ = 0.5
  sweep(r, 67.0, 93.0);
  EXPECT_NEAR(r.xi(), eq7(0.5, 93.0, 0.0), 1e-12);
}

TEST(Phase, XiStaysContinuousAndBoundedThroughRandomReversals) {
  const PlantParameters p;
  QuasiStaticPhase q(p, 25.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(-0.05, 0.05);
  std::uniform_int_distribution<int> run(1, 400);
  double T = 25.0;
  double xi = q.xi();
  // The steepest branch slope: (1/2) π / 10 per kelvin.
  const double max_slope = 0.5 * kPi / 10.0;
  for (int leg = 0; leg < 3000; ++leg) {
    const double dT = step(rng);
    const int n = run(rng);
    for (int i = 0; i < n; ++i) {
      T = std::clamp(T + dT, 20.0, 130.0);
      const double next = q.step(T, 0.0);
      ASSERT_GE(next, 0.0);
      ASSERT_LE(next, 1.0);
      ASSERT_LE(std::abs(next - xi), max_slope * std::abs(dT) + 1e-12) << "jump at T = " << T;
      xi = next;
    }
  }
}

// Dithering T by ±0.01 K around T0 for 1000 cycles must not drift ξ (docs/model.md §3).
void expect_no_dither_drift(QuasiStaticPhase& q, double T0) {
  q.step(T0 + 0.01, 0.0);
  q.step(T0 - 0.01, 0.0);
  const double after_first = q.xi();
  for (int i = 0; i < 1000; ++i) {
    q.step(T0 + 0.01, 0.0);
    q.step(T0 - 0.01, 0.0);
  }
  EXPECT_LT(std::abs(q.xi() - after_first), 1e-3) << "at T0 = " << T0;
}

TEST(Phase, DitherInsideTheHeatingRangeDoesNotDrift) {
  const PlantParameters p;
  QuasiStaticPhase q(p, 25.0);
  sweep(q, 25.0, 93.0);
  const double xi0 = q.xi();
  expect_no_dither_drift(q, 93.0);
  // Only the first +0.01 K excursion may move ξ, by what eq. (7) says it does.
  EXPECT_NEAR(q.xi(), eq7(1.0, 93.01, 0.0), 1e-12);
  EXPECT_LT(xi0 - q.xi(), 2e-3);
}

TEST(Phase, DitherInsideTheCoolingRangeDoesNotDrift) {
  const PlantParameters p;
  QuasiStaticPhase q(p, 25.0);
  sweep(q, 25.0, 120.0);
  sweep(q, 120.0, 67.0);
  expect_no_dither_drift(q, 67.0);
  EXPECT_NEAR(q.xi(), eq8(0.0, 66.99, 0.0), 1e-12);
}

// The paper's ξ_M and ξ_A ("ξ when heating/cooling began") counted over phases that moved ξ:
// a branch starts from the present ξ only when the other branch moved it last.
TEST(Phase, ABranchScaleResetsOnlyWhenTheOtherBranchMovedXiLast) {
  PhaseMemory m;  // ξ = 1, ξ_M = 1, ξ_A = 0, nothing moved yet
  EXPECT_DOUBLE_EQ(m.scale(Direction::heating), 1.0);
  m.start(Direction::heating);  // heating takes ξ from 1 …
  m.hold(0.4);                  // … to 0.4
  EXPECT_DOUBLE_EQ(m.scale(Direction::heating), 1.0) << "heating resumes on its own branch";
  EXPECT_DOUBLE_EQ(m.scale(Direction::cooling), 0.4) << "cooling starts from where heating left";
  m.start(Direction::cooling);
  EXPECT_DOUBLE_EQ(m.xi_A, 0.4);
  m.hold(0.7);
  EXPECT_DOUBLE_EQ(m.scale(Direction::heating), 0.7);
  EXPECT_DOUBLE_EQ(m.scale(Direction::cooling), 0.4);
}

}  // namespace
}  // namespace smarm
