// Randomized properties over valid plants, references, voltage programs and gains: whatever
// the draw, a run never fails the solver, never produces NaN or infinity, keeps ξ in [0, 1],
// σ ≥ 0 and θ within its stops, keeps the phase invariants (docs/model.md §3.2), and ends
// in bounded wall-clock time. Over random sweeps split in random shards: merge accepts
// exactly the whole shard sets of one sweep, and gives the unsharded sweep's CSV. The seeds
// are fixed: a failure names its draw and repeats.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>
#include <thread>

#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/ode_system.hpp"
#include "core/study/sweep_shard.hpp"
#include "tests/core/phase_invariants.hpp"

namespace smarm {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
// Far beyond any run here (tens of ms): a hang or a runaway, not a slow machine.
constexpr auto kWallClockBound = std::chrono::seconds(60);

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution(lo, hi)(rng_); }
  // A factor around 1, log-uniform within ±`spread` (0.3 → ×0.7 … ×1.3).
  double factor(double spread) {
    return std::exp(uniform(std::log1p(-spread), std::log1p(spread)));
  }
  int pick(int n) { return std::uniform_int_distribution(0, n - 1)(rng_); }
  bool coin() { return pick(2) == 1; }

 private:
  std::mt19937_64 rng_;
};

PlantParameters random_plant(Draw& d) {
  PlantParameters p;
  for (double* v :
       {&p.E_M_Pa, &p.E_A_Pa, &p.eps_L, &p.c_p_J_per_kgK, &p.latent_heat_J_per_m3, &p.wire_area_m2,
        &p.wire_surface_m2, &p.wire_mass_per_length_kg_per_m, &p.wire_resistance_ohm_per_m,
        &p.wire_length_m, &p.h0_W_per_m2K, &p.h2_W_per_m2K3, &p.coupler_radius_m, &p.k_s_Nm_per_rad,
        &p.b_s_Nms_per_rad, &p.c_Nms_per_rad, &p.link_mass_kg, &p.link_length_m}) {
    *v *= d.factor(0.3);
  }
  // The stress coefficients move together, as in the paper (C_A = C_M). Drawn apart, with
  // C_A > C_M the ranges overlap at high stress and a jump can be held back (docs/model.md
  // §3.2, §3.3): sliding_regimes_test.cpp searches those draws.
  p.C_A_Pa_per_K *= d.factor(0.3);
  p.C_M_Pa_per_K = p.C_A_Pa_per_K * d.factor(0.02);
  // Transformation temperatures moved together and apart, in their order.
  const double shift = d.uniform(-10.0, 10.0);
  p.M_f_C += shift;
  p.M_s_C = p.M_f_C + 10.0 * d.factor(0.5);
  p.A_s_C = p.M_s_C + 16.0 * d.factor(0.5);
  p.A_f_C = p.A_s_C + 10.0 * d.factor(0.5);
  p.T_amb_C = d.uniform(10.0, 40.0);
  p.latent_heat = d.coin();
  if (d.pick(4) == 0) p.theta_min_rad = d.uniform(-10.0, 15.0) / kDeg;  // sometimes off zero
  p.theta_max_rad = d.uniform(50.0, 85.0) / kDeg;
  return p;
}

SignalSpec random_signal(Draw& d, double lo, double hi) {
  SignalSpec s;
  s.type = kSignalTypes[d.pick(std::size(kSignalTypes))];
  s.offset = d.uniform(lo, hi);
  s.amplitude = d.uniform(0.0, 0.5 * (hi - lo));
  s.period_s = std::exp(d.uniform(std::log(0.05), std::log(120.0)));
  s.start_s = d.uniform(0.0, 10.0);
  s.rise_time_s = std::exp(d.uniform(std::log(0.01), std::log(30.0)));
  s.start_frequency_Hz = d.uniform(0.0, 0.5);
  s.end_frequency_Hz = d.uniform(0.0, 2.0);
  s.sweep_time_s = d.uniform(1.0, 60.0);
  if (s.type == SignalType::table) {
    double t = 0.0;
    for (int i = 0, n = 1 + d.pick(8); i < n; ++i) {
      s.points.emplace_back(t, d.uniform(lo, hi));
      t += std::exp(d.uniform(std::log(0.01), std::log(20.0)));
    }
  }
  return s;
}

