// Scenario files: presets, defaults, round trips, overrides and every bad-input case.
#include "core/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

using nlohmann::json;

ScenarioError parse_error(const std::string& text) {
  try {
    scenario_from_json(parse_json_text(text, "test.json"), "test.json");
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return ScenarioError("", "", "");
}

TEST(Scenario, PresetsAreThePapersRuns) {
  std::vector<std::string> names;
  for (const auto& p : presets()) names.emplace_back(p.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"compare-step", "compare-tracking", "identify-cooling",
                                      "identify-hysteresis", "paper-hysteresis",
                                      "paper-tracking-stress-rule", "paper-tracking", "step"}));
  // The stress-rule variant is the paper's run with only the branch rule changed.
  Scenario stress = load_preset("paper-tracking-stress-rule");
  EXPECT_EQ(stress.plant.branch_rule, BranchRule::shifted_temperature);
  stress.plant.branch_rule = BranchRule::temperature;
  EXPECT_EQ(stress.plant, load_preset("paper-tracking").plant);
  EXPECT_EQ(stress.controller, load_preset("paper-tracking").controller);
  EXPECT_EQ(stress.reference, load_preset("paper-tracking").reference);

  const Scenario t = load_preset("paper-tracking");
  EXPECT_EQ(t.duration_s, 240.0);
  EXPECT_EQ(t.controller.type, "adaptive");
  EXPECT_EQ(t.controller["K"], 10.0);
  EXPECT_EQ(t.controller["alpha"], 2.0);
  EXPECT_EQ(t.controller["Gamma"], 0.2);
  ASSERT_TRUE(t.reference);
  EXPECT_EQ(t.reference->type, SignalType::sine);
  EXPECT_EQ(t.reference->offset, 30.0);
  EXPECT_EQ(t.reference->amplitude, 15.0);
  EXPECT_EQ(t.reference->period_s, 60.0);

  const Scenario h = load_preset("paper-hysteresis");
  EXPECT_EQ(h.duration_s, 480.0);
  EXPECT_EQ(h.controller.type, "open_loop");
  EXPECT_EQ(h.controller.voltage.type, SignalType::triangle);
  const Signal v(h.controller.voltage);
  EXPECT_NEAR(v.value(0.0), 0.0, 1e-12);
  EXPECT_NEAR(v.value(60.0), 3.2, 1e-12);
  EXPECT_NEAR(v.value(120.0), 0.0, 1e-12);
  EXPECT_FALSE(h.reference);

  const Scenario s = load_preset("step");
  EXPECT_EQ(s.duration_s, 60.0);
  const Signal r(*s.reference);
  EXPECT_EQ(r.value(0.99), 0.0);
  EXPECT_EQ(r.value(1.0), 30.0);

  try {
    load_preset("nope");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("paper-tracking"), std::string::npos) << e.what();
  }
}

TEST(Scenario, EmptyObjectGivesTheSpecDefaults) {
  const Scenario s = scenario_from_json(json::object(), "empty");
  EXPECT_EQ(s.plant, PlantParameters{});
  EXPECT_EQ(s.controller, default_controller_settings("adaptive"));
  EXPECT_EQ(s.actuator, ActuatorSettings{});
  EXPECT_EQ(s.solver, SolverSettings{});
}

TEST(Scenario, PlantKeysCarryTheirUnits) {
  const Scenario s = scenario_from_json(
      json::parse(R"({"plant": {"A_s_C": 80, "wire_length_m": 0.5, "theta_max_deg": 60,
                               "k_s_Nm_per_rad": 0.2, "latent_heat": true}})"),
      "t");
  EXPECT_EQ(s.plant.A_s_C, 80.0);
  EXPECT_EQ(s.plant.wire_length_m, 0.5);
  EXPECT_NEAR(s.plant.theta_max_rad, 60.0 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_EQ(s.plant.k_s_Nm_per_rad, 0.2);
  EXPECT_TRUE(s.plant.latent_heat);
}

