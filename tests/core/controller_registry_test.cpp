// The controller registry (docs/model.md §4): every kind's every parameter reads, writes,
// overrides and validates through the one table, and the scenario refuses what the table
// does not list, naming what it does.
#include "core/control/controller_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/base/text.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

using nlohmann::json;

// A value of the parameter other than its default, inside its range.
double other_value(const ControllerParam& p) {
  switch (p.kind) {
    case ParamKind::flag:
      return p.default_value != 0.0 ? 0.0 : 1.0;
    case ParamKind::choice:
      return p.default_value == 0.0 ? 1.0 : 0.0;
    case ParamKind::number:
      break;
  }
  const double v = p.default_value * 1.5 + 0.125;
  return v <= p.max ? v : (p.default_value + p.slider_min) / 2.0;
}

// The JSON text a user would type for the value (flags true/false, choices by name).
std::string json_text(const ControllerParam& p, double v) {
  switch (p.kind) {
    case ParamKind::flag:
      return v != 0.0 ? "true" : "false";
    case ParamKind::choice:
      return std::string(p.choices.at(static_cast<std::size_t>(v)));
    case ParamKind::number:
      break;
  }
  return json(v).dump();
}

Scenario base_for(const ControllerKind& kind) {
  Scenario s = load_preset(kind.has_program ? "paper-hysteresis" : "step");
  ControllerSettings c = default_controller_settings(kind.type);
  c.voltage = s.controller.voltage;
  s.controller = c;
  return s;
}

TEST(ControllerRegistry, TheTableIsWellFormed) {
  std::set<std::string_view> types;
  for (const ControllerKind& kind : controller_kinds()) {
    EXPECT_TRUE(types.insert(kind.type).second) << "two kinds named " << kind.type;
    EXPECT_FALSE(kind.label.empty()) << kind.type;
    std::set<std::string_view> keys;
    for (const ControllerParam& p : kind.params) {
      EXPECT_TRUE(keys.insert(p.key).second) << kind.type << "." << p.key << " twice";
      EXPECT_FALSE(p.tooltip.empty()) << kind.type << "." << p.key;
      if (p.kind == ParamKind::number) {
        EXPECT_FALSE(p.unit.empty() && p.key != "lambda") << kind.type << "." << p.key;
        EXPECT_LE(p.min, p.slider_min) << kind.type << "." << p.key;
        EXPECT_LT(p.slider_min, p.slider_max) << kind.type << "." << p.key;
        EXPECT_LE(p.slider_max, p.max) << kind.type << "." << p.key;
        EXPECT_GE(p.default_value, p.slider_min) << kind.type << "." << p.key;
        EXPECT_LE(p.default_value, p.slider_max) << kind.type << "." << p.key;
        if (p.log_scale) {
          EXPECT_GT(p.slider_min, 0.0) << kind.type << "." << p.key;
        }
      }
    }
    // The controller has as many states as the kind names (each is a CSV column).
    const auto c = make_controller(default_controller_settings(kind.type), ActuatorSettings{});
    EXPECT_EQ(static_cast<std::size_t>(c->state_size()), kind.states.size()) << kind.type;
    EXPECT_EQ(kind.states.size(), kind.state_units.size()) << kind.type;
    EXPECT_TRUE(find_controller_kind(kind.type) == &kind);
  }
  for (const char* type : {"adaptive", "sliding_mode", "open_loop"}) {
    EXPECT_TRUE(types.contains(type)) << type;
  }
  EXPECT_EQ(find_controller_kind("nope"), nullptr);
}

TEST(ControllerRegistry, EveryParameterSurvivesSaveAndLoad) {
  for (const ControllerKind& kind : controller_kinds()) {
    for (const ControllerParam& p : kind.params) {
      Scenario s = base_for(kind);
      const double v = other_value(p);
      ASSERT_NE(v, p.default_value) << kind.type << "." << p.key;
      s.controller.set(p.key, v);
      ASSERT_FALSE(check(s.controller)) << kind.type << "." << p.key;
      const Scenario back =
          scenario_from_json(json::parse(scenario_to_json(s).dump()), "round trip");
      EXPECT_EQ(back, s) << kind.type << "." << p.key;
      EXPECT_EQ(back.controller[p.key], v) << kind.type << "." << p.key;
    }
  }
}