// Runs the scenario with a watchdog that raises the stop flag after the bound.
std::vector<Sample> run_bounded(const Scenario& s, const std::string& what) {
  std::atomic<bool> stop{false};
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::thread watchdog([&] {
    std::unique_lock lock(m);
    if (!cv.wait_for(lock, kWallClockBound, [&] { return done; })) stop.store(true);
  });
  std::vector<Sample> samples;
  try {
    Simulator sim(s);
    sim.set_stop_flag(&stop);
    samples = sim.run_to_end();
    EXPECT_EQ(sim.stats().warnings, 0) << what << ": CVODE warned";
  } catch (const Interrupted& e) {
    ADD_FAILURE() << what << ": still running after the wall-clock bound, at t = " << e.t_s();
  } catch (const SolverError& e) {
    ADD_FAILURE() << what << ": solver failed at t = " << e.t_s() << " s: " << e.what();
  }
  {
    std::lock_guard lock(m);
    done = true;
  }
  cv.notify_one();
  watchdog.join();
  return samples;
}

void check_properties(const Scenario& s, const std::vector<Sample>& samples,
                      const std::string& what) {
  ASSERT_FALSE(samples.empty()) << what;
  for (const Sample& x : samples) {
    for (double v : {x.t_s, x.theta_deg, x.voltage_V, x.temperature_C, x.martensite, x.stress_MPa,
                     x.omega_deg_s, x.energy_J, x.saturated_time_s, x.command_V}) {
      ASSERT_TRUE(std::isfinite(v)) << what << ": not finite at t = " << x.t_s;
    }
    ASSERT_GE(x.martensite, -1e-9) << what << " at t = " << x.t_s;
    ASSERT_LE(x.martensite, 1.0 + 1e-9) << what << " at t = " << x.t_s;
    ASSERT_GE(x.stress_MPa, -1e-6) << what << ": the wire pushed at t = " << x.t_s;
    // The stops are stiff, not rigid: the arm may press into one by a little.
    ASSERT_GE(x.theta_deg, s.plant.theta_min_rad * kDeg - 2.0) << what << " at t = " << x.t_s;
    ASSERT_LE(x.theta_deg, s.plant.theta_max_rad * kDeg + 2.0) << what << " at t = " << x.t_s;
    ASSERT_GE(x.voltage_V, s.actuator.v_min_V) << what;
    ASSERT_LE(x.voltage_V, s.actuator.v_max_V) << what;
    ASSERT_GE(x.temperature_C, s.plant.T_amb_C - 1e-6) << what << ": colder than the air";
  }
  testing::expect_phase_invariants(s.plant, samples, what);
}

int parts_so_far() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
}

// On a failure, the draw as a scenario file, to rerun with `smarm run FILE`.
void save_on_failure(const Scenario& s, int failures_before) {
  if (::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count() ==
      failures_before)
    return;
  const auto path = std::filesystem::temp_directory_path() / (s.name + ".json");
  std::ofstream(path) << scenario_to_json(s).dump(2) << '\n';
  std::cerr << "the failing draw: " << path.string() << '\n';
}

TEST(Properties, ClosedLoopOnRandomPlantsAndReferences) {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Draw d(seed);
    Scenario s = load_preset("paper-tracking");
    s.name = "closed-loop-seed-" + std::to_string(seed);
    s.duration_s = d.uniform(20.0, 60.0);
    s.plant = random_plant(d);
    s.reference = random_signal(d, 0.0, 60.0);
    ControllerSettings& g = s.controller;
    g.set("K", 10.0 * d.factor(0.8));
    g.set("alpha", 2.0 * d.factor(0.8));
    g.set("Gamma", 0.2 * d.factor(0.9));
    g.set("anti_windup", d.coin() ? 1.0 : 0.0);
    s.actuator.v_max_V = d.uniform(3.0, 12.0);
    const int failures_before = parts_so_far();
    const auto samples = run_bounded(s, s.name);
    check_properties(s, samples, s.name);
    save_on_failure(s, failures_before);
  }
}

