// A compared controller's identity (docs/model.md §4.5): a name an audience reads ("PID 2"),
// from the registry, while files keep the machine labels ("pid_2"); and a colour of its own
// that the scenario keeps, saves and reads back, so that taking one controller out recolours
// no other. Older files, without colours, read as 0, 1, 2, … in order.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "core/study/compare.hpp"

namespace smarm {
namespace {

std::vector<ControllerSettings> kinds(std::initializer_list<const char*> types) {
  std::vector<ControllerSettings> out;
  for (const char* t : types) out.push_back(default_controller_settings(t));
  return out;
}

TEST(CompareNames, AreTheKindsNamesNumberedWhereAKindRepeats) {
  EXPECT_EQ(comparison_names(kinds({"adaptive", "pid", "sliding_mode", "pid"})),
            (std::vector<std::string>{"Adaptive", "PID 1", "Sliding mode", "PID 2"}));
  EXPECT_EQ(comparison_names(kinds({"open_loop", "adaptive"})),
            (std::vector<std::string>{"Open loop", "Adaptive"}));
  // The files' labels stay what they were: CSV columns and JSON keep their names.
  EXPECT_EQ(comparison_labels(kinds({"adaptive", "pid", "sliding_mode", "pid"})),
            (std::vector<std::string>{"adaptive", "pid_1", "sliding_mode", "pid_2"}));
}

TEST(CompareNames, EveryKindHasAShortNameForAnAudience) {
  for (const ControllerKind& k : controller_kinds()) {
    EXPECT_FALSE(k.name.empty()) << k.type;
    EXPECT_EQ(k.name.find('_'), std::string_view::npos) << k.name;  // not a machine name
    EXPECT_LE(k.name.size(), 12u) << k.name << " is too long for a column of four";
  }
}

TEST(CompareNames, AComparisonsRunsCarryBothNames) {
  Scenario s = load_preset("compare-step");
  s.duration_s = 0.5;
  s.compare.push_back(default_controller_settings("pid"));
  const auto runs = run_comparison(s, s.compare, 0.0);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[1].label, "pid_1");
  EXPECT_EQ(runs[1].name, "PID 1");
  EXPECT_EQ(runs[3].label, "pid_2");
  EXPECT_EQ(runs[3].name, "PID 2");
  std::ostringstream csv;
  write_comparison_csv(csv, runs);
  EXPECT_NE(csv.str().find("pid_2.theta_deg"), std::string::npos);
  EXPECT_EQ(csv.str().find("PID"), std::string::npos) << "CSV columns keep machine names";
}

TEST(CompareColours, AFileWithoutColoursGivesThemInOrder) {
  const Scenario s = load_preset("compare-step");  // written before colours existed
  EXPECT_TRUE(s.compare_colours.empty());
  EXPECT_EQ(compare_colours_of(s), (std::vector<int>{0, 1, 2}));
  Scenario none;
  EXPECT_TRUE(compare_colours_of(none).empty());
}

TEST(CompareColours, AreSavedWithEachEntryAndReadBack) {
  Scenario s = load_preset("compare-step");
  s.compare_colours = {0, 3, 1};  // what is left after taking out entries of colours 1 and 2
  validate(s, "test");
  const nlohmann::json doc = scenario_to_json(s);
  ASSERT_EQ(doc["compare"].size(), 3u);
  EXPECT_EQ(doc["compare"][0]["colour"], 0);
  EXPECT_EQ(doc["compare"][1]["colour"], 3);
  EXPECT_EQ(doc["compare"][2]["colour"], 1);
  const Scenario back = scenario_from_json(doc, "round trip");
  EXPECT_EQ(back.compare_colours, s.compare_colours);
  EXPECT_EQ(back, s);
  // The colour is the list's: it does not reach the controller.
  EXPECT_EQ(back.compare[1], s.compare[1]);
}

std::string refusal(const nlohmann::json& doc) {
  try {
    scenario_from_json(doc, "t.json");
  } catch (const ScenarioError& e) {
    return e.key() + ": " + e.reason();
  }
  return "accepted";
}

TEST(CompareColours, ABadColourIsRefusedNamingItsEntry) {
  const nlohmann::json base = scenario_to_json(load_preset("compare-step"));
  nlohmann::json doc = base;
  doc["compare"][0]["colour"] = 0;
  doc["compare"][1]["colour"] = 1;
  doc["compare"][2]["colour"] = 1;
  EXPECT_EQ(refusal(doc).rfind("compare[2].colour: colour 1 is compare[1]'s already", 0), 0u)
      << refusal(doc);
  doc["compare"][2]["colour"] = 4;
  EXPECT_EQ(refusal(doc).rfind("compare[2].colour: ", 0), 0u) << refusal(doc);
  doc["compare"][2]["colour"] = "red";
  EXPECT_EQ(refusal(doc).rfind("compare[2].colour: ", 0), 0u) << refusal(doc);
  doc["compare"][2].erase("colour");
  EXPECT_EQ(refusal(doc).rfind("compare[2].colour: missing", 0), 0u) << refusal(doc);
  doc = base;
  doc["compare"][1]["colour"] = 2;
  EXPECT_EQ(refusal(doc).rfind("compare[1].colour: give every compare entry a colour", 0), 0u)
      << refusal(doc);
  doc = base;
  for (std::size_t i = 0; i < doc["compare"].size(); ++i) {
    doc["compare"][i]["colour"] = 3 - static_cast<int>(i);  // any order, each its own
  }
  EXPECT_EQ(refusal(doc), "accepted");
}

TEST(CompareColours, AnAddedControllerTakesTheLowestFreeColour) {
  EXPECT_EQ(free_compare_colour({}), 0);
  EXPECT_EQ(free_compare_colour({0, 1}), 2);
  EXPECT_EQ(free_compare_colour({0, 2, 3}), 1);  // the removed entry's colour, free again
  EXPECT_EQ(free_compare_colour({3, 0}), 1);
}

}  // namespace
}  // namespace smarm
