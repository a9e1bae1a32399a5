// The intervals of a fit (core/fit/fit_intervals, docs/identification.md "Reading the
// result") on outputs whose cost is known in closed form: a parameter the outputs have a
// kink in gets the profile interval, where the cost has risen by half of χ²₁(95 %); a smooth
// one gets the linearised 1.96 σ. The runs here are formulas, not the plant, so the
// expected widths are exact.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/fit/fit_intervals.hpp"
#include "core/scenario/presets.hpp"

namespace smarm {
namespace {

constexpr int kN = 100;  // outputs' samples

// A problem of two parameters over a 10 s log of kN samples (the runs below ignore the
// plant; the problem gives the parameters' keys, units and ranges).
FitProblem two_parameter_problem() {
  const Scenario base = load_preset("paper-hysteresis");
  FitData d;
  d.outputs = {FitOutput{"theta_deg", 1.0}};
  d.measured.resize(1);
  for (int i = 0; i < kN; ++i) {
    d.t_s.push_back(0.1 * i);
    d.voltage_V.push_back(1.0);
    d.measured[0].push_back(0.0);
  }
  return FitProblem(base, d,
                    {parse_fit_parameter("plant.h0_W_per_m2K=10:30", base),
                     parse_fit_parameter("plant.A_s_C=80:100", base)});
}

// x_i of zero mean: the smooth parameter's effect, orthogonal to a constant.
double x_of(int i) { return (i - 0.5 * (kN - 1)) / kN; }

// Outputs at scaled point u: a kink in u0 at 0.5 (slope `right` above it, `left` below,
// the same on every sample) plus a smooth, linear effect of u1 around 0.3.
FitRuns kinked_runs(double left, double right) {
  return [left, right](const std::vector<std::vector<double>>& points) {
    std::vector<std::optional<std::vector<std::vector<double>>>> out;
    for (const auto& u : points) {
      const double d0 = u[0] - 0.5;
      const double kink = d0 >= 0.0 ? right * d0 : -left * d0;
      std::vector<double> y(kN);
      for (int i = 0; i < kN; ++i) y[static_cast<std::size_t>(i)] = kink + (u[1] - 0.3) * x_of(i);
      out.push_back(std::vector<std::vector<double>>{y});
    }
    return out;
  };
}

// Residuals against zeros, noise 1.
const FitResiduals kResiduals = [](const std::vector<std::vector<double>>& outputs) {
  return outputs[0];
};

// Along u0 the cost is ½ N s² δ² on the side of slope s: it rises by ½ χ²₁(95 %) at
// δ = √(χ² / (N s²)); the interval is the wider side's, in scaled units times the range.
double profile_half_width(double slope) { return std::sqrt(kChi2_95_1 / (kN * slope * slope)); }

// The smooth parameter: its column is x_i, uncorrelated with the kink's constant column, so
// its variance is 1 / Σ x_i².
double jacobian_half_width() {
  double sum = 0.0;
  for (int i = 0; i < kN; ++i) sum += x_of(i) * x_of(i);
  return 1.959963984540054 / std::sqrt(sum);
}

TEST(FitIntervals, AKinkOfEqualSlopesGetsItsProfileWhereTheCentralDifferenceIsFlat) {
  const FitProblem problem = two_parameter_problem();
  FitResult r;
  describe_optimum(problem, {0.5, 0.3}, kinked_runs(1.0, 1.0), kResiduals, r);
  ASSERT_EQ(r.estimates.size(), 2u);
  const FitEstimate& h0 = r.estimates[0];
  EXPECT_TRUE(h0.identified) << (r.warnings.empty() ? "" : r.warnings.front());
  EXPECT_EQ(h0.interval_method, "profile");
  EXPECT_NEAR(h0.half_width_95, profile_half_width(1.0) * 20.0, 2e-4 * 20.0);
  const FitEstimate& as = r.estimates[1];
  EXPECT_TRUE(as.identified);
  EXPECT_EQ(as.interval_method, "jacobian");
  EXPECT_NEAR(as.half_width_95, jacobian_half_width() * 20.0, 1e-6 * 20.0);
}

TEST(FitIntervals, AKinkOfUnequalSlopesTakesTheShallowSidesWidth) {
  const FitProblem problem = two_parameter_problem();
  FitResult r;
  describe_optimum(problem, {0.5, 0.3}, kinked_runs(0.5, 2.0), kResiduals, r);
  const FitEstimate& h0 = r.estimates[0];
  EXPECT_TRUE(h0.identified);
  EXPECT_EQ(h0.interval_method, "profile");
  EXPECT_NEAR(h0.half_width_95, profile_half_width(0.5) * 20.0, 2e-4 * 20.0);
  EXPECT_NEAR(std::abs(r.correlation[0][1]), 0.0, 1e-9);
}

TEST(FitIntervals, WithoutAKinkTheIntervalIsTheLinearisedOne) {
  const FitProblem problem = two_parameter_problem();
  FitResult r;
  // Slope 1 on both sides, the optimum away from the corner: no kink at 0.7.
  const FitRuns shifted = [](const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<double>> moved = points;
    for (auto& u : moved) u[0] -= 0.2;  // the corner at 0.7 instead of 0.5 …
    return kinked_runs(1.0, 1.0)(moved);
  };
  describe_optimum(problem, {0.9, 0.3}, shifted, kResiduals, r);  // … and the point above it
  const FitEstimate& h0 = r.estimates[0];
  EXPECT_EQ(h0.interval_method, "jacobian");
  // A constant column of slope 1: variance 1 / N.
  EXPECT_NEAR(h0.half_width_95, 1.959963984540054 / std::sqrt(kN) * 20.0, 1e-6 * 20.0);
}

}  // namespace
}  // namespace smarm
