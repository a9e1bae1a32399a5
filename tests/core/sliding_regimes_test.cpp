// The hybrid model's sliding regimes (docs/model.md §3.3, §6): where a mode's own change
// flips the condition that chose it, the model says what happens instead of letting the
// modes chatter: a phase-starting jump whose landing is past the other branch's take-over
// point is held back, a wire exactly at rest at zero stress is taut when the arm settles
// into it, and a graze of a take-over point at the rounding level is not a root. Issue 30,
// case 6, and a seeded search over random plausible scenarios.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/model/phase.hpp"
#include "core/model/plant.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
// 200 draws take about 3 s. On the code before the hold-back, 9 of them end with 'modes
// chatter' and 9 more have 210 to 26 000 events a second (the search takes 150 s there).
constexpr std::uint64_t kSearchDraws = 200;
// Events are the model's mode changes: the voltage's turns, take-overs, releases, contacts.
// The presets have at most 6 a second (compare-tracking's sliding mode), the worst of 1000
// draws 63 (a sine tracked with K 36); a chatter has thousands. 200 leaves a factor of three
// above the worst legitimate run and is far below any chatter.
constexpr double kMaxEventsPerSecond = 200.0;

// The steady temperature of eq. (1) at voltage V: V²/R_wire = (h0 + h2 T²) A_w (T − T_amb),
// by bisection on the formula (docs/model.md §3.1).
double steady_temperature_C(const PlantParameters& p, double V) {
  const double R = p.wire_resistance_ohm_per_m * p.wire_length_m;
  auto net = [&](double T) {
    return V * V / R -
           (p.h0_W_per_m2K + p.h2_W_per_m2K3 * T * T) * p.wire_surface_m2 * (T - p.T_amb_C);
  };
  double lo = p.T_amb_C, hi = p.T_amb_C + 2000.0;
  for (int i = 0; i < 200; ++i) (net(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return hi;
}

// Issue 30, case 6: `smarm run --preset step --duration 12 --set plant.A_s_C=76 --set
// plant.A_f_C=84 --set plant.C_A_Pa_per_K=16.5e6 --set reference.type=constant --set
// reference.offset_deg=52 --set reference.amplitude_deg=0 --set controller.alpha=0.19`.
Scenario issue_scenario() {
  Scenario s = load_preset("step");
  s.duration_s = 12.0;
  s.plant.A_s_C = 76.0;
  s.plant.A_f_C = 84.0;
  s.plant.C_A_Pa_per_K = 16.5e6;
  s.reference = SignalSpec{};
  s.reference->type = SignalType::constant;
  s.reference->offset = 52.0;
  s.reference->amplitude = 0.0;
  s.controller.set("alpha", 0.19);
  return s;
}

TEST(SlidingRegimes, TheIssuesStepWithCAAboveCMRunsToItsEnd) {
  const Scenario s = issue_scenario();
  Simulator sim(s);
  std::vector<Sample> samples;
  ASSERT_NO_THROW(samples = sim.run_to_end()) << "it ended at 6.45 s with 'modes chatter'";
  ASSERT_EQ(samples.back().t_s, 12.0);
  // A heating wire under a controller asking for more: some ten events a second (the
  // voltage's turns, the take-overs), not hundreds at one instant.
  EXPECT_LT(sim.stats().events, 40 * 12);
  // The wire heats through its range into austenite and never past what the largest voltage
  // it saw could hold it at (the steady temperature of eq. 1 at that voltage).
  double v_max = 0.0;
  for (const Sample& x : samples) v_max = std::max(v_max, x.voltage_V);
  const double T_cap = steady_temperature_C(s.plant, v_max);
  for (const Sample& x : samples) {
    ASSERT_GE(x.temperature_C, s.plant.T_amb_C - 1e-9) << "at t = " << x.t_s;
    ASSERT_LE(x.temperature_C, T_cap) << "at t = " << x.t_s;
  }
  // θ rises towards the 52° asked for and no further. By 12 s the wire is all austenite, and
  // the arm creeps up (0.15° in the last second) to where the recovered strain leaves it at
  // this load, 43.5°: the target is out of this wire's reach (the same with C_A = C_M).
  const Sample& end = samples.back();
  EXPECT_EQ(end.martensite, 0.0);
  EXPECT_GT(end.theta_deg, 40.0);
  EXPECT_LT(end.theta_deg, 52.0);
  for (std::size_t i = 1; i < samples.size(); ++i)
    ASSERT_GE(samples[i].theta_deg, samples[i - 1].theta_deg - 1e-9) << "at t = " << samples[i].t_s;
}

// C_A > C_M: above σ = (A_s − M_s)/(1/C_M − 1/C_A) (320 MPa here) the stress-shifted ranges
// overlap. At σ = 500 MPa heating starts at A_s + σ/C_A = 113 °C and cooling at
// M_s + σ/C_M = 122 °C. ε_L is made tiny so that a jump moves σ by some 100 Pa only (10⁻⁵ K
// of shift): a landing is then at the same (T, σ), and the expectations are the formulas.
PlantParameters overlapping_ranges() {
  PlantParameters p;
  p.C_A_Pa_per_K = 20e6;
  p.C_M_Pa_per_K = 10e6;
  p.eps_L = 1e-9;
  return p;
}
constexpr double kOverlapStress_Pa = 500e6;
constexpr double kHeatingVoltage_V = 6.0;  // 4.9 W in, about 1 W convected at 120 °C

PlantState wire_at(double T_C) {
  PlantState x;
  x.T_C = T_C;
  x.sigma_Pa = kOverlapStress_Pa;
  x.theta_rad = 0.5;  // free of the stops
  return x;
}

// Eq. (7) with ξ_M = 1 at (T, σ).
double heating_branch(const PlantParameters& p, double T_C, double sigma_Pa) {
  const double x = std::clamp(T_C - sigma_Pa / p.C_A_Pa_per_K, p.A_s_C, p.A_f_C);
  return 0.5 * (std::cos(std::numbers::pi * (x - p.A_s_C) / (p.A_f_C - p.A_s_C)) + 1.0);
}

TEST(SlidingRegimes, AJumpIntoTheOtherBranchsRangeWaitsUntilItsLandingLeavesIt) {
  const PlantParameters p = overlapping_ranges();
  const double heats_from = p.A_s_C + kOverlapStress_Pa / p.C_A_Pa_per_K;   // 113 °C
  const double cools_below = p.M_s_C + kOverlapStress_Pa / p.C_M_Pa_per_K;  // 122 °C
  ASSERT_LT(heats_from, cools_below);
  // Martensite heated past A_s + σ/C_A: its jump would land below M_s + σ/C_M, where the next
  // turn of the wire would jump it back (the ping-pong of issue 30, case 6). ξ holds.
  for (double T = heats_from + 0.25; T < cools_below - 0.01; T += 0.25) {
    Plant plant(p);
    PlantState x = wire_at(T);
    plant.settle_modes(x, kHeatingVoltage_V);
    EXPECT_EQ(plant.martensite_fraction(x), 1.0) << "held back at T = " << T;
    EXPECT_EQ(x.sigma_Pa, kOverlapStress_Pa) << "nothing moved at T = " << T;
  }
  // Past M_s + σ/C_M the landing is out of the cooling range: the jump is made, onto eq. (7).
  for (const double T : {cools_below + 0.01, cools_below + 1.0, cools_below + 3.0}) {
    Plant plant(p);
    PlantState x = wire_at(T);
    plant.settle_modes(x, kHeatingVoltage_V);
    EXPECT_NEAR(plant.martensite_fraction(x), heating_branch(p, T, kOverlapStress_Pa), 1e-5)
        << "at T = " << T;
  }
}

TEST(SlidingRegimes, AHeldBackJumpsSwitchingFunctionIsItsLandingsMargin) {
  const PlantParameters p = overlapping_ranges();
  const double cools_below = p.M_s_C + kOverlapStress_Pa / p.C_M_Pa_per_K;
  Plant plant(p);
  PlantState x = wire_at(118.0);
  plant.settle_modes(x, kHeatingVoltage_V);
  ASSERT_TRUE(plant.modes().held_back_heating);
  ASSERT_FALSE(plant.modes().held_back_cooling);
  std::vector<double> g(Plant::kNumSwitches);
  auto landing_margin = [&](const PlantState& at) {
    plant.switching_functions(at, kHeatingVoltage_V, g);
    return g[static_cast<std::size_t>(Switch::heating_landing)];
  };
  // M_s − x_M of the landing, K: how far it is inside the cooling range.
  for (const double T : {114.0, 118.0, 121.0, 123.0})
    EXPECT_NEAR(landing_margin(wire_at(T)), cools_below - T, 1e-4) << "at T = " << T;
  // The root located where the margin falls through zero: the jump is made there.
  PlantState at_root = wire_at(cools_below);
  std::vector<int> crossed(Plant::kNumSwitches, 0);
  crossed[static_cast<std::size_t>(Switch::heating_landing)] = -1;
  plant.on_events(crossed, at_root, kHeatingVoltage_V);
  EXPECT_FALSE(plant.modes().held_back_heating);
  EXPECT_NEAR(plant.martensite_fraction(at_root), heating_branch(p, cools_below, kOverlapStress_Pa),
              1e-5);
  EXPECT_LT(plant.martensite_fraction(at_root), 0.1);  // x_A = 97 °C, near A_f
}

// An arm resting on a lower stop above 0°, the wire unpowered at ambient: σ = 0 and ω = 0
// exactly, so the taut stress rate is exactly 0 and does not say whether the wire is slack.
// The spring and gravity push the arm into the stop, which stretches the wire from the first
// instant (ε̈ = −r ω̇ / l0 > 0): it is taut and carries its share of the load.
TEST(SlidingRegimes, AWireAtRestAtZeroStressIsTautWhenTheArmSettlesIntoTheStop) {
  PlantParameters p;
  p.theta_min_rad = 10.0 / kDeg;
  Plant plant(p);
  PlantState x = plant.initial_state();
  ASSERT_EQ(x.theta_rad, p.theta_min_rad);
  ASSERT_EQ(x.sigma_Pa, 0.0);
  plant.settle_modes(x, 0.0);
  EXPECT_FALSE(plant.modes().slack);

  Scenario s = load_preset("paper-hysteresis");
  s.duration_s = 20.0;
  s.plant = p;
  s.controller.voltage = SignalSpec{};  // constant 0 V
  Simulator sim(s);
  const std::vector<Sample> samples = sim.run_to_end();
  // At rest nothing changes mode (before: the wire flipped slack/taut on the rounding of ω,
  // 3 034 events in these 20 s).
  EXPECT_LE(sim.stats().events, 2);
  // The arm sinks into the stop by δ where the stop and the stretched wire hold the spring and
  // gravity: (k_stop + E_M A r²/l0) δ = k_s θ + m g L/2 sin θ at θ = θ_min − δ; σ = E_M r δ / l0.
  const double k_wire =
      p.E_M_Pa * p.wire_area_m2 * p.coupler_radius_m * p.coupler_radius_m / p.wire_length_m;
  double delta = 0.0;
  for (int i = 0; i < 20; ++i) {
    const double th = p.theta_min_rad - delta;
    delta = (p.k_s_Nm_per_rad * th +
             p.link_mass_kg * p.gravity_m_per_s2 * 0.5 * p.link_length_m * std::sin(th)) /
            (p.stop_stiffness_Nm_per_rad + k_wire);
  }
  const double sigma_MPa = p.E_M_Pa * p.coupler_radius_m * delta / p.wire_length_m * 1e-6;
  const Sample& end = samples.back();
  EXPECT_NEAR(end.theta_deg, (p.theta_min_rad - delta) * kDeg, 1e-6);
  EXPECT_NEAR(end.stress_MPa, sigma_MPa, 1e-3 * sigma_MPa) << "the wire shares the load";
  EXPECT_EQ(end.martensite, 1.0);
}

// A release leaves ξ exactly at the take-over point of the branch that moved it; where x then
// moves slower than its own rounding, x − x* is exactly 0. CVODE takes an exact zero for a
// root, so the plant says which side it is on: the side the modes were decided for, when x
// moves back to it; a zero x moves through is left a root.
TEST(SlidingRegimes, AGrazeOfATakeOverPointAtTheRoundingLevelIsNotARoot) {
  PlantParameters p;
  Plant plant(p);
  // A wire at σ = 0 (so x_A = T) heated to 93 °C: ξ jumps onto eq. (7), then holds there.
  PlantState x = plant.initial_state();
  x.T_C = 93.0;
  plant.settle_modes(x, kHeatingVoltage_V);
  ASSERT_EQ(x.sigma_Pa, 0.0);
  ASSERT_NEAR(plant.martensite_fraction(x), 0.5, 1e-12);
  plant.settle_modes(x, 0.0);  // unpowered: cooling, ξ holds, the heating branch not pending
  ASSERT_FALSE(plant.modes().phase.following);
  ASSERT_FALSE(plant.modes().pending_heating);
  // Exactly at the heating take-over point.
  x.T_C = take_over_C(p, plant.modes().phase, Direction::heating);
  std::vector<double> g(Plant::kNumSwitches);
  const auto take_over = static_cast<std::size_t>(Switch::heating_take_over);
  plant.switching_functions(x, 0.0, g);
  ASSERT_EQ(g[take_over], 0.0);
  // Cooling, x_A moves back below it: the side the modes were decided for, not a root.
  plant.side_exact_zeros(x, 0.0, g);
  EXPECT_LT(g[take_over], 0.0);
  // Heated, x_A moves up through it: a root, where the heating branch takes over.
  plant.switching_functions(x, kHeatingVoltage_V, g);
  plant.side_exact_zeros(x, kHeatingVoltage_V, g);
  EXPECT_EQ(g[take_over], 0.0);
  // Off the point by a rounding unit the function is what it is.
  x.T_C = std::nextafter(x.T_C, 0.0);
  plant.switching_functions(x, 0.0, g);
  const double below = g[take_over];
  plant.side_exact_zeros(x, 0.0, g);
  EXPECT_EQ(g[take_over], below);
  EXPECT_LT(below, 0.0);
}

// Draws of the plausible ranges: transformation temperatures anywhere a NiTi wire has them,
// in their order, and the stress coefficients C_A and C_M drawn apart (5–20 MPa/K each), where
// the hold-back of §3.3 acts; references, gains and voltage limits around the presets'.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution(lo, hi)(rng_); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int pick(int n) { return std::uniform_int_distribution(0, n - 1)(rng_); }

 private:
  std::mt19937_64 rng_;
};

Scenario random_scenario(std::uint64_t seed) {
  Draw d(seed);
  Scenario s = load_preset("step");
  s.name = "sliding-regimes-seed-" + std::to_string(seed);
  s.duration_s = d.uniform(10.0, 30.0);
  PlantParameters& p = s.plant;
  p.A_s_C = d.uniform(60.0, 95.0);
  p.A_f_C = p.A_s_C + d.uniform(4.0, 15.0);
  p.M_s_C = p.A_s_C - d.uniform(4.0, 25.0);
  p.M_f_C = p.M_s_C - d.uniform(4.0, 15.0);
  p.C_A_Pa_per_K = d.log_uniform(5e6, 20e6);
  p.C_M_Pa_per_K = d.log_uniform(5e6, 20e6);
  p.T_amb_C = d.uniform(15.0, 35.0);
  p.latent_heat = d.pick(3) == 0;
  if (d.pick(5) == 0) p.branch_rule = BranchRule::shifted_temperature;
  if (d.pick(5) == 0) p.theta_min_rad = d.uniform(0.0, 15.0) / kDeg;  // resting on a stop
  SignalSpec& r = *s.reference;
  constexpr SignalType kTypes[] = {SignalType::constant, SignalType::step, SignalType::sine,
                                   SignalType::square};
  r.type = kTypes[d.pick(4)];
  r.offset = d.uniform(5.0, 60.0);
  r.amplitude = d.uniform(0.0, 15.0);
  r.period_s = d.log_uniform(2.0, 60.0);
  r.start_s = d.uniform(0.0, 3.0);
  if (d.pick(3) == 0) {
    s.controller = default_controller_settings("pid");
    s.controller.set("Kp", 20.0 * d.log_uniform(0.5, 2.0));
    s.controller.set("Ki", 4.0 * d.log_uniform(0.25, 4.0));
    s.controller.set("Kd", 12.0 * d.log_uniform(0.25, 2.0));
  } else {
    s.controller.set("K", d.log_uniform(2.0, 40.0));
    s.controller.set("alpha", d.log_uniform(0.1, 5.0));
    s.controller.set("Gamma", d.log_uniform(0.05, 5.0));
  }
  s.actuator.v_max_V = d.uniform(5.0, 12.0);
  return s;
}

TEST(SlidingRegimes, RandomPlausibleScenariosNeverChatter) {
  for (std::uint64_t seed = 1; seed <= kSearchDraws; ++seed) {
    const Scenario s = random_scenario(seed);
    ASSERT_NO_THROW(validate(s, s.name)) << s.name;
    Simulator sim(s);
    try {
      sim.run_to_end();
    } catch (const SolverError& e) {
      ADD_FAILURE() << s.name << ": failed at t = " << e.t_s() << " s: " << e.what();
      continue;
    }
    EXPECT_LE(static_cast<double>(sim.stats().events) / s.duration_s, kMaxEventsPerSecond)
        << s.name;
  }
}

}  // namespace
}  // namespace smarm
