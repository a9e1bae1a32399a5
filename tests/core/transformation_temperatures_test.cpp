// The stress-shifted transformation temperatures of docs/model.md §3.2: A_s, A_f raised by
// σ/C_A and M_s, M_f by σ/C_M, the values worked out by hand here.
#include "core/model/transformation_temperatures.hpp"

#include <gtest/gtest.h>

#include "core/model/phase.hpp"

namespace smarm {
namespace {

TEST(TransformationTemperatures, AtZeroStressAreTheParameters) {
  const PlantParameters p;  // 88, 98, 72, 62 °C
  const TransformationTemperatures t = transformation_temperatures(p, 0.0);
  EXPECT_EQ(t.A_s_C, 88.0);
  EXPECT_EQ(t.A_f_C, 98.0);
  EXPECT_EQ(t.M_s_C, 72.0);
  EXPECT_EQ(t.M_f_C, 62.0);
}

TEST(TransformationTemperatures, StressRaisesEachPairByItsOwnCoefficient) {
  // The paper's C_A = C_M = 10 MPa/K: 150 MPa moves all four up by 15 K.
  const PlantParameters paper;
  const TransformationTemperatures t = transformation_temperatures(paper, 150e6);
  EXPECT_NEAR(t.A_s_C, 103.0, 1e-12);
  EXPECT_NEAR(t.A_f_C, 113.0, 1e-12);
  EXPECT_NEAR(t.M_s_C, 87.0, 1e-12);
  EXPECT_NEAR(t.M_f_C, 77.0, 1e-12);

  // C_A = 8 MPa/K and C_M = 12.5 MPa/K apart: at 200 MPa A moves 25 K, M 16 K.
  PlantParameters p;
  p.A_s_C = 50.0;
  p.A_f_C = 70.0;
  p.M_s_C = 40.0;
  p.M_f_C = 20.0;
  p.C_A_Pa_per_K = 8e6;
  p.C_M_Pa_per_K = 12.5e6;
  const TransformationTemperatures u = transformation_temperatures(p, 200e6);
  EXPECT_NEAR(u.A_s_C, 75.0, 1e-12);
  EXPECT_NEAR(u.A_f_C, 95.0, 1e-12);
  EXPECT_NEAR(u.M_s_C, 56.0, 1e-12);
  EXPECT_NEAR(u.M_f_C, 36.0, 1e-12);
}

// They bound the branches of eq. (7)–(8): heating leaves ξ_M alone below A_s and has
// transformed fully at A_f; cooling leaves ξ_A alone above M_s and is done at M_f.
TEST(TransformationTemperatures, BoundTheBranchesAtThatStress) {
  const PlantParameters p;
  for (const double sigma : {0.0, 80e6, 300e6}) {
    const TransformationTemperatures t = transformation_temperatures(p, sigma);
    EXPECT_EQ(xi_heating(p, 0.8, t.A_s_C - 1e-6, sigma).xi, 0.8);
    EXPECT_LT(xi_heating(p, 0.8, t.A_s_C + 0.05, sigma).xi, 0.8);
    EXPECT_GT(xi_heating(p, 0.8, t.A_f_C - 0.05, sigma).xi, 0.0);
    EXPECT_EQ(xi_heating(p, 0.8, t.A_f_C + 1e-6, sigma).xi, 0.0);
    EXPECT_EQ(xi_cooling(p, 0.2, t.M_s_C + 1e-6, sigma).xi, 0.2);
    EXPECT_GT(xi_cooling(p, 0.2, t.M_s_C - 0.05, sigma).xi, 0.2);
    EXPECT_LT(xi_cooling(p, 0.2, t.M_f_C + 0.05, sigma).xi, 1.0);
    EXPECT_EQ(xi_cooling(p, 0.2, t.M_f_C - 1e-6, sigma).xi, 1.0);
  }
}

}  // namespace
}  // namespace smarm