TEST(ControllerRegistry, EveryParameterCanBeSetFromTheCommandLine) {
  for (const ControllerKind& kind : controller_kinds()) {
    for (const ControllerParam& p : kind.params) {
      json doc = scenario_to_json(base_for(kind));
      const double v = other_value(p);
      apply_override(doc, "controller." + std::string(p.key) + "=" + json_text(p, v));
      const Scenario s = scenario_from_json(doc, "--set");
      EXPECT_EQ(s.controller[p.key], v) << kind.type << "." << p.key;
    }
  }
}

TEST(ControllerRegistry, AnUnknownParameterNamesTheValidOnes) {
  for (const ControllerKind& kind : controller_kinds()) {
    json doc = scenario_to_json(base_for(kind));
    doc["controller"]["Kq"] = 1.0;
    try {
      scenario_from_json(doc, "t.json");
      FAIL() << kind.type;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), "controller.Kq");
      for (const ControllerParam& p : kind.params) {
        EXPECT_NE(e.reason().find(p.key), std::string::npos) << e.what();
      }
    }
  }
  // The adaptive law's gain is not the sliding-mode law's.
  json doc = json::parse(R"({"controller": {"type": "sliding_mode", "K": 10}})");
  try {
    scenario_from_json(doc, "t.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.json: controller.K: unknown parameter of the sliding_mode controller (it takes "
              "lambda, k_V, phi, u_eq_V, transfer_s)");
  }
}

TEST(ControllerRegistry, ChangingTheTypeFromTheCommandLineStartsFromItsDefaults) {
  // The preset lists the adaptive gains; --set controller.type=sliding_mode drops them.
  json doc = scenario_to_json(load_preset("step"));
  ASSERT_TRUE(doc["controller"].contains("K"));
  apply_override(doc, "controller.type=sliding_mode");
  apply_override(doc, "controller.k_V=7");
  const Scenario s = scenario_from_json(doc, "--set");
  ControllerSettings expected = default_controller_settings("sliding_mode");
  expected.set("k_V", 7.0);
  expected.voltage = s.controller.voltage;
  EXPECT_EQ(s.controller, expected);
  // Setting the same type again keeps the gains given.
  apply_override(doc, "controller.type=sliding_mode");
  EXPECT_EQ(scenario_from_json(doc, "--set").controller["k_V"], 7.0);
}

TEST(ControllerRegistry, OldFilesWithTheLimitsUnderTheControllerStillRead) {
  const Scenario old =
      scenario_from_json(json::parse(R"({"controller": {"K": 10, "v_min_V": 1, "v_max_V": 8,
                                     "anti_windup_time_s": 0.5}})"),
                         "old.json");
  EXPECT_EQ(old.actuator.v_min_V, 1.0);
  EXPECT_EQ(old.actuator.v_max_V, 8.0);
  EXPECT_EQ(old.actuator.anti_windup_time_s, 0.5);
  // Written back, they go where they belong.
  const json doc = scenario_to_json(old);
  EXPECT_FALSE(doc["controller"].contains("v_max_V"));
  EXPECT_EQ(doc["actuator"]["v_max_V"], 8.0);
  // Both places at once is ambiguous.
  try {
    scenario_from_json(json::parse(R"({"controller": {"v_max_V": 8}, "actuator": {"v_max_V": 9}})"),
                       "t");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "controller.v_max_V");
    EXPECT_NE(e.reason().find("actuator.v_max_V"), std::string::npos) << e.what();
  }
}

TEST(ControllerRegistry, TheSimulatorRefusesAnUncheckedController) {
  ControllerSettings c = default_controller_settings("sliding_mode");
  c.params.erase("phi");
  EXPECT_THROW(make_controller(c, ActuatorSettings{}), std::invalid_argument);
  c = default_controller_settings("sliding_mode");
  c.set("Kq", 1.0);
  const auto err = check(c);
  ASSERT_TRUE(err);
  EXPECT_EQ(err->key, "Kq");
  ControllerSettings unknown;
  unknown.type = "pif";
  ASSERT_TRUE(check(unknown));
  EXPECT_NE(check(unknown)->message.find(controller_type_list()), std::string::npos);
}

