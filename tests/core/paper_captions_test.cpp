// The captions of `smarm paper`'s figures quote the figures they are given, rounded as the
// caption says; the figures are the paper's, in its order, each drawn from its run.
#include "core/study/paper_captions.hpp"

#include <gtest/gtest.h>

namespace smarm {
namespace {

HysteresisFigures some_loop() {
  HysteresisFigures h;
  h.voltage_min_V = 0.0;
  h.voltage_max_V = 4.5;
  h.cycles = 4;
  h.rise_temperature_C = 62.6;
  h.fall_temperature_C = 48.2;
  h.at_voltage_V = 2.8;
  h.loop_width_deg = 11.26;
  h.first_cycle_offset_deg = 3.04;
  h.last_cycle_closure_deg = 0.034;
  return h;
}

TrackingFigures some_tracking() {
  TrackingFigures t;
  t.from_s = 120.0;
  t.rms_error_deg = 1.234;
  t.max_error_deg = 3.457;
  t.voltage_min_V = 0.0;
  t.voltage_max_V = 10.0;
  t.startup_saturated_s = 4.567;
  t.saturated_fraction = 0.1234;
  t.peak_temperature_C = 249.6;
  return t;
}

TEST(PaperCaptions, Fig4QuotesTheLoopRoundedAsItSays) {
  EXPECT_EQ(hysteresis_caption(some_loop()),
            "Paper: the arm's open-loop input-output behaviour is a hysteresis loop. This model, "
            "V a triangle 0.0 -> 4.5 V, 4 cycles (light to dark): theta passes 30 deg at T = 63 "
            "°C heating and 48 °C cooling; at 2.8 V the cooling branch is 11.3 deg above the "
            "heating one (third cycle). The rate form of eq. (9) leaves the first cycle 3.0 deg "
            "up; the last cycle closes to within 0.03 deg.");
}

TEST(PaperCaptions, Figs5And6QuoteTheTrackingRun) {
  EXPECT_EQ(tracking_caption(some_tracking()),
            "Paper: the adaptive controller compensates the unknown hysteresis and tracks the "
            "sine 30 + 15 sin(2 pi t / 60 s) deg satisfactorily. This model: RMS error 1.23 deg, "
            "peak 3.46 deg over t >= 120 s (reference implementation: about 1.0 and 3.3 deg). "
            "The start-up is violent: V sits at its limit for 4.57 s and the wire reaches 250 "
            "°C.");
  EXPECT_EQ(voltage_caption(some_tracking()),
            "Paper: the control voltage is restricted to 0-10 V to avoid overheating the wire, "
            "which adds a saturation nonlinearity. This model: V from 0.00 to 10.00 V, at a limit "
            "12.3 % of the run (red spans).");
}

// Each number comes from the figure it names: change one and only its quote changes.
TEST(PaperCaptions, EachQuoteFollowsItsFigure) {
  HysteresisFigures h = some_loop();
  h.loop_width_deg = 7.0;
  h.cycles = 5;
  h.fall_temperature_C = 40.4;
  const std::string c4 = hysteresis_caption(h);
  EXPECT_NE(c4.find("the cooling branch is 7.0 deg above"), std::string::npos) << c4;
  EXPECT_NE(c4.find("5 cycles"), std::string::npos) << c4;
  EXPECT_NE(c4.find("heating and 40 °C cooling"), std::string::npos) << c4;
  EXPECT_NE(c4.find("T = 63 °C heating"), std::string::npos) << c4;
  TrackingFigures t = some_tracking();
  t.from_s = 60.0;
  t.rms_error_deg = 0.5;
  t.voltage_min_V = 1.5;
  t.saturated_fraction = 0.5;
  const std::string c5 = tracking_caption(t);
  EXPECT_NE(c5.find("RMS error 0.50 deg, peak 3.46 deg over t >= 60 s"), std::string::npos) << c5;
  const std::string c6 = voltage_caption(t);
  EXPECT_NE(c6.find("V from 1.50 to 10.00 V, at a limit 50.0 %"), std::string::npos) << c6;
}

TEST(PaperCaptions, TheFiguresAreFigs4To6EachFromItsRun) {
  const auto figures = paper_figures(some_loop(), some_tracking());
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(figures[0].name, "fig4-hysteresis");
  EXPECT_EQ(figures[1].name, "fig5-tracking");
  EXPECT_EQ(figures[2].name, "fig6-voltage");
  EXPECT_EQ(figures[0].run, PaperRun::hysteresis);
  EXPECT_EQ(figures[1].run, PaperRun::tracking);
  EXPECT_EQ(figures[2].run, PaperRun::tracking);
  // Fig. 4 is the loop (θ against V); Figs 5 and 6 are the first and second time plots.
  EXPECT_EQ(figures[0].request.layout, FigureLayout::xy);
  EXPECT_FALSE(figures[0].request.only_time_plot);
  EXPECT_EQ(figures[1].request.only_time_plot, 0);
  EXPECT_EQ(figures[2].request.only_time_plot, 1);
  EXPECT_EQ(figures[0].request.title,
            "Fig. 4: open-loop hysteresis of the arm (preset paper-hysteresis)");
  EXPECT_EQ(figures[1].request.title,
            "Fig. 5: joint angle tracking (preset paper-tracking, K = 10, alpha = 2, Gamma = 0.2)");
  EXPECT_EQ(figures[2].request.title, "Fig. 6: control input (preset paper-tracking)");
  EXPECT_EQ(figures[0].request.caption, hysteresis_caption(some_loop()));
  EXPECT_EQ(figures[1].request.caption, tracking_caption(some_tracking()));
  EXPECT_EQ(figures[2].request.caption, voltage_caption(some_tracking()));
}

}  // namespace
}  // namespace smarm