TEST(Properties, OpenLoopOnRandomPlantsAndVoltagePrograms) {
  for (std::uint64_t seed = 101; seed <= 130; ++seed) {
    Draw d(seed);
    Scenario s = load_preset("paper-hysteresis");
    s.name = "open-loop-seed-" + std::to_string(seed);
    s.duration_s = d.uniform(20.0, 80.0);
    s.plant = random_plant(d);
    s.controller.voltage = random_signal(d, 0.0, 6.0);
    const int failures_before = parts_so_far();
    const auto samples = run_bounded(s, s.name);
    check_properties(s, samples, s.name);
    save_on_failure(s, failures_before);
  }
}

// A random small sweep: up to two grid axes and two sampled keys over short step runs.
struct RandomSweep {
  nlohmann::json doc;
  SweepPlan plan;
  double metrics_from_s = 0.0;
  std::string csv(const ShardHead* shard = nullptr) const;
};

RandomSweep random_sweep(Draw& d) {
  RandomSweep s;
  s.doc = scenario_to_json(load_preset("step"));
  s.doc["duration_s"] = d.uniform(0.1, 0.3);
  const char* grid_keys[] = {"controller.K", "controller.alpha", "controller.Gamma"};
  const double centre[] = {10.0, 2.0, 0.2};
  const int first = d.pick(3);
  for (int i = 0, n = d.pick(3); i < n; ++i) {
    const int k = (first + i) % 3;
    const int points = 1 + d.pick(3);
    const double lo = centre[k] * d.factor(0.5);
    const double hi = points == 1 ? lo : lo * d.factor(0.5) * 1.5;
    s.plan.grid.push_back(parse_grid(std::string(grid_keys[k]) + "=" + std::to_string(lo) + ":" +
                                     std::to_string(hi) + ":" + std::to_string(points)));
  }
  const char* laws[] = {"plant.h0_W_per_m2K=normal:10%", "plant.T_amb_C=uniform:5%"};
  if (s.plan.grid.empty() || d.coin()) {
    for (int i = 0, n = 1 + d.pick(2); i < n; ++i)
      s.plan.sampled.push_back(parse_sample(laws[i], s.doc));
    s.plan.samples = 1 + static_cast<std::size_t>(d.pick(3));
    s.plan.seed = static_cast<std::uint64_t>(d.pick(1000));
  }
  s.metrics_from_s = d.coin() ? 0.0 : 0.05;
  return s;
}

// The whole sweep's CSV, or the shard's when given one (head: its index and count).
std::string RandomSweep::csv(const ShardHead* shard) const {
  Sweep sw(doc, "step", {}, plan, metrics_from_s);
  std::atomic<bool> stop{false};
  std::ostringstream out;
  if (!shard) {
    write_sweep_csv(out, sw, sw.run(1, stop));
    return out.str();
  }
  const ShardHead head = shard_head(sw, shard->index, shard->count);
  write_shard_csv(out, shard_file(sw, sw.run(1, stop, {}, head.begin, head.end), head));
  return out.str();
}

std::string shard_text(const RandomSweep& s, std::size_t k, std::size_t n) {
  ShardHead h;
  h.index = k;
  h.count = n;
  return s.csv(&h);
}

