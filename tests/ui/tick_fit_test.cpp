// How many axis numbers fit (ui/plots/tick_fit.hpp), against counts worked out by hand: at
// 200 % text a 75 px tall plot has room for about three numbers, not the nine of its step.
#include <gtest/gtest.h>

#include "ui/plots/tick_fit.hpp"

using namespace smarm::ui;

TEST(TickFit, AStepThatFitsIsKept) {
  // 0 … 90° in 15° steps: 7 numbers, 30 px each, on 300 px.
  EXPECT_DOUBLE_EQ(fitted_step(90.0, 15.0, 300.0, 30.0), 15.0);
}

TEST(TickFit, ATooDenseStepGrowsAlongOneTwoFive) {
  // 7 numbers do not fit on 100 px 30 px apart (4 do): 15 → 20 (5 numbers) → 50 (2).
  EXPECT_DOUBLE_EQ(fitted_step(90.0, 15.0, 100.0, 30.0), 50.0);
  // ξ: −0.05 … 1.05 in 0.25 steps, 5 numbers; room for 4: 0.5 (0, 0.5, 1).
  EXPECT_DOUBLE_EQ(fitted_step(1.1, 0.25, 98.0, 30.0), 0.5);
}

TEST(TickFit, NeverFewerThanTwoNumbers) {
  // Room for one number only: 1 (0 and 1), the largest step that still leaves two.
  EXPECT_DOUBLE_EQ(fitted_step(1.1, 0.25, 20.0, 30.0), 1.0);
  EXPECT_EQ(fitted_max_major(20.0, 30.0), 2);
}

TEST(TickFit, RoomIsTheLabelAndAGap) {
  EXPECT_DOUBLE_EQ(tick_room(14.0, 14.0), 17.5);
  EXPECT_DOUBLE_EQ(tick_room(30.0, 4.0), 32.0);  // 2 px at least
}

TEST(TickFit, ALaidOutAxisOnly) {
  EXPECT_DOUBLE_EQ(fitted_step(90.0, 15.0, 0.0, 30.0), 15.0);
  EXPECT_EQ(fitted_max_major(0.0, 30.0), 8);
}

TEST(TickFit, MaxMajorFromTheLength) {
  // 400 px at 40 px a number: 10 numbers, 9 intervals asked at most (Qwt may add one), 8 cap.
  EXPECT_EQ(fitted_max_major(400.0, 40.0), 8);
  EXPECT_EQ(fitted_max_major(200.0, 40.0), 4);
}

TEST(TickFit, NiceSteps) {
  EXPECT_DOUBLE_EQ(nice_step(2.0), 2.0);
  EXPECT_DOUBLE_EQ(nice_step(2.1), 5.0);
  EXPECT_DOUBLE_EQ(nice_step(0.3), 0.5);
  EXPECT_DOUBLE_EQ(nice_step(7.0), 10.0);
}

TEST(TickFit, TwoNumbersOnEveryAxis) {
  // −2.5 … 41.4 divided by Qwt into at most 2 intervals gives a step of 50: only 0 is on it.
  EXPECT_EQ(multiples_in(-2.5, 41.4, 50.0), 1);
  EXPECT_DOUBLE_EQ(step_with_two_numbers(-2.5, 41.4, 50.0), 20.0);  // 0, 20, 40
  EXPECT_EQ(multiples_in(-2.5, 41.4, 20.0), 3);
  EXPECT_DOUBLE_EQ(step_with_two_numbers(0.0, 10.0, 5.0), 5.0);  // already 0, 5, 10
  EXPECT_DOUBLE_EQ(step_with_two_numbers(0.1, 0.9, 1.0), 0.2);   // 0.5 alone, then 0.2 … 0.8
}
