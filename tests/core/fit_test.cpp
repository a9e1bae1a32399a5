// The fit (core/fit, docs/identification.md): logs the project makes with known parameters
// are recovered within the intervals the fit reports, the intervals cover the truth as often
// as a 95 % interval should, a parameter the log cannot tell is reported as such, and bad
// logs are refused naming their line.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "core/fit/fit_solver.hpp"
#include "tests/core/fit_logs.hpp"

namespace smarm {
namespace {

using fit_testing::changed_truth;
using fit_testing::LogRecipe;
using fit_testing::make_log;

const char* const kSix[] = {"plant.h0_W_per_m2K=10:40", "plant.A_s_C=80:120",
                            "plant.A_f_C=85:130",       "plant.M_s_C=45:85",
                            "plant.M_f_C=35:75",        "plant.eps_L=0.01:0.04"};

double truth_of(const Scenario& s, const FitParameter& p) {
  return s.plant.*p.info->member / p.info->to_si;
}

FitResult fit_log(const CsvLog& log, const std::vector<std::string>& params,
                  std::vector<FitParameter>& parsed, std::uint64_t seed = 1) {
  const Scenario base = load_preset("paper-hysteresis");
  parsed.clear();
  for (const auto& p : params) parsed.push_back(parse_fit_parameter(p, base));
  FitProblem problem(base, fit_data(log, {}, "log.csv"), parsed);
  FitSettings settings;
  settings.jobs = 2;
  settings.seed = seed;
  return fit(problem, settings);
}

std::string csv_text(const std::string& header, int rows,
                     const std::function<std::string(int)>& row) {
  std::string text = header + "\n";
  for (int i = 0; i < rows; ++i) text += row(i) + "\n";
  return text;
}

std::string refusal(const std::string& text) {
  try {
    std::istringstream in(text);
    const CsvLog log = read_csv_log(in);
    fit_data(log, {}, "rig.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// The log: the six parameters 20 % off Table 1, noise of 0.2° on θ and 1 K on T,
// logged at 20 Hz (not the 100 Hz of the preset), with a few samples dropped.
TEST(Fit, SixParametersTwentyPercentOffAreRecoveredWithinTheirIntervals) {
  LogRecipe recipe;
  recipe.truth = changed_truth(20.0);
  recipe.dropped = {7, 500, 501, 502, 4321, 9000};
  const CsvLog log = make_log(recipe);
  ASSERT_EQ(log.samples.size(), 9601u - recipe.dropped.size());
  std::vector<FitParameter> params;
  const FitResult r = fit_log(log, {std::begin(kSix), std::end(kSix)}, params);
  ASSERT_EQ(r.estimates.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) {
    const auto& e = r.estimates[j];
    const double truth = truth_of(recipe.truth, params[j]);
    SCOPED_TRACE(e.key);
    EXPECT_TRUE(e.identified);
    EXPECT_FALSE(e.at_bound);
    EXPECT_LE(std::abs(e.value - truth), e.half_width_95) << e.value << " vs " << truth;
    // An interval that says something: within 5 % of the value.
    EXPECT_LT(e.half_width_95, 0.05 * std::abs(truth));
  }
  // The noise estimated from the residual is the noise added.
  ASSERT_EQ(r.outputs.size(), 2u);
  EXPECT_EQ(r.outputs[0].column, "theta_deg");
  EXPECT_NEAR(r.outputs[0].rms_residual, 0.2, 0.01);
  EXPECT_NEAR(r.outputs[1].rms_residual, 1.0, 0.05);
  EXPECT_GT(r.outputs[0].rms_at_start, 10 * r.outputs[0].rms_residual);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(r.correlation[j][j], 1.0, 1e-9);
}

// Over 20 seeds of the noise (and of the multi-start), each of the six parameters' 95 %
// intervals holds the truth at least 18 times (a calibrated interval: 18 or more with
// probability 0.92). The log at 5 Hz, to keep the twenty fits short.
TEST(FitSlow, IntervalsCoverTheTruthInEighteenOfTwentyRepeats) {
  const Scenario truth = changed_truth(5.0);
  const std::vector<std::string> keys{std::begin(kSix), std::end(kSix)};
  std::vector<int> covered(keys.size(), 0);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    LogRecipe recipe;
    recipe.truth = truth;
    recipe.seed = seed;
    std::vector<FitParameter> params;
    const FitResult r = fit_log(make_log(recipe), keys, params, seed);
    for (std::size_t j = 0; j < keys.size(); ++j) {
      const auto& e = r.estimates[j];
      const double off = std::abs(e.value - truth_of(truth, params[j]));
      covered[j] += e.identified && off <= e.half_width_95;
    }
  }
  for (std::size_t j = 0; j < keys.size(); ++j) EXPECT_GE(covered[j], 18) << keys[j];
}

// Below A_s the wire never transforms: the log says nothing of A_f, and the fit says so
// instead of giving a number with an interval.
TEST(Fit, AParameterTheLogCannotTellIsReportedAsSuch) {
  LogRecipe recipe;
  recipe.truth = load_preset("paper-hysteresis");
  recipe.truth.output_rate_hz = 5.0;
  recipe.truth.controller.voltage.offset = 0.6;  // a 0 … 1.2 V triangle: T stays below A_s
  recipe.truth.controller.voltage.amplitude = 0.6;
  const CsvLog log = make_log(recipe);
  double hottest = -1e9;
  for (const auto& s : log.samples) {
    hottest = std::max(hottest, s.temperature_C);
  }
  ASSERT_LT(hottest, recipe.truth.plant.A_s_C - 10.0);  // noise included
  std::vector<FitParameter> params;
  const FitResult r = fit_log(log, {"plant.h0_W_per_m2K", "plant.A_f_C"}, params);
  EXPECT_TRUE(r.estimates[0].identified);
  EXPECT_LE(std::abs(r.estimates[0].value - 20.0), r.estimates[0].half_width_95);
  EXPECT_FALSE(r.estimates[1].identified);
  EXPECT_TRUE(std::isnan(r.estimates[1].half_width_95));
  bool warned = false;
  for (const auto& w : r.warnings)
    warned = warned || w.starts_with("plant.A_f_C is not identified");
  EXPECT_TRUE(warned);
}

TEST(Fit, ALogWithoutAVoltageColumnIsRefused) {
  const std::string e =
      refusal(csv_text("t_s,theta_deg", 20, [](int i) { return std::to_string(0.1 * i) + ",1"; }));
  EXPECT_EQ(e, "rig.csv: no 'voltage_V' column: the fit drives the plant with the log's voltage");
}

TEST(Fit, ALogWhoseTimeDoesNotIncreaseIsRefusedNamingTheLine) {
  const std::string e = refusal(csv_text("t_s,voltage_V,theta_deg", 20, [](int i) {
    return std::to_string(i == 12 ? 0.5 : 0.1 * i) + ",1,2";
  }));
  // The header is line 1: row 12 is line 14.
  EXPECT_EQ(e, "line 14: t_s does not increase");
}

TEST(Fit, ANaNInTheLogIsRefusedNamingTheLine) {
  const std::string v = refusal(csv_text("t_s,voltage_V,theta_deg", 20, [](int i) {
    return std::to_string(0.1 * i) + (i == 5 ? ",nan" : ",1") + ",2";
  }));
  EXPECT_EQ(v, "rig.csv: line 7: voltage_V is not a number");
  const std::string t = refusal(csv_text("t_s,voltage_V,theta_deg,temperature_C", 20, [](int i) {
    return std::to_string(0.1 * i) + ",1,2" + (i == 9 ? ",nan" : ",30");
  }));
  EXPECT_EQ(t, "rig.csv: line 11: temperature_C is not a number");
}

TEST(Fit, ALogOfFewerThanTenSamplesIsRefused) {
  const std::string e = refusal(csv_text("t_s,voltage_V,theta_deg", 9,
                                         [](int i) { return std::to_string(0.1 * i) + ",1,2"; }));
  EXPECT_EQ(e, "rig.csv: 9 samples in the window: a fit needs at least 10");
}

TEST(Fit, AParameterIsItsSetKeyWithARangeWithinThePlausibleOne) {
  const Scenario base;
  const FitParameter h0 = parse_fit_parameter("plant.h0_W_per_m2K", base);
  EXPECT_EQ(h0.lo, 10.0);
  EXPECT_EQ(h0.hi, 30.0);
  const FitParameter as = parse_fit_parameter("plant.A_s_C=70:100", base);
  EXPECT_EQ(as.lo, 70.0);
  EXPECT_EQ(as.hi, 100.0);
  EXPECT_THROW(parse_fit_parameter("controller.K", base), FitError);
  EXPECT_THROW(parse_fit_parameter("plant.A_s_C=100:70", base), FitError);
  EXPECT_THROW(parse_fit_parameter("plant.h0_W_per_m2K=-1:5", base), FitError);
}

// The voltage program is the log's, linear between samples: corners kept, the straight
// runs between them one segment each.
TEST(Fit, TheVoltageProgramKeepsTheLogsCornersOnly) {
  FitData d;
  for (int i = 0; i <= 40; ++i) {
    d.t_s.push_back(0.5 * i);
    d.voltage_V.push_back(i <= 20 ? 0.1 * i : 2.0 - 0.1 * (i - 20));
  }
  const SignalSpec spec = voltage_program(d);
  ASSERT_EQ(spec.points.size(), 3u);
  EXPECT_DOUBLE_EQ(spec.points[1].first, 10.0);
  EXPECT_DOUBLE_EQ(spec.points[1].second, 2.0);
  d.voltage_V[7] += 1e-3;  // a bump is a corner on each side
  EXPECT_EQ(voltage_program(d).points.size(), 6u);
}

}  // namespace
}  // namespace smarm