TEST(Properties, MergeAcceptsExactlyTheWholeShardSetsOfOneSweep) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("smarm_property_shards_" + std::to_string(::getpid()));
  int accepted = 0;
  int refused = 0;
  for (std::uint64_t seed = 201; seed <= 320; ++seed) {
    Draw d(seed);
    const RandomSweep s = random_sweep(d);
    const std::size_t total = s.plan.size();
    const std::size_t count = 1 + static_cast<std::size_t>(d.pick(static_cast<int>(total) + 2));
    const std::string what = "seed " + std::to_string(seed) + ": " + std::to_string(total) +
                             " runs in " + std::to_string(count) + " shards";
    std::vector<std::string> texts;
    for (std::size_t k = 1; k <= count; ++k) texts.push_back(shard_text(s, k, count));
    // One change of the set, or none; whether merge must accept it.
    bool valid = true;
    const int change = d.pick(9);
    const std::size_t victim = static_cast<std::size_t>(d.pick(static_cast<int>(count)));
    std::string& t = texts[victim];
    std::vector<std::string> lines;
    {
      std::istringstream in(t);
      for (std::string line; std::getline(in, line);) lines.push_back(line);
    }
    auto joined = [](const std::vector<std::string>& l) {
      std::string out;
      for (const auto& x : l) out += x + "\n";
      return out;
    };
    const std::size_t rows = lines.size() - 3;
    if (change == 0) {  // a shard missing
      texts.erase(texts.begin() + static_cast<std::ptrdiff_t>(victim));
      valid = false;
    } else if (change == 1) {  // a shard twice
      texts.push_back(t);
      valid = false;
    } else if (change == 2) {  // a shard cut anywhere
      t.resize(static_cast<std::size_t>(d.pick(static_cast<int>(t.size()))));
      valid = false;
    } else if (change == 3 && rows >= 2) {  // two rows swapped
      const std::size_t a = 3 + static_cast<std::size_t>(d.pick(static_cast<int>(rows)));
      std::size_t b = 3 + static_cast<std::size_t>(d.pick(static_cast<int>(rows) - 1));
      if (b >= a) ++b;
      std::swap(lines[a], lines[b]);
      t = joined(lines);
      valid = false;
    } else if (change == 4 && rows >= 1) {  // a row dropped
      lines.erase(lines.begin() + 3 + d.pick(static_cast<int>(rows)));
      t = joined(lines);
      valid = false;
    } else if (change == 5 && count >= 2) {  // a shard of another sweep of the same shape
      RandomSweep other = s;
      if (!other.plan.sampled.empty()) {
        other.plan.seed += 1;
      } else {
        other.doc["plant"]["T_amb_C"] = 26.0;
      }
      t = shard_text(other, victim + 1, count);
      valid = false;
    } else if (change == 6) {  // a shard of another split of the same sweep
      t = shard_text(s, std::min(victim + 1, count + 1), count + 1);
      valid = false;
    } else if (change == 7) {  // CRLF line ends and blank lines after the rows: all there
      std::string crlf;
      for (const auto& l : lines) crlf += l + "\r\n";
      t = crlf + "\r\n\n";
    }
    // Written, and given in a random order.
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::vector<std::filesystem::path> files;
    for (std::size_t i = 0; i < texts.size(); ++i) {
      files.push_back(dir / ("shard" + std::to_string(i) + ".csv"));
      std::ofstream(files.back(), std::ios::binary) << texts[i];
    }
    for (std::size_t i = files.size(); i > 1; --i) {
      std::swap(files[i - 1], files[static_cast<std::size_t>(d.pick(static_cast<int>(i)))]);
    }
    std::ostringstream merged;
    std::string error;
    try {
      merge_sweep_shards(files, merged);
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    if (valid) {
      EXPECT_EQ(error, "") << what << ", change " << change;
      EXPECT_EQ(merged.str(), s.csv()) << what << ", change " << change;
      ++accepted;
    } else {
      EXPECT_NE(error, "") << what << ", change " << change << ": merged";
      EXPECT_EQ(error.find('\n'), std::string::npos) << error;
      ++refused;
    }
  }
  std::filesystem::remove_all(dir);
  // The draws reach both outcomes.
  EXPECT_GE(accepted, 15);
  EXPECT_GE(refused, 50);
}

}  // namespace
}  // namespace smarm
