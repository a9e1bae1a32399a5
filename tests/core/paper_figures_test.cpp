// The numbers `smarm paper` measures of its runs (core/study/paper.hpp) against the samples
// counted by hand: what a caption quotes is what the plot shows. Fig. 6's start-up was once
// quoted as "V sits at its limit for 0.81 s" while the plot showed about 18 s at 10 V and
// 27 s at 0 V in the first minute: the 0.81 s was only the first span, from t = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/paper.hpp"
#include "core/study/paper_captions.hpp"

namespace smarm {
namespace {

class PaperTracking : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(load_preset("paper-tracking"));
    samples_ = new std::vector<Sample>(Simulator(*scenario_).run_to_end());
  }
  static void TearDownTestSuite() {
    delete samples_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static std::vector<Sample>* samples_;
};
Scenario* PaperTracking::scenario_ = nullptr;
std::vector<Sample>* PaperTracking::samples_ = nullptr;

// The number after `prefix` in `text`.
double number_after(const std::string& text, const std::string& prefix) {
  const auto at = text.find(prefix);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + prefix.size()));
}

TEST_F(PaperTracking, Fig6QuotesTheTimeAtEachLimitThePlotShows) {
  const Scenario& s = *scenario_;
  const double dt = 1.0 / s.output_rate_hz;
  // By hand: the output steps of the first minute that begin with V at a limit.
  double at_max = 0.0;
  double at_min = 0.0;
  for (const Sample& x : *samples_) {
    if (x.t_s >= 60.0 - 1e-9) break;
    if (x.voltage_V == s.actuator.v_max_V) at_max += dt;
    if (x.voltage_V == s.actuator.v_min_V) at_min += dt;
  }
  // What the issue read off the plot, so that the count is of the right thing.
  EXPECT_GT(at_max, 17.0);
  EXPECT_LT(at_max, 20.0);
  EXPECT_GT(at_min, 25.0);
  EXPECT_LT(at_min, 29.0);
  const VoltageFigures v = measure_voltage(*samples_, s);
  // Each span's ends fall between samples: a step each at most, three spans.
  EXPECT_NEAR(v.startup_at_max_s, at_max, 3 * dt);
  EXPECT_NEAR(v.startup_at_min_s, at_min, 3 * dt);
  const std::string caption = voltage_caption(v);
  EXPECT_NEAR(number_after(caption, "held at 10 V for "), at_max, 0.05 + 3 * dt) << caption;
  EXPECT_NEAR(number_after(caption, "and at 0 V for "), at_min, 0.05 + 3 * dt) << caption;
  // The share at a limit: over the whole run.
  double saturated = 0.0;
  for (const Sample& x : *samples_) {
    if (x.command_V > s.actuator.v_max_V || x.command_V < s.actuator.v_min_V) saturated += dt;
  }
  EXPECT_NEAR(100.0 * v.saturated_fraction, 100.0 * saturated / s.duration_s, 0.1);
  EXPECT_NEAR(number_after(caption, "at a limit "), 100.0 * saturated / s.duration_s, 0.15)
      << caption;
}

TEST_F(PaperTracking, Fig5QuotesTheAngleAndTheStartUpsTemperatureOnly) {
  const TrackingFigures t = measure_tracking(*samples_, *scenario_);
  double peak = 0.0;
  for (const Sample& x : *samples_) {
    if (x.t_s < 60.0) peak = std::max(peak, x.temperature_C);
  }
  EXPECT_EQ(t.peak_temperature_C, peak);
  const std::string caption = tracking_caption(t);
  EXPECT_NEAR(number_after(caption, "the wire reaches "), peak, 0.5) << caption;
  // Fig. 5 draws θ: the voltage's numbers are Fig. 6's.
  EXPECT_EQ(caption.find(" V "), std::string::npos) << caption;
  EXPECT_EQ(caption.find("limit"), std::string::npos) << caption;
}

}  // namespace
}  // namespace smarm
