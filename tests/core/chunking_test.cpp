// Simulator::advance_to() is invariant to how a run is cut into calls: the samples, and the
// state a live change is applied to, are the same bits whether a time is reached in one call
// or in many (what lets a saved session continue exactly, docs/sessions.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "tests/core/same_bits.hpp"

namespace smarm {
namespace {

// A run with a gain change and a new reference, applied at `t_gain` and `t_ref`, reached in
// calls that end at `cuts` (and at the changes' times).
std::vector<Sample> run_with_changes(const std::vector<double>& cuts, double t_gain, double t_ref,
                                     double t_end) {
  Scenario s = load_preset("paper-tracking");
  Simulator sim(s);
  std::vector<Sample> out;
  bool gain_done = false;
  bool ref_done = false;
  auto reach = [&](double t) {
    if (!gain_done && t >= t_gain) {
      sim.advance_to(t_gain, out);
      ControllerSettings c = sim.scenario().controller;
      c.set("K", 4.0);
      sim.set_controller(c);
      gain_done = true;
    }
    if (!ref_done && t >= t_ref) {
      sim.advance_to(t_ref, out);
      SignalSpec r = *sim.scenario().reference;
      r.type = SignalType::step;
      r.offset = 20.0;
      r.amplitude = 25.0;
      r.start_s = t_ref + 0.5;
      sim.set_reference(r);
      ref_done = true;
    }
    sim.advance_to(t, out);
  };
  for (double t : cuts) reach(t);
  reach(t_end);
  return out;
}

TEST(Chunking, ACallCutAnywhereGivesTheSameBitsAsOneCall) {
  // Step the wire hard (a step reference: saturation, events, restarts), and cut the run at
  // times off the output grid, some just after an event's restart.
  Scenario s = load_preset("step");
  s.duration_s = 8.0;
  std::vector<Sample> whole;
  Simulator(s).advance_to(s.duration_s, whole);
  std::vector<Sample> cut;
  Simulator sim(s);
  // Accumulated, so some land a rounding error before or after a grid time; and a few on
  // purpose one rounding unit short of one.
  std::vector<double> cuts;
  for (double t = 0.0013; t < s.duration_s; t += 0.0173) cuts.push_back(t);
  for (int k : {150, 333, 500, 701}) cuts.push_back(std::nextafter(k / s.output_rate_hz, 0.0));
  std::sort(cuts.begin(), cuts.end());
  for (double t : cuts) sim.advance_to(t, cut);
  sim.advance_to(s.duration_s, cut);
  test::expect_same_bits(whole, cut);
}

TEST(Chunking, LiveChangesAtTheSameTimesGiveTheSameBitsHoweverTheRunIsCut) {
  // The window's worker cuts a run at wall-clock times; a replay reaches each change in one
  // call. The changes land between grid times (12.345 s, 20.004 s).
  const double t_gain = 12.345;
  const double t_ref = 20.004;
  const auto once = run_with_changes({}, t_gain, t_ref, 30.0);
  std::vector<double> cuts;
  for (double t = 0.0071; t < 30.0; t += 0.0317 + 0.001 * (static_cast<int>(t * 7) % 5))
    cuts.push_back(t);
  const auto cut = run_with_changes(cuts, t_gain, t_ref, 30.0);
  test::expect_same_bits(once, cut);
}

}  // namespace
}  // namespace smarm
