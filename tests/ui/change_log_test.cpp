// The change markers of a run (ui/session/change_log.hpp) without a window: a drag is one
// marker that grows, the merge window and the fields decide what is one change, and a drag
// back to where it started leaves no marker.
#include <gtest/gtest.h>

#include "core/scenario/presets.hpp"
#include "ui/session/change_log.hpp"

namespace smarm::ui {
namespace {

using namespace std::chrono_literals;

Scenario with_gain(const Scenario& s, const char* key, double value) {
  Scenario out = s;
  out.controller.set(key, value);
  return out;
}

class ChangeLogTest : public ::testing::Test {
 protected:
  Scenario start_ = load_preset("paper-tracking");  // K = 10, α = 2
  ChangeLog log_;
  ChangeLog::Clock::time_point t0_ = ChangeLog::Clock::now();
};

TEST_F(ChangeLogTest, ADragIsOneMarkerAtWhereItStarted) {
  Scenario s = start_;
  for (int k = 1; k <= 5; ++k) {
    const Scenario next = with_gain(s, "K", 10.0 - k);
    EXPECT_TRUE(log_.record(s, next, 3.0 + 0.1 * k, t0_ + k * 100ms));
    s = next;
  }
  ASSERT_EQ(log_.markers().size(), 1u);
  EXPECT_EQ(log_.markers()[0].t_s, 3.1);
  EXPECT_EQ(log_.markers()[0].label, "K 10 → 5");
}

TEST_F(ChangeLogTest, ThePauseThatEndsAChangeIsTheMergeWindow) {
  const Scenario a = with_gain(start_, "K", 8.0);
  const Scenario b = with_gain(a, "K", 6.0);
  const Scenario c = with_gain(b, "K", 4.0);
  log_.record(start_, a, 1.0, t0_);
  log_.record(a, b, 2.0, t0_ + kMergeWindow - 1ms);  // still the same drag
  log_.record(b, c, 3.0, t0_ + 2 * kMergeWindow);    // a pause past the window: a new one
  ASSERT_EQ(log_.markers().size(), 2u);
  EXPECT_EQ(log_.markers()[0].label, "K 10 → 6");
  EXPECT_EQ(log_.markers()[1].t_s, 3.0);
  EXPECT_EQ(log_.markers()[1].label, "K 6 → 4");
}

TEST_F(ChangeLogTest, OtherFieldsAreAnotherMarker) {
  const Scenario a = with_gain(start_, "K", 8.0);
  const Scenario b = with_gain(a, "alpha", 3.0);
  log_.record(start_, a, 1.0, t0_);
  log_.record(a, b, 1.1, t0_ + 10ms);
  ASSERT_EQ(log_.markers().size(), 2u);
  EXPECT_EQ(log_.markers()[1].label, "α 2 → 3");
}

TEST_F(ChangeLogTest, ADragBackToWhereItStartedLeavesNoMarker) {
  const Scenario earlier = with_gain(start_, "alpha", 3.0);
  log_.record(start_, earlier, 1.0, t0_);
  const Scenario up = with_gain(earlier, "K", 12.0);
  log_.record(earlier, up, 5.0, t0_ + 5s);
  log_.record(up, earlier, 5.1, t0_ + 5s + 100ms);
  ASSERT_EQ(log_.markers().size(), 1u);
  EXPECT_EQ(log_.markers()[0].label, "α 2 → 3");
  // The drag goes on: a marker of its own from here, and the earlier one keeps its label.
  const Scenario down = with_gain(earlier, "K", 9.0);
  log_.record(earlier, down, 5.2, t0_ + 5s + 200ms);
  ASSERT_EQ(log_.markers().size(), 2u);
  EXPECT_EQ(log_.markers()[0].label, "α 2 → 3");
  EXPECT_EQ(log_.markers()[1].t_s, 5.2);
  EXPECT_EQ(log_.markers()[1].label, "K 10 → 9");
}

TEST_F(ChangeLogTest, AChangeOfNoFieldMarksNothingAndANewRunClears) {
  EXPECT_FALSE(log_.record(start_, start_, 1.0, t0_));
  EXPECT_TRUE(log_.markers().empty());
  const Scenario a = with_gain(start_, "K", 8.0);
  log_.record(start_, a, 1.0, t0_);
  log_.clear();
  EXPECT_TRUE(log_.markers().empty());
  // The same fields right after a new run start a new marker.
  log_.record(a, with_gain(a, "K", 7.0), 0.5, t0_ + 10ms);
  ASSERT_EQ(log_.markers().size(), 1u);
  EXPECT_EQ(log_.markers()[0].label, "K 8 → 7");
}

}  // namespace
}  // namespace smarm::ui
