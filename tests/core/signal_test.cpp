// Reference and voltage signals against their closed forms.
#include "core/control/signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace smarm {
namespace {

constexpr double kPi = std::numbers::pi;

SignalSpec spec(SignalType type, double offset, double amplitude, double period = 10.0,
                double start = 0.0) {
  SignalSpec s;
  s.type = type;
  s.offset = offset;
  s.amplitude = amplitude;
  s.period_s = period;
  s.start_s = start;
  return s;
}

std::vector<std::pair<double, double>> pts_of(std::vector<std::pair<double, double>> p) {
  return p;
}

// The rate must be the derivative of the value wherever the signal is smooth.
void expect_rate_is_derivative(const Signal& sig, double t0, double t1) {
  const double h = 1e-6;
  for (double t = t0; t < t1; t += (t1 - t0) / 97.0) {
    const auto bp = sig.next_breakpoint(t - 2 * h);
    if (bp && *bp < t + 2 * h) continue;
    EXPECT_NEAR(sig.rate(t), (sig.value(t + h) - sig.value(t - h)) / (2 * h),
                1e-5 * (1.0 + std::abs(sig.rate(t))))
        << to_string(sig.spec().type) << " at t = " << t;
  }
}

TEST(Signal, ConstantAndStep) {
  const Signal c(spec(SignalType::constant, 30.0, 99.0));
  EXPECT_DOUBLE_EQ(c.value(123.0), 30.0);
  EXPECT_DOUBLE_EQ(c.rate(5.0), 0.0);
  EXPECT_FALSE(c.next_breakpoint(0.0));
  const Signal s(spec(SignalType::step, 0.0, 30.0, 10.0, 1.0));
  EXPECT_DOUBLE_EQ(s.value(0.999), 0.0);
  EXPECT_DOUBLE_EQ(s.value(1.0), 30.0);
  EXPECT_DOUBLE_EQ(s.rate(2.0), 0.0);
  EXPECT_EQ(s.next_breakpoint(0.0), 1.0);
  EXPECT_FALSE(s.next_breakpoint(1.0));
}

TEST(Signal, SineIsThePapersReference) {
  const Signal s(spec(SignalType::sine, 30.0, 15.0, 60.0));  // θ_d = 30° + 15° sin(2π t/60)
  for (double t : {0.0, 7.0, 15.0, 44.0, 100.0}) {
    EXPECT_NEAR(s.value(t), 30.0 + 15.0 * std::sin(2 * kPi * t / 60.0), 1e-12);
    EXPECT_NEAR(s.rate(t), 15.0 * 2 * kPi / 60.0 * std::cos(2 * kPi * t / 60.0), 1e-12);
  }
  expect_rate_is_derivative(s, 0.1, 120.0);
  const Signal scaled(spec(SignalType::sine, 30.0, 15.0, 60.0), kPi / 180.0);
  EXPECT_NEAR(scaled.value(15.0), 45.0 * kPi / 180.0, 1e-12);
}

// The simulator reads both at once: the same numbers as value() and rate(), before and after
// the start, scaled, and for a kind without a combined form.
TEST(Signal, ValueAndRateAreValueAndRate) {
  const Signal sine(spec(SignalType::sine, 30.0, 15.0, 60.0, 2.0), kPi / 180.0);
  const Signal triangle(spec(SignalType::triangle, 1.0, 2.0, 7.0, 0.5));
  for (const Signal* sig : {&sine, &triangle}) {
    for (int i = 0; i < 2000; ++i) {
      const double t = 0.0137 * i * i;  // 0 to 55 000 s
      const Signal::ValueAndRate both = sig->value_and_rate(t);
      EXPECT_EQ(both.value, sig->value(t)) << to_string(sig->spec().type) << " at t = " << t;
      EXPECT_EQ(both.rate, sig->rate(t)) << to_string(sig->spec().type) << " at t = " << t;
    }
  }
}

TEST(Signal, SquareAndTriangleSwingAroundTheOffset) {
  const Signal sq(spec(SignalType::square, 1.0, 2.0, 10.0, 5.0));
  EXPECT_DOUBLE_EQ(sq.value(6.0), 3.0);
  EXPECT_DOUBLE_EQ(sq.value(11.0), -1.0);
  EXPECT_DOUBLE_EQ(sq.value(16.0), 3.0);
  EXPECT_EQ(sq.next_breakpoint(6.0), 10.0);
  EXPECT_EQ(sq.next_breakpoint(10.0), 15.0);
  // The hysteresis preset's voltage: 0 → 3.2 V → 0 over 120 s.
  const Signal tri(spec(SignalType::triangle, 1.6, 1.6, 120.0));
  EXPECT_NEAR(tri.value(0.0), 0.0, 1e-12);
  EXPECT_NEAR(tri.value(30.0), 1.6, 1e-12);
  EXPECT_NEAR(tri.value(60.0), 3.2, 1e-12);
  EXPECT_NEAR(tri.value(90.0), 1.6, 1e-12);
  EXPECT_NEAR(tri.value(120.0), 0.0, 1e-12);
  EXPECT_NEAR(tri.rate(10.0), 3.2 / 60.0, 1e-12);
  EXPECT_NEAR(tri.rate(70.0), -3.2 / 60.0, 1e-12);
  EXPECT_EQ(tri.next_breakpoint(10.0), 60.0);
  expect_rate_is_derivative(tri, 0.5, 240.0);
}

TEST(Signal, RampRisesOverItsRiseTimeThenHolds) {
  SignalSpec s = spec(SignalType::ramp, 10.0, 20.0, 1.0, 2.0);
  s.rise_time_s = 4.0;
  const Signal r(s);
  EXPECT_DOUBLE_EQ(r.value(1.0), 10.0);
  EXPECT_DOUBLE_EQ(r.value(4.0), 20.0);
  EXPECT_DOUBLE_EQ(r.value(9.0), 30.0);
  EXPECT_DOUBLE_EQ(r.rate(3.0), 5.0);
  EXPECT_DOUBLE_EQ(r.rate(7.0), 0.0);
  EXPECT_EQ(r.next_breakpoint(0.0), 2.0);
  EXPECT_EQ(r.next_breakpoint(2.0), 6.0);
}

TEST(Signal, ChirpSweepsItsFrequencyLinearly) {
  SignalSpec s = spec(SignalType::chirp, 0.0, 1.0);
  s.start_frequency_Hz = 0.1;
  s.end_frequency_Hz = 0.5;
  s.sweep_time_s = 20.0;
  const Signal c(s);
  // φ(τ) = 2π (f0 τ + (f1 − f0) τ² / (2 T)).
  for (double t : {1.0, 5.0, 13.0}) {
    EXPECT_NEAR(c.value(t), std::sin(2 * kPi * (0.1 * t + 0.4 * t * t / 40.0)), 1e-12);
  }
  expect_rate_is_derivative(c, 0.1, 40.0);  // phase-continuous past the sweep
}

TEST(Signal, TableInterpolatesLinearlyAndHoldsItsEnds) {
  SignalSpec s = spec(SignalType::table, 0.0, 0.0);
  s.points = {{0.0, 0.0}, {10.0, 20.0}, {20.0, 20.0}, {30.0, 5.0}};
  const Signal t(s);
  EXPECT_DOUBLE_EQ(t.value(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t.value(5.0), 10.0);
  EXPECT_DOUBLE_EQ(t.value(25.0), 12.5);
  EXPECT_DOUBLE_EQ(t.value(40.0), 5.0);
  EXPECT_DOUBLE_EQ(t.rate(5.0), 2.0);
  EXPECT_DOUBLE_EQ(t.rate(25.0), -1.5);
  EXPECT_DOUBLE_EQ(t.rate(35.0), 0.0);
  EXPECT_EQ(t.next_breakpoint(5.0), 10.0);
  EXPECT_EQ(t.next_breakpoint(10.0), 20.0);
  EXPECT_FALSE(t.next_breakpoint(30.0));
}

TEST(Signal, TableCsvParsing) {
  const auto pts = parse_table_csv("# a comment\ntime_s,theta_deg\n0,0\n 5 , 10\n\n10,30\r\n");
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_DOUBLE_EQ(pts[1].first, 5.0);
  EXPECT_DOUBLE_EQ(pts[2].second, 30.0);
  try {
    parse_table_csv("t,v\n0,1\n2,x\n");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_table_csv("0,1\n0,2\n"), std::runtime_error);  // time does not increase
  EXPECT_THROW(parse_table_csv("# nothing\n"), std::runtime_error);
  // A spreadsheet's "CSV UTF-8" opens with a byte order mark: the header is still a header,
  // a first row still a row.
  EXPECT_EQ(parse_table_csv("\xEF\xBB\xBFtime_s,value\n0,1\n2,3\n"), pts_of({{0, 1}, {2, 3}}));
  EXPECT_EQ(parse_table_csv("\xEF\xBB\xBF"
                            "0,1\n2,3\n"),
            pts_of({{0, 1}, {2, 3}}));
}

TEST(Signal, CheckRejectsUnusableSpecs) {
  EXPECT_TRUE(check(spec(SignalType::sine, 0, 1, 0.0)).has_value());
  EXPECT_TRUE(check(spec(SignalType::sine, std::nan(""), 1)).has_value());
  SignalSpec table = spec(SignalType::table, 0, 0);
  EXPECT_TRUE(check(table).has_value());  // no points
  table.points = {{1.0, 0.0}, {1.0, 1.0}};
  EXPECT_NE(check(table)->find("increase"), std::string::npos);
  EXPECT_FALSE(check(spec(SignalType::constant, 0, 0, 0.0)).has_value());  // period unused
  EXPECT_THROW(Signal(spec(SignalType::square, 0, 1, -1.0)), std::invalid_argument);
}

// Faster than the arm's fastest motion is refused, at the floor's edge exactly.
TEST(Signal, TimesBelowTheFloorAreRefused) {
  EXPECT_NE(check(spec(SignalType::square, 0, 1, 1e-9))->find("at least 0.001 s"),
            std::string::npos);
  EXPECT_TRUE(check(spec(SignalType::triangle, 0, 1, std::nextafter(kMinSignalTime_s, 0.0))));
  EXPECT_FALSE(check(spec(SignalType::triangle, 0, 1, kMinSignalTime_s)));
  SignalSpec ramp = spec(SignalType::ramp, 0, 1);
  ramp.rise_time_s = 1e-4;
  EXPECT_NE(check(ramp)->find("rise_time_s"), std::string::npos);
  SignalSpec chirp = spec(SignalType::chirp, 0, 1);
  chirp.end_frequency_Hz = 1e6;
  EXPECT_NE(check(chirp)->find("end_frequency_Hz"), std::string::npos);
  SignalSpec table = spec(SignalType::table, 0, 0);
  table.points = {{0.0, 0.0}, {1e-6, 1.0}};
  EXPECT_NE(check(table)->find("at least"), std::string::npos);
  table.points = {{0.0, 0.0}, {kMinSignalTime_s, 1.0}};
  EXPECT_FALSE(check(table));
}

// Points written 1 ms apart are 1 ms apart, whatever rounding the decimals take on the way
// into doubles (0.009 − 0.008 is 0.000999…9992): every such table is accepted, near t = 0
// and far from it; a pair closer than 1 ms, or out of order, is still refused.
TEST(Signal, TablePointsOneMillisecondApartAreAccepted) {
  for (const double start : {0.0, 1.0, 997.0, 86399.0, 999990.0}) {
    std::string text = "time_s,value\n";
    for (int i = 0; i <= 1000; ++i) {
      char row[64];
      std::snprintf(row, sizeof row, "%.3f,%d\n", start + 0.001 * i, i % 7);
      text += row;
    }
    SignalSpec table = spec(SignalType::table, 0, 0);
    table.points = parse_table_csv(text);
    ASSERT_EQ(table.points.size(), 1001u);
    EXPECT_FALSE(check(table)) << "from " << start << " s: " << *check(table);
  }
  SignalSpec table = spec(SignalType::table, 0, 0);
  table.points = {{0.008, 8.0}, {0.009, 9.0}};
  EXPECT_FALSE(check(table)) << *check(table);
  table.points = {{0.008, 8.0}, {0.0089, 9.0}};  // 0.9 ms
  EXPECT_EQ(check(table),
            "points[1]: times must increase by at least 0.001 s (0.0089 s after 0.008 s)");
  table.points = {{0.0, 0.0}, {0.009, 9.0}, {0.008, 8.0}};  // back in time
  EXPECT_EQ(check(table),
            "points[2]: times must increase by at least 0.001 s (0.008 s after 0.009 s)");
  table.points = {{0.0, 0.0}, {kMinSignalTime_s - 1e-12, 1.0}};
  EXPECT_TRUE(check(table)) << "a picosecond short is short";
}

// 1e308° is no reference (the solver failed on it at t = 0): an offset, an amplitude or a
// table value beyond a million in the owner's unit is refused; a million is kept.
TEST(Signal, ValuesBeyondAMillionAreRefused) {
  SignalSpec sine = spec(SignalType::sine, 1e6, -1e6);
  EXPECT_FALSE(check(sine));
  sine.offset = 1e308;
  EXPECT_EQ(check(sine), "offset: must be within ±1e+06 (got 1e+308)");
  sine.offset = 0.0;
  sine.amplitude = -2e6;
  EXPECT_EQ(check(sine), "amplitude: must be within ±1e+06 (got -2e+06)");
  SignalSpec table = spec(SignalType::table, 0, 0);
  table.points = {{0.0, 0.0}, {1.0, 1e7}};
  EXPECT_EQ(check(table), "points[1]: the value must be within ±1e+06 (got 1e+07)");
}

// A breakpoint lies strictly after the time asked about, even where start + τ rounds.
TEST(Signal, NextBreakpointIsStrictlyLater) {
  SignalSpec r = spec(SignalType::ramp, 0, 1, 10.0, 0.3);
  r.rise_time_s = 0.6;
  const Signal ramp(r);
  const double end = *ramp.next_breakpoint(0.5);
  EXPECT_FALSE(ramp.next_breakpoint(end));
  const Signal sq(spec(SignalType::square, 0, 1, 0.3, 0.1));
  for (double t = 0.0; t < 30.0; t = *sq.next_breakpoint(t)) {
    ASSERT_GT(*sq.next_breakpoint(t), t);
  }
}

TEST(Signal, TypeNamesRoundTrip) {
  for (SignalType t : kSignalTypes) EXPECT_EQ(signal_type_from_string(to_string(t)), t);
  EXPECT_FALSE(signal_type_from_string("sawtooth"));
}

}  // namespace
}  // namespace smarm
