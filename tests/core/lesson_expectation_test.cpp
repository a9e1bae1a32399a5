// The claims a lesson step makes about its run (docs/lessons.md, "Expectations"): the grammar
// on samples with hand-set values, strict parsing with one-line reasons, and every claim of
// every built-in lesson borne out by the run the window would make (issue 22, case 5).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/control/controller_registry.hpp"
#include "core/lesson/lesson.hpp"
#include "core/lesson/lesson_walk.hpp"

namespace smarm {
namespace {

const ControllerKind& kind(std::string_view type) { return *find_controller_kind(type); }

Expectation::Outcome on(const std::string& claim, const std::vector<Sample>& samples) {
  return Expectation::parse(claim, kind("adaptive"), true).evaluate(samples);
}

Sample at(double theta, double ref, double volts = 0.0) {
  Sample s;
  s.theta_deg = theta;
  s.theta_ref_deg = ref;
  s.voltage_V = volts;
  return s;
}

std::string parse_error(const std::string& claim, std::string_view type = "adaptive",
                        bool reference = true) {
  try {
    Expectation::parse(claim, kind(type), reference);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(LessonExpectation, ComparesTheValuesAtTheStepsEnd) {
  // The window at lesson 2's t = 40 s (issue 22): θ = 38.9° above θ_d = 17.0°, V = 0.
  const std::vector<Sample> end = {at(10.0, 30.0, 10.0), at(38.9, 17.0, 0.0)};
  const auto above = on("theta_deg > theta_ref_deg + 5", end);
  EXPECT_TRUE(above.holds);
  EXPECT_DOUBLE_EQ(above.lhs, 38.9);
  EXPECT_DOUBLE_EQ(above.rhs, 22.0);
  EXPECT_FALSE(on("theta_deg < theta_ref_deg", end).holds);  // "far below": not at the end
  EXPECT_TRUE(on("voltage_V == 0", end).holds);
  EXPECT_TRUE(on("voltage_V <= 0", end).holds);
  EXPECT_FALSE(on("voltage_V >= 10", end).holds);
  EXPECT_TRUE(on("abs(theta_deg - 39) < 0.2", end).holds);
  EXPECT_TRUE(on("theta_deg == 39 ± 0.2", end).holds);
  EXPECT_TRUE(on("theta_deg ≈ 39 +- 0.15", end).holds);
  EXPECT_FALSE(on("theta_deg == 39 ± 0.05", end).holds);
  EXPECT_TRUE(on("2 * theta_deg / 2 - -1 > 39.8", end).holds);  // 39.9
  EXPECT_TRUE(on("-theta_deg < -(30 + 8)", end).holds);
}

TEST(LessonExpectation, EqualIsEqualButForRounding) {
  EXPECT_TRUE(on("voltage_V == 0", {at(0, 0, 1e-12)}).holds);
  EXPECT_FALSE(on("voltage_V == 0", {at(0, 0, 1e-6)}).holds);
  EXPECT_TRUE(on("theta_deg == 1e6", {at(1e6 + 1e-4, 0)}).holds);  // 1e-9 of the size
}

TEST(LessonExpectation, MinAndMaxRangeOverTheStep) {
  std::vector<Sample> cycle;
  for (int i = 0; i <= 100; ++i) cycle.push_back(at(27.5 + 6.5 * std::sin(0.3 * i), 30.0));
  const auto swing = on("max(theta_deg) - min(theta_deg) > 12", cycle);
  EXPECT_TRUE(swing.holds);
  EXPECT_NEAR(swing.lhs, 13.0, 0.2);
  EXPECT_TRUE(on("min(theta_deg) < 21.1", cycle).holds);
  EXPECT_TRUE(on("max(theta_deg) > 33.9", cycle).holds);
}

TEST(LessonExpectation, NamesTheControllersStates) {
  Sample s = at(0, 0);
  const auto& kinds = controller_kinds();
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    if (kinds[k].type == "adaptive") s.controller_kind = static_cast<int>(k);
  }
  s.controller_state[0] = 4.25;
  EXPECT_TRUE(on("beta_hat == 4.25", {s}).holds);
  s.controller_kind = -1;  // a law not known: its states are not there
  EXPECT_FALSE(on("beta_hat == 4.25", {s}).holds);
}

TEST(LessonExpectation, NaNNeverHolds) {
  const std::vector<Sample> s = {at(std::nan(""), 0)};
  for (const char* c :
       {"theta_deg > 0", "theta_deg < 0", "theta_deg == 0 ± 1e300", "abs(theta_deg) >= 0"}) {
    EXPECT_FALSE(on(c, s).holds) << c;
  }
  EXPECT_FALSE(on("theta_deg > 0", {}).holds);  // no samples: nothing to bear it out
}

TEST(LessonExpectation, AMalformedClaimIsRefusedWithAShortReason) {
  EXPECT_EQ(parse_error("thta_deg > 2"),
            "unknown name \"thta_deg\" (a CSV column such as theta_deg, theta_ref_deg, "
            "voltage_V, temperature_C, martensite, beta_hat)");
  EXPECT_EQ(parse_error("theta_deg"), "a comparison (< <= > >= ==) is missing");
  EXPECT_EQ(parse_error("theta_deg = 2"), "expected a comparison (< <= > >= ==) at \"= 2\"");
  EXPECT_EQ(parse_error("theta_deg > 0x10"), "\"0x10\" is not a number");
  EXPECT_EQ(parse_error("theta_deg > 1e999"), "1e999 is beyond the range of numbers");
  EXPECT_EQ(parse_error("theta_deg > nan"),
            "unknown name \"nan\" (a CSV column such as theta_deg, theta_ref_deg, voltage_V, "
            "temperature_C, martensite, beta_hat)");
  EXPECT_EQ(parse_error("theta_deg < 2 ± 1"), "a tolerance ± goes only with == or ≈");
  EXPECT_EQ(parse_error("sqrt(theta_deg) > 1"),
            "unknown function \"sqrt\" (abs, min and max are known)");
  EXPECT_EQ(parse_error("abs(theta_deg > 1"), "expected ) at \"> 1\"");
  EXPECT_EQ(parse_error("theta_deg > 1 2"), "unexpected \"2\"");
  EXPECT_EQ(parse_error("beta_hat > 1", "pid"),
            "\"beta_hat\" is not a state of the pid controller this step runs (it has "
            "integral_V, filter_rad)");
  EXPECT_EQ(parse_error("theta_ref_deg > 1", "open_loop", false),
            "theta_ref_deg: the step's run has no reference");
  EXPECT_EQ(parse_error(std::string(300, '(')), "longer than 200 characters");
  EXPECT_EQ(parse_error(std::string(20, '(') + "1" + std::string(20, ')') + " > 0"),
            "nested deeper than 16");
}

TEST(LessonExpectation, ALessonStepCarriesItsClaims) {
  const Lesson l = lesson_from_markdown(R"(---
title: t
---
preset: step
run_to_s: 30
expect: theta_deg > 1000
expect: max(theta_deg) > 20

x
)",
                                        "l.md");
  ASSERT_EQ(l.steps[0].expect.size(), 2u);
  const auto runs = walk_lesson(l);
  ASSERT_EQ(runs.size(), 1u);
  ASSERT_EQ(runs[0].outcomes.size(), 2u);
  EXPECT_FALSE(runs[0].outcomes[0].holds);  // a false claim is caught
  EXPECT_TRUE(runs[0].outcomes[1].holds);
  EXPECT_EQ(runs[0].samples.back().t_s, 30.0);
  try {
    lesson_from_markdown("---\ntitle: t\n---\npreset: step\nexpect: theta_deg > 1\n\nx\n", "l.md");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "l.md: steps[0].expect: needs run_to_s: a claim is about the run where the "
                 "step stops it");
  }
}

// Every claim of every lesson that comes with the workbench holds on the run the window
// makes of it when nobody touches a control; every step that runs makes one.
TEST(LessonExpectation, EveryBuiltInLessonsClaimsHold) {
  int lessons = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SMARM_LESSONS_DIR)) {
    const Lesson l = load_lesson_file(entry.path());
    const auto runs = walk_lesson(l);
    ++lessons;
    for (std::size_t i = 0; i < l.steps.size(); ++i) {
      const LessonStep& st = l.steps[i];
      if (st.run_to_s) {
        EXPECT_FALSE(st.expect.empty())
            << entry.path().filename() << " step " << i + 1 << " runs but claims nothing";
      }
      for (std::size_t k = 0; k < st.expect.size(); ++k) {
        EXPECT_TRUE(runs[i].outcomes[k].holds)
            << entry.path().filename() << " step " << i + 1 << ": " << st.expect[k].text() << " ("
            << runs[i].outcomes[k].lhs << ", " << runs[i].outcomes[k].rhs << ")";
      }
    }
  }
  EXPECT_EQ(lessons, 4);
}

}  // namespace
}  // namespace smarm