TEST(Scenario, RoundTripKeepsEverythingAndTheSimulation) {
  for (const auto& p : presets()) {
    Scenario a = load_preset(p.name);
    a.plant.latent_heat = true;
    a.plant.h2_W_per_m2K3 = 0.0012;
    const json doc = scenario_to_json(a);
    Scenario b = scenario_from_json(json::parse(doc.dump()), "round trip");
    EXPECT_EQ(a, b) << p.name;
    a.duration_s = b.duration_s = 20.0;
    const auto ra = Simulator(a).run_to_end();
    const auto rb = Simulator(b).run_to_end();
    ASSERT_EQ(ra.size(), rb.size());
    EXPECT_EQ(ra.back().theta_deg, rb.back().theta_deg);
  }
}

TEST(Scenario, MalformedJsonNamesLineAndColumn) {
  try {
    parse_json_text("{\n  \"duration_s\": 10,\n  \"plant\": {,}\n}", "bad.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.where(), "bad.json:3:13") << e.what();
    EXPECT_NE(e.reason().find("malformed JSON"), std::string::npos);
  }
}

TEST(Scenario, UnknownKeysAreErrors) {
  EXPECT_EQ(parse_error(R"({"duration": 10})").key(), "duration");
  EXPECT_EQ(parse_error(R"({"plant": {"A_s": 80}})").key(), "plant.A_s");
  EXPECT_EQ(parse_error(R"({"controller": {"gain": 1}})").key(), "controller.gain");
  EXPECT_EQ(parse_error(R"({"reference": {"type": "sine", "offset_V": 1}})").key(),
            "reference.offset_V");
  EXPECT_EQ(parse_error(R"({"controller": {"type": "open_loop",
                           "voltage": {"type": "constant", "offset_deg": 1}}})")
                .key(),
            "controller.voltage.offset_deg");
  EXPECT_EQ(parse_error(R"({"solver": {"method": "rk4"}})").key(), "solver.method");
  const ScenarioError e = parse_error(R"({"plant": {"A_s": 80}})");
  EXPECT_EQ(std::string(e.what()), "test.json: plant.A_s: unknown key");
}

TEST(Scenario, WrongTypesAreErrors) {
  EXPECT_EQ(parse_error(R"({"controller": {"K": "ten"}})").key(), "controller.K");
  EXPECT_NE(parse_error(R"({"controller": {"K": "ten"}})").reason().find("number"),
            std::string::npos);
  EXPECT_EQ(parse_error(R"({"plant": {"latent_heat": 1}})").key(), "plant.latent_heat");
  EXPECT_EQ(parse_error(R"({"plant": []})").key(), "plant");
  EXPECT_EQ(parse_error(R"({"duration_s": true})").key(), "duration_s");
  EXPECT_EQ(parse_error(R"({"solver": {"max_steps": 1.5}})").key(), "solver.max_steps");
  EXPECT_EQ(parse_error(R"([1, 2])").key(), "");
}

TEST(Scenario, OutOfRangeValuesAreErrors) {
  EXPECT_EQ(parse_error(R"({"duration_s": -1})").key(), "duration_s");
  EXPECT_EQ(parse_error(R"({"output_rate_hz": 0})").key(), "output_rate_hz");
  EXPECT_EQ(parse_error(R"({"solver": {"rtol": 2}})").key(), "solver.rtol");
  // 1 is CVODE's "use the default" (1.5), so it is refused rather than quietly changed.
  EXPECT_EQ(parse_error(R"({"solver": {"step_growth": 1}})").key(), "solver.step_growth");
  EXPECT_EQ(parse_error(R"({"solver": {"step_growth": 11}})").key(), "solver.step_growth");
  EXPECT_EQ(parse_error(R"({"plant": {"A_f_C": 80}})").key(), "plant.A_f_C");
  EXPECT_EQ(parse_error(R"({"plant": {"wire_length_m": 0}})").key(), "plant.wire_length_m");
  EXPECT_EQ(parse_error(R"({"controller": {"Gamma": 0}})").key(), "controller.Gamma");
  EXPECT_EQ(parse_error(R"({"actuator": {"v_min_V": 5, "v_max_V": 1}})").key(), "actuator.v_max_V");
  EXPECT_EQ(parse_error(R"({"actuator": {"anti_windup_time_s": 0}})").key(),
            "actuator.anti_windup_time_s");
  EXPECT_EQ(parse_error(R"({"controller": {"type": "sliding_mode", "phi": 0}})").key(),
            "controller.phi");
  EXPECT_EQ(parse_error(R"({"reference": {"type": "sine", "period_s": 0}})").key(),
            "reference.period_s");
}

