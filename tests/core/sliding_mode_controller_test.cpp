// The sliding-mode controller (docs/model.md §4.3): its law against the logged signals, and
// a bumpless switch into it whose transfer offset fades as e^(−t/T_b).
#include "core/control/sliding_mode_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

ControllerSettings tuned_sliding_mode() {
  for (const ControllerSettings& c : load_preset("compare-step").compare) {
    if (c.type == "sliding_mode") return c;
  }
  ADD_FAILURE() << "compare-step has no sliding_mode entry";
  return default_controller_settings("sliding_mode");
}

TEST(SlidingModeController, TheCommandIsTheLawAndFromRestHasNoOffset) {
  Scenario s = load_preset("compare-step");
  s.compare.clear();
  s.controller = tuned_sliding_mode();
  const double lambda = s.controller["lambda"], k = s.controller["k_V"], phi = s.controller["phi"],
               u_eq = s.controller["u_eq_V"];
  Simulator sim(s);
  std::vector<Sample> out;
  sim.advance_to(20.0, out);
  int inside = 0;
  int outside = 0;
  for (const Sample& x : out) {
    EXPECT_EQ(x.controller_state[0], 0.0) << "t = " << x.t_s;
    if (x.t_s < 1.1) continue;  // the reference jumps at 1 s; after it θ̇_d = 0
    const double surface = (-x.omega_deg_s + lambda * x.error_deg) * kRad;  // s = ė + λe
    const double expected = u_eq + k * std::clamp(surface / phi, -1.0, 1.0);
    ASSERT_NEAR(x.command_V, expected, 1e-6) << "t = " << x.t_s;
    (std::abs(surface) < phi ? inside : outside) += 1;
  }
  // The run visits both the boundary layer and the switching region.
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 10);
}

TEST(SlidingModeController, SwitchingToItMidRunIsBumplessAndTheOffsetFades) {
  Simulator sim(load_preset("paper-tracking"));
  std::vector<Sample> out;
  sim.advance_to(130.0, out);
  const double V_before = sim.current_sample().voltage_V;
  ASSERT_GT(V_before, 0.1);
  ASSERT_LT(V_before, 9.9);
  ControllerSettings c = default_controller_settings("sliding_mode");
  c.set("transfer_s", 1.5);
  sim.set_controller(c);
  const Sample at = sim.current_sample();
  EXPECT_NEAR(at.voltage_V, V_before, 1e-9);
  const double b0 = at.controller_state[0];
  ASSERT_GT(std::abs(b0), 0.05) << "the plain law would have jumped by nothing: a weak test";
  out.clear();
  sim.advance_to(133.0, out);
  EXPECT_NEAR(out.front().voltage_V, V_before, 0.05);
  // db/dt = −b/T_b: after 3 s, b0 e^(−2).
  EXPECT_NEAR(sim.current_sample().controller_state[0], b0 * std::exp(-3.0 / 1.5),
              1e-6 * std::abs(b0));
}

}  // namespace
}  // namespace smarm