TEST(ControllerRegistry, SummaryNamesTheGainsBySymbol) {
  EXPECT_EQ(summary(default_controller_settings("adaptive")), "adaptive: K 10, α 2, Γ 0.2");
  EXPECT_EQ(summary(default_controller_settings("open_loop")), "open_loop");
}

// Between any two feedback laws, a switch mid-run keeps the applied voltage: the new law's
// state starts where its first command is the voltage applied now (docs/model.md §4).
TEST(ControllerRegistry, SwitchingBetweenAnyTwoLawsIsBumpless) {
  int pairs = 0;
  for (const ControllerKind& from : controller_kinds()) {
    if (from.has_program) continue;
    for (const ControllerKind& to : controller_kinds()) {
      if (to.has_program || to.type == from.type) continue;
      Scenario s = load_preset("paper-tracking");
      s.controller = default_controller_settings(from.type);
      Simulator sim(s);
      std::vector<Sample> out;
      sim.advance_to(100.0, out);
      const double V = sim.current_sample().voltage_V;
      ASSERT_GT(V, 0.05) << from.type;  // inside the limits, where a jump would show
      ASSERT_LT(V, 9.95) << from.type;
      sim.set_controller(default_controller_settings(to.type));
      EXPECT_NEAR(sim.current_sample().voltage_V, V, 1e-9) << from.type << " → " << to.type;
      ++pairs;
    }
  }
  const auto laws = std::count_if(controller_kinds().begin(), controller_kinds().end(),
                                  [](const ControllerKind& k) { return !k.has_program; });
  EXPECT_GE(laws, 3);  // adaptive, pid, sliding_mode at least
  EXPECT_EQ(pairs, laws * (laws - 1));
}

// docs/model.md §4 has a table per kind, a row per parameter: its key, symbol, unit and
// default as the registry has them (a flag's unit is "flag", a choice's its choices).
TEST(ControllerRegistry, TheModelPageListsEveryParameterAsTheTableHasIt) {
  std::ifstream in(SMARM_DOCS_DIR "/model.md");
  ASSERT_TRUE(in) << "cannot read docs/model.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  const std::size_t chapter = doc.find("\n## 4. Controllers");
  const std::size_t end = doc.find("\n## 5.", chapter);
  ASSERT_NE(chapter, std::string::npos);
  for (const ControllerKind& k : controller_kinds()) {
    const std::size_t at = doc.find("`" + std::string(k.type) + "`", doc.find("\n### 4.", chapter));
    ASSERT_LT(at, end) << "no section of §4 names " << k.type;
    const std::size_t section_end = std::min(doc.find("\n### ", at), end);
    const std::string section = doc.substr(at, section_end - at);
    for (const ControllerParam& p : k.params) {
      std::string default_text;
      std::string unit;
      switch (p.kind) {
        case ParamKind::number:
          default_text = num(p.default_value);
          unit = std::string(p.unit);
          break;
        case ParamKind::flag:
          default_text = p.default_value != 0.0 ? "true" : "false";
          unit = "flag";
          break;
        case ParamKind::choice:
          default_text =
              "`" + std::string(p.choices.at(static_cast<std::size_t>(p.default_value))) + "`";
          for (const auto c : p.choices)
            unit += (unit.empty() ? "`" : " \\| `") + std::string(c) + "`";
          break;
      }
      const std::string symbol = p.kind == ParamKind::number ? std::string(p.symbol) : "";
      const std::string row = "| `" + std::string(p.key) + "` |" +
                              (symbol.empty() ? "" : " " + symbol) + " | " + unit + " | " +
                              default_text + " |";
      EXPECT_NE(section.find(row), std::string::npos)
          << "docs/model.md §4, " << k.type << ": no row beginning\n"
          << row;
    }
    for (const auto state : k.states) {
      EXPECT_NE(section.find("`" + std::string(state) + "`"), std::string::npos)
          << "docs/model.md §4, " << k.type << " does not name its state " << state;
    }
  }
}

}  // namespace
}  // namespace smarm