TEST(Scenario, UnknownTypesAndMissingPiecesAreErrors) {
  EXPECT_EQ(parse_error(R"({"reference": {"type": "sawtooth"}})").key(), "reference.type");
  const ScenarioError unknown = parse_error(R"({"controller": {"type": "pif"}})");
  EXPECT_EQ(unknown.key(), "controller.type");
  // The message lists the valid types.
  for (const auto& kind : controller_kinds()) {
    EXPECT_NE(unknown.reason().find(kind.type), std::string::npos) << unknown.reason();
  }
  EXPECT_EQ(parse_error(R"({"controller": {"anti_windup": "sometimes"}})").key(),
            "controller.anti_windup");  // a flag is true or false
  EXPECT_EQ(parse_error(R"({"controller": {"type": "open_loop"}})").key(), "controller.voltage");
  EXPECT_EQ(parse_error(R"({"reference": null})").key(), "reference");  // adaptive needs one
  EXPECT_EQ(parse_error(R"({"reference": {"type": "table"}})").key(), "reference.points");
  EXPECT_EQ(parse_error(R"({"reference": {"type": "table", "points": [[0, 1], [0, 2]]}})").key(),
            "reference.points[1]");
  EXPECT_EQ(parse_error(R"({"reference": {"type": "table", "points": [[0, "a"]]}})").key(),
            "reference.points[0]");
}

TEST(Scenario, TableFilesResolveBesideTheScenario) {
  const auto dir = std::filesystem::temp_directory_path() / "smarm_scenario_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ref.csv") << "t_s,theta_deg\n0,10\n10,40\n";
  std::ofstream(dir / "run.json")
      << R"({"reference": {"type": "table", "file": "ref.csv"}, "duration_s": 5})";
  const Scenario s = load_scenario_file(dir / "run.json");
  ASSERT_EQ(s.reference->points.size(), 2u);
  EXPECT_EQ(Signal(*s.reference).value(5.0), 25.0);

  std::ofstream(dir / "missing.json") << R"({"reference": {"type": "table", "file": "no.csv"}})";
  try {
    load_scenario_file(dir / "missing.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "reference.file");
    EXPECT_NE(e.reason().find("no.csv"), std::string::npos);
  }
  try {
    load_scenario_file(dir / "absent.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.where().find("absent.json"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(Scenario, OverridesFollowDottedPaths) {
  json doc = json::parse(R"({"controller": {"K": 10}})");
  apply_override(doc, "controller.K=5");
  apply_override(doc, "reference.type=square");  // not JSON: taken as a string
  apply_override(doc, "reference.period_s=20");
  apply_override(doc, "plant.latent_heat=true");
  const Scenario s = scenario_from_json(doc, "t");
  EXPECT_EQ(s.controller["K"], 5.0);
  EXPECT_EQ(s.reference->type, SignalType::square);
  EXPECT_EQ(s.reference->period_s, 20.0);
  EXPECT_TRUE(s.plant.latent_heat);
  EXPECT_THROW(apply_override(doc, "controller.K"), ScenarioError);
  EXPECT_THROW(apply_override(doc, "=5"), ScenarioError);
  EXPECT_THROW(apply_override(doc, "controller..K=5"), ScenarioError);
  EXPECT_THROW(apply_override(doc, "controller.K.x=5"), ScenarioError);  // K is a number
}

}  // namespace
}  // namespace smarm
