// The voltage axis's room for its limit lines' labels (ui/plots/axis_fit.hpp), against margins
// worked out by hand: outside the limits a label takes its own height of the canvas, which is
// m / (range + 2 m) of its height for a margin m.
#include <gtest/gtest.h>

#include "ui/plots/axis_fit.hpp"

using namespace smarm::ui;

TEST(VoltageMargin, LabelsOutsideTakeTheirHeightOfTheCanvas) {
  // 0 … 10 V on 200 px with 20 px labels: m = 20 · 10 / (200 − 40) = 1.25 V; the axis spans
  // 12.5 V, 16 px a volt, so the margin is the label's 20 px.
  const VoltageMargin m = voltage_margin(10.0, 20.0, 200.0);
  EXPECT_TRUE(m.labels_outside);
  EXPECT_DOUBLE_EQ(m.margin_V, 1.25);
  EXPECT_DOUBLE_EQ(m.margin_V / (10.0 + 2.0 * m.margin_V) * 200.0, 20.0);
}

TEST(VoltageMargin, NeverLessThanFivePercent) {
  // On 2000 px a 20 px label needs 20 · 10 / 1960 ≈ 0.10 V: 5 % of 10 V, 0.5 V, is kept.
  const VoltageMargin m = voltage_margin(10.0, 20.0, 2000.0);
  EXPECT_TRUE(m.labels_outside);
  EXPECT_DOUBLE_EQ(m.margin_V, 0.5);
}

TEST(VoltageMargin, AShortPlotKeepsItsLabelsInside) {
  // Four labels (80 px) do not fit in 79 px: both labels inside, and the 5 % margin only.
  const VoltageMargin inside = voltage_margin(10.0, 20.0, 79.0);
  EXPECT_FALSE(inside.labels_outside);
  EXPECT_DOUBLE_EQ(inside.margin_V, 0.5);
  // At exactly four labels' height they go outside: m = 20 · 10 / 40 = 5 V.
  const VoltageMargin edge = voltage_margin(10.0, 20.0, 80.0);
  EXPECT_TRUE(edge.labels_outside);
  EXPECT_DOUBLE_EQ(edge.margin_V, 5.0);
}
