// The captions of `smarm paper`'s figures quote the figures they are given, rounded as the
// caption says; the figures are the paper's, in its order, each drawn from its run.
#include "core/study/paper_captions.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
  t.startup_s = 60.0;
  t.peak_temperature_C = 249.6;
  return t;
}

VoltageFigures some_voltage() {
  VoltageFigures v;
  v.v_min_limit_V = 0.0;
  v.v_max_limit_V = 10.0;
  v.voltage_min_V = 0.0;
  v.voltage_max_V = 10.0;
  v.saturated_fraction = 0.1234;
  v.startup_s = 60.0;
  v.startup_at_max_s = 4.567;
  v.startup_at_min_s = 21.04;
  return v;
}

TEST(PaperCaptions, Fig4QuotesTheLoopRoundedAsItSays) {
  EXPECT_EQ(hysteresis_caption(some_loop()),
            "Paper: the arm's open-loop input–output behaviour is a hysteresis loop. This model, "
            "V a triangle 0.0 → 4.5 V, 4 cycles (light to dark, as the legend numbers them): θ "
            "passes 30° at T = 63 °C heating and 48 °C cooling; at 2.8 V the cooling branch is "
            "11.3° above the heating one (third cycle). The rate form of eq. (9) leaves the first "
            "cycle 3.0° up; the last cycle closes to within 0.03°.");
}

TEST(PaperCaptions, Figs5And6QuoteTheTrackingRun) {
  EXPECT_EQ(tracking_caption(some_tracking()),
            "Paper: the adaptive controller compensates the unknown hysteresis and tracks the "
            "sine θ_d = 30° + 15° sin(2π t / 60 s) satisfactorily. This model: RMS error 1.23°, "
            "peak 3.46° over t ≥ 120 s (reference implementation: about 1.0° and 3.3°). The "
            "start-up is violent: in the first 60 s the wire reaches 250 °C.");
  EXPECT_EQ(voltage_caption(some_voltage()),
            "Paper: the control voltage is restricted to 0–10 V to avoid overheating the wire, "
            "which adds a saturation nonlinearity. This model: V from 0.00 to 10.00 V, at a limit "
            "12.3 % of the run (red spans); in the first 60 s it is held at 10 V for 4.6 s and at "
            "0 V for 21.0 s.");
}

// Each number comes from the figure it names: change one and only its quote changes.
TEST(PaperCaptions, EachQuoteFollowsItsFigure) {
  HysteresisFigures h = some_loop();
  h.loop_width_deg = 7.0;
  h.cycles = 5;
  h.fall_temperature_C = 40.4;
  const std::string c4 = hysteresis_caption(h);
  EXPECT_NE(c4.find("the cooling branch is 7.0° above"), std::string::npos) << c4;
  EXPECT_NE(c4.find("5 cycles"), std::string::npos) << c4;
  EXPECT_NE(c4.find("heating and 40 °C cooling"), std::string::npos) << c4;
  EXPECT_NE(c4.find("T = 63 °C heating"), std::string::npos) << c4;
  TrackingFigures t = some_tracking();
  t.from_s = 60.0;
  t.rms_error_deg = 0.5;
  const std::string c5 = tracking_caption(t);
  EXPECT_NE(c5.find("RMS error 0.50°, peak 3.46° over t ≥ 60 s"), std::string::npos) << c5;
  VoltageFigures v = some_voltage();
  v.voltage_min_V = 1.5;
  v.saturated_fraction = 0.5;
  v.v_max_limit_V = 8.0;
  v.startup_at_min_s = 3.0;
  const std::string c6 = voltage_caption(v);
  EXPECT_NE(c6.find("V from 1.50 to 10.00 V, at a limit 50.0 %"), std::string::npos) << c6;
  EXPECT_NE(c6.find("restricted to 0–8 V"), std::string::npos) << c6;
  EXPECT_NE(c6.find("held at 8 V for 4.6 s and at 0 V for 3.0 s"), std::string::npos) << c6;
}

// The captions and titles write as the plots do: Greek letters and units, never their names
// spelt out ("theta", "alpha", "deg") nor ASCII stand-ins ("->", ">=").
TEST(PaperCaptions, CaptionsAndTitlesWriteGreekLettersAndUnits) {
  for (const PaperFigure& f : paper_figures(some_loop(), some_tracking(), some_voltage())) {
    for (const std::string& text : {f.request.title, f.request.caption}) {
      for (const char* ascii :
           {"theta", "alpha", "Gamma", "gamma", "deg", " pi ", "->", ">=", "0-10"}) {
        EXPECT_EQ(text.find(ascii), std::string::npos)
            << f.name << ": '" << ascii << "' in " << text;
      }
    }
  }
  const auto figures = paper_figures(some_loop(), some_tracking(), some_voltage());
  EXPECT_NE(figures[0].request.caption.find("θ passes 30°"), std::string::npos);
  EXPECT_NE(figures[1].request.title.find("α = 2, Γ = 0.2"), std::string::npos);
  EXPECT_NE(figures[1].request.caption.find("sin(2π t / 60 s)"), std::string::npos);
}

// summary.json: each figure its own numbers, none of another figure's repeated.
TEST(PaperCaptions, TheSummaryHoldsEachFiguresOwnNumbers) {
  const nlohmann::json s = paper_summary(some_loop(), some_tracking(), some_voltage());
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s["fig5-tracking"]["rms_error_deg"], 1.234);
  EXPECT_EQ(s["fig5-tracking"]["startup_peak_temperature_C"], 249.6);
  EXPECT_EQ(s["fig6-voltage"]["startup_at_max_s"], 4.567);
  EXPECT_EQ(s["fig6-voltage"]["startup_at_min_s"], 21.04);
  EXPECT_EQ(s["fig6-voltage"]["saturated_fraction"], 0.1234);
  EXPECT_EQ(s["fig4-hysteresis"]["loop_width_deg"], 11.26);
  EXPECT_NE(s["fig5-tracking"], s["fig6-voltage"]);
  // A key in two figures is one both are about (the start-up's length), with the same value.
  for (const auto& [key, value] : s["fig6-voltage"].items()) {
    if (s["fig5-tracking"].contains(key)) {
      EXPECT_EQ(key, "startup_s");
      EXPECT_EQ(s["fig5-tracking"][key], value);
    }
  }
  EXPECT_FALSE(s["fig5-tracking"].contains("voltage_min_V"));
  EXPECT_FALSE(s["fig6-voltage"].contains("rms_error_deg"));
}

TEST(PaperCaptions, TheFiguresAreFigs4To6EachFromItsRun) {
  const auto figures = paper_figures(some_loop(), some_tracking(), some_voltage());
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
            "Fig. 5: joint angle tracking (preset paper-tracking, K = 10, α = 2, Γ = 0.2)");
  EXPECT_EQ(figures[2].request.title, "Fig. 6: control input (preset paper-tracking)");
  EXPECT_EQ(figures[0].request.caption, hysteresis_caption(some_loop()));
  EXPECT_EQ(figures[1].request.caption, tracking_caption(some_tracking()));
  EXPECT_EQ(figures[2].request.caption, voltage_caption(some_voltage()));
}

}  // namespace
}  // namespace smarm
