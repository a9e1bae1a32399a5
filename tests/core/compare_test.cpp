// Comparisons (docs/model.md §4.5): the tuned presets give every controller a settled step,
// the boundary layer of the sliding-mode law cuts its chattering, and a compared run is
// exactly the run of that controller alone.
#include "core/study/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/control/controller_registry.hpp"
#include "core/io/csv.hpp"
#include "core/scenario/presets.hpp"

namespace smarm {
namespace {

// What parse_controller_spec() says of `spec` against `s`: its message, or "no error".
std::string spec_error(const std::string& spec, const Scenario& s) {
  try {
    parse_controller_spec(spec, s);
  } catch (const ScenarioError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(Compare, ThePresetsCompareTheThreeLawsOnThePapersRuns) {
  for (const char* name : {"compare-step", "compare-tracking"}) {
    const Scenario s = load_preset(name);
    ASSERT_EQ(s.compare.size(), 3u) << name;
    EXPECT_EQ(s.compare[0].type, "adaptive");
    EXPECT_EQ(s.compare[1].type, "pid");
    EXPECT_EQ(s.compare[2].type, "sliding_mode");
    EXPECT_EQ(s.controller, s.compare[0]) << "the window opens on the first";
  }
  // compare-step: 0 → 30° at 1 s for 60 s; compare-tracking: the paper's sine.
  const Scenario step = load_preset("compare-step");
  EXPECT_EQ(step.duration_s, 60.0);
  EXPECT_EQ(step.reference->type, SignalType::step);
  EXPECT_EQ(step.reference->amplitude, 30.0);
  EXPECT_EQ(step.reference->start_s, 1.0);
  const Scenario tracking = load_preset("compare-tracking");
  EXPECT_EQ(tracking.reference, load_preset("paper-tracking").reference);
  EXPECT_EQ(tracking.plant, load_preset("paper-tracking").plant);
}

// Each law, by its tuned preset gains, settles the 0 → 30° step within 2° and keeps the
// applied voltage inside the actuator's limits.
TEST(Compare, EveryControllerSettlesTheStepWithinTwoDegrees) {
  const Scenario s = load_preset("compare-step");
  const auto runs = run_comparison(s, s.compare, 0.0);
  ASSERT_EQ(runs.size(), 3u);
  for (const ComparedRun& r : runs) {
    ASSERT_TRUE(r.error.empty()) << r.label << ": " << r.error;
    ASSERT_TRUE(r.metrics);
    EXPECT_TRUE(std::isfinite(r.metrics->settling_time_s)) << r.label << " never settles";
    EXPECT_LT(r.metrics->settling_time_s, 10.0) << r.label;
    // From the samples themselves: within 2° of 30° from the settling time on.
    for (const Sample& x : r.samples) {
      ASSERT_GE(x.voltage_V, s.actuator.v_min_V) << r.label << " at " << x.t_s;
      ASSERT_LE(x.voltage_V, s.actuator.v_max_V) << r.label << " at " << x.t_s;
      if (x.t_s >= 1.0 + r.metrics->settling_time_s) {
        ASSERT_LE(std::abs(x.theta_deg - 30.0), 2.0) << r.label << " at " << x.t_s;
      }
    }
    EXPECT_NEAR(r.samples.back().theta_deg, 30.0, 2.0) << r.label;
  }
}

// φ → 0 is the discontinuous law: on the same step it turns the voltage over far more often
// than with its tuned boundary layer.
TEST(Compare, TheBoundaryLayerCutsTheSlidingModesVoltageReversals) {
  const Scenario s = load_preset("compare-step");
  ControllerSettings layer = s.compare[2];
  ControllerSettings thin = layer;
  thin.set("phi", find_controller_kind("sliding_mode")->param("phi")->min);
  const auto runs = run_comparison(s, {layer, thin}, 0.0);
  ASSERT_TRUE(runs[0].metrics && runs[1].metrics) << runs[1].error;
  EXPECT_GE(runs[1].metrics->voltage_reversals, 3.0 * runs[0].metrics->voltage_reversals)
      << runs[0].metrics->voltage_reversals << " vs " << runs[1].metrics->voltage_reversals;
  EXPECT_EQ(runs[0].label, "sliding_mode_1");
  EXPECT_EQ(runs[1].label, "sliding_mode_2");
}

// The tracking preset's figures are answers, not solver noise: each law's RMS error over the
// paper's window is within 2 % of the run with a 100 times stricter solver, at the defaults
// and under CVODE's own step rule and a 3-fold one (docs/model.md §4.5). (The sliding mode's
// previous gains, λ 4, k 13, φ 0.2, fail this: 0.215° at the defaults against 0.221°.)
TEST(Compare, TheTrackingPresetsErrorsAreConverged) {
  const Scenario s = load_preset("compare-tracking");
  Scenario strict = s;
  strict.solver.rtol /= 100.0;
  const auto strict_runs = run_comparison(strict, s.compare, 120.0);
  for (double growth : {s.solver.step_growth, 1.5, 3.0}) {
    Scenario v = s;
    v.solver.step_growth = growth;
    const auto runs = run_comparison(v, s.compare, 120.0);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      ASSERT_TRUE(runs[i].metrics && strict_runs[i].metrics) << runs[i].label;
      const double a = runs[i].metrics->rms_error_deg;
      const double b = strict_runs[i].metrics->rms_error_deg;
      EXPECT_NEAR(a, b, 0.02 * b) << runs[i].label << ", step rule " << growth;
      EXPECT_LT(a, 1.0) << runs[i].label;  // each tracks the sine within the paper's 1°
    }
  }
}

// Bit for bit: the comparison runs each controller in a simulator of its own.
TEST(Compare, AComparedRunIsExactlyTheRunAlone) {
  Scenario s = load_preset("compare-tracking");
  s.duration_s = 60.0;
  const auto runs = run_comparison(s, s.compare, 0.0);
  for (const ComparedRun& r : runs) {
    Scenario alone = s;
    alone.controller = r.controller;
    const auto solo = Simulator(alone).run_to_end();
    ASSERT_EQ(solo.size(), r.samples.size()) << r.label;
    for (std::size_t i = 0; i < solo.size(); ++i) {
      ASSERT_EQ(solo[i].theta_deg, r.samples[i].theta_deg) << r.label << " at " << i;
      ASSERT_EQ(solo[i].voltage_V, r.samples[i].voltage_V) << r.label << " at " << i;
      ASSERT_EQ(solo[i].temperature_C, r.samples[i].temperature_C) << r.label << " at " << i;
      // Bit for bit, NaN padding included.
      ASSERT_EQ(std::memcmp(solo[i].controller_state.data(), r.samples[i].controller_state.data(),
                            sizeof(solo[i].controller_state)),
                0)
          << r.label << " at " << i;
    }
  }
}

TEST(Compare, ControllersFromTheCommandLine) {
  const Scenario s = load_preset("compare-step");
  // The preset's tuned entry, with one gain changed inline.
  const ControllerSettings pid = parse_controller_spec("pid:Kp=2,Ki=0.5", s);
  EXPECT_EQ(pid["Kp"], 2.0);
  EXPECT_EQ(pid["Ki"], 0.5);
  EXPECT_EQ(pid["Kd"], s.compare[1]["Kd"]);
  EXPECT_EQ(parse_controller_spec("pid:anti_windup=clamping", s)["anti_windup"], 2.0);
  EXPECT_EQ(parse_controller_spec("adaptive:projection=true", s)["projection"], 1.0);
  // Not in the compare list: the kind's defaults.
  EXPECT_EQ(parse_controller_spec("pid", load_preset("step")), default_controller_settings("pid"));
  auto error = [&](const std::string& spec) { return spec_error(spec, s); };
  EXPECT_EQ(error("pif"),
            "--controller pif: controller.type: unknown controller type 'pif' (known: " +
                controller_type_list() + ")");
  EXPECT_NE(error("pid:Kq=1")
                .find("controller.Kq: unknown parameter of the pid controller "
                      "(it takes Kp, Ki, Kd"),
            std::string::npos)
      << error("pid:Kq=1");
  EXPECT_NE(error("pid:Kp=-1").find("--controller pid:Kp=-1: controller.Kp: must be in"),
            std::string::npos)
      << error("pid:Kp=-1");
  EXPECT_NE(error("pid:Kp").find("TYPE:KEY=VALUE"), std::string::npos);
  EXPECT_NE(error("pid:").find("TYPE:KEY=VALUE"), std::string::npos);
}

// A --controller is its own option: its errors name it, not the --set it is read as, and a
// key it gives twice is refused rather than the last one winning.
TEST(Compare, AControllerSpecIsRefusedAsItself) {
  const Scenario s = load_preset("compare-step");
  auto error = [&](const std::string& spec) { return spec_error(spec, s); };
  EXPECT_EQ(error("pid:Kp=1e309"),
            "--controller pid:Kp=1e309: controller.Kp: number out of range: 1e309 is beyond a "
            "double (about ±1.8e308)");
  EXPECT_EQ(error("pid:Kp=1,Kp=2"),
            "--controller pid:Kp=1,Kp=2: controller.Kp: given twice: which value is meant?");
  EXPECT_EQ(error("pid:Kp=1,Ki=2,Kp=1"),
            "--controller pid:Kp=1,Ki=2,Kp=1: controller.Kp: given twice: which value is meant?");
  EXPECT_EQ(error("pid:Kp=1,Ki=2"), "no error");
}

// A run that fails keeps its samples up to the failure, which are the samples its run would
// have had there, and the CSV leaves only the cells after the failure empty (docs/model.md
// §8). The error gives the simulated time, as `smarm run`'s does.
TEST(Compare, AFailedRunKeepsItsSamplesUpToTheFailure) {
  Scenario s = load_preset("compare-step");
  s.duration_s = 5.0;
  s.solver.max_steps = 150;  // too few for the PID's first seconds
  const auto runs = run_comparison(s, s.compare, 0.0);
  ASSERT_EQ(runs.size(), 3u);
  const ComparedRun& pid = runs[1];
  ASSERT_EQ(pid.label, "pid");
  const std::string prefix = "solver failed at t = ";
  ASSERT_TRUE(pid.error.starts_with(prefix)) << pid.error;
  const double failed_at = std::stod(pid.error.substr(prefix.size()));
  ASSERT_GT(failed_at, 0.5) << pid.error;
  ASSERT_LT(failed_at, 5.0) << pid.error;
  EXPECT_NE(pid.error.find("solver.max_steps"), std::string::npos) << pid.error;
  // Every output time up to the failure, 10 ms apart from t = 0, and not one after it.
  ASSERT_FALSE(pid.samples.empty());
  for (std::size_t i = 0; i < pid.samples.size(); ++i) {
    ASSERT_NEAR(pid.samples[i].t_s, 0.01 * static_cast<double>(i), 1e-12) << i;
  }
  EXPECT_LE(pid.samples.back().t_s, failed_at + 1e-9);
  EXPECT_GT(pid.samples.back().t_s, failed_at - 0.01);
  // The step limit only stops the solver: before it, the run is the run without the limit.
  Scenario unlimited = compared_scenario(s, pid.controller);
  unlimited.solver.max_steps = SolverSettings{}.max_steps;
  const auto whole = Simulator(unlimited).run_to_end();
  ASSERT_GT(whole.size(), pid.samples.size());
  for (std::size_t i = 0; i < pid.samples.size(); ++i) {
    ASSERT_EQ(pid.samples[i].theta_deg, whole[i].theta_deg) << i;
    ASSERT_EQ(pid.samples[i].voltage_V, whole[i].voltage_V) << i;
  }
  for (const std::size_t other : {0u, 2u}) {
    EXPECT_TRUE(runs[other].error.empty()) << runs[other].label << ": " << runs[other].error;
    EXPECT_EQ(runs[other].samples.size(), 501u) << runs[other].label;
  }

  std::ostringstream out;
  write_comparison_csv(out, runs);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);  // the header
  const std::size_t per_run = kSampleFields.size() - 2;
  const std::size_t pid_first = 2 + per_run + 1;  // after adaptive's group and its β̂
  const std::size_t pid_cells = per_run + 2;      // and the PID's two states
  std::size_t row = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    cells.resize(2 + 3 * per_run + 1 + 2 + 1);  // a trailing empty cell is not read back
    for (std::size_t c = pid_first; c < pid_first + pid_cells; ++c) {
      if (row < pid.samples.size()) {
        ASSERT_FALSE(cells[c].empty()) << "row " << row << ", cell " << c;
      } else {
        ASSERT_TRUE(cells[c].empty()) << "row " << row << ", cell " << c << ": " << cells[c];
      }
    }
    if (row < pid.samples.size()) {
      EXPECT_NEAR(std::stod(cells[pid_first]), pid.samples[row].theta_deg, 1e-6) << row;
    }
    EXPECT_FALSE(cells[2].empty()) << "adaptive ran to the end, row " << row;
    ++row;
  }
  EXPECT_EQ(row, 501u);
}

TEST(Compare, TwoToFourControllers) {
  const Scenario s = load_preset("compare-step");
  EXPECT_THROW(check_comparison(s, {s.compare[0]}), ScenarioError);
  EXPECT_THROW(
      check_comparison(s, {s.compare[0], s.compare[1], s.compare[2], s.compare[0], s.compare[1]}),
      ScenarioError);
  EXPECT_NO_THROW(check_comparison(s, {s.compare[0], s.compare[0]}));
  // The scenario's list obeys the same rule.
  nlohmann::json doc = scenario_to_json(s);
  doc["compare"].erase(1);
  doc["compare"].erase(1);
  try {
    scenario_from_json(doc, "t.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "compare");
  }
  doc = scenario_to_json(s);
  doc["compare"][1]["Kq"] = 1;
  try {
    scenario_from_json(doc, "t.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "compare[1].Kq");
  }
  // A saved comparison loads back the same.
  EXPECT_EQ(scenario_from_json(scenario_to_json(s), "round trip"), s);
}

TEST(Compare, TheCsvHasAColumnGroupPerController) {
  Scenario s = load_preset("compare-step");
  s.duration_s = 2.0;
  const auto runs = run_comparison(s, s.compare, 0.0);
  std::ostringstream out;
  write_comparison_csv(out, runs);
  std::istringstream in(out.str());
  std::string header;
  std::getline(in, header);
  EXPECT_TRUE(header.starts_with("t_s,theta_ref_deg,adaptive.theta_deg,adaptive.voltage_V,"));
  for (const char* column : {"adaptive.beta_hat", "pid.integral_V", "pid.filter_rad",
                             "sliding_mode.theta_deg", "sliding_mode.command_V"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  EXPECT_EQ(header.find("sliding_mode.beta_hat"), std::string::npos);
  std::size_t rows = 0;
  std::string line;
  std::vector<std::string> last;
  while (std::getline(in, line)) {
    ++rows;
    last.clear();
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) last.push_back(c);
  }
  EXPECT_EQ(rows, runs[0].samples.size());
  // The last row's pid.theta_deg is the pid run's last angle.
  const std::size_t per_run = kSampleFields.size() - 2;
  const std::size_t pid_theta = 2 + per_run + 1;  // after adaptive's group and its β̂
  EXPECT_NEAR(std::stod(last.at(pid_theta)), runs[1].samples.back().theta_deg, 1e-6);
}

}  // namespace
}  // namespace smarm
