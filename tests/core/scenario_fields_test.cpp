// The descriptions of the scenario's sections (core/scenario/scenario_fields.hpp): each lists
// every member of its struct and every key the writer writes, and every field it lists is
// compared, written under its key and read back.
#include "core/scenario/scenario_fields.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/scenario/presets.hpp"
#include "tests/core/scenario_field_changes.hpp"

namespace smarm {
namespace {

using nlohmann::json;
using testing::every_field_change;

// The number of members of an aggregate, counted without the description: the most
// initializers `T{…}` takes (each converts to whatever member it meets).
struct AnyMember {
  template <class T>
  operator T() const;  // only ever named in unevaluated code
};

template <class T, std::size_t... I>
constexpr bool takes_initializers(std::index_sequence<I...>) {
  return requires { T{(void(I), AnyMember{})...}; };
}

template <class T, std::size_t N = 0>
constexpr std::size_t member_count() {
  if constexpr (takes_initializers<T>(std::make_index_sequence<N + 1>{})) {
    return member_count<T, N + 1>();
  } else {
    return N;
  }
}

template <class Section>
std::vector<std::string> described_keys() {
  std::vector<std::string> keys;
  Fields<Section>::visit([&](const auto& field) { keys.emplace_back(field.key); });
  return keys;
}

std::set<std::string> keys_of(const json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

// What a file may contain about a scenario beyond the top level's own fields.
const std::set<std::string> kSections = {"plant",     "controller", "actuator",
                                         "reference", "solver",     "compare"};
// Members of Scenario written inside one of those sections: compare_colours, as each compare
// entry's "colour".
constexpr std::size_t kInsideSections = 1;

TEST(ScenarioFields, TheMemberCountSeesEveryMember) {
  // Known by hand, so that the counts below mean something.
  struct ThreeMembers {
    double a;
    std::string b;
    std::vector<int> c;
  };
  EXPECT_EQ(member_count<ThreeMembers>(), 3u);
  EXPECT_EQ(member_count<ActuatorSettings>(), 3u);
}

template <class Section>
void expect_section_described(const json& written) {
  const std::vector<std::string> keys = described_keys<Section>();
  const std::set<std::string> unique(keys.begin(), keys.end());
  EXPECT_EQ(unique.size(), keys.size()) << Fields<Section>::key << " lists a key twice";
  // A member added to the struct but not to its description fails here.
  EXPECT_EQ(keys.size(), member_count<Section>()) << Fields<Section>::key;
  EXPECT_EQ(unique, keys_of(written)) << Fields<Section>::key;
}

TEST(ScenarioFields, EachDescriptionListsEveryMemberAndEveryKeyWritten) {
  const json doc = scenario_to_json(load_preset("compare-step"));  // one with every section
  expect_section_described<PlantParameters>(doc.at("plant"));
  expect_section_described<ActuatorSettings>(doc.at("actuator"));
  expect_section_described<SolverSettings>(doc.at("solver"));

  std::set<std::string> top;
  for (const std::string& key : described_keys<Scenario>()) top.insert(key);
  EXPECT_EQ(top.size() + kSections.size() + kInsideSections, member_count<Scenario>());
  top.insert(kSections.begin(), kSections.end());
  EXPECT_EQ(top, keys_of(doc));
}

TEST(ScenarioFields, ChangingAnyOneFieldMakesTheScenarioDiffer) {
  for (const Scenario& base : {Scenario{}, load_preset("compare-tracking")}) {
    const auto changes = every_field_change(base);
    ASSERT_EQ(changes.size(), member_count<Scenario>() - kSections.size() - kInsideSections +
                                  member_count<PlantParameters>() +
                                  member_count<ActuatorSettings>() +
                                  member_count<SolverSettings>());
    for (const auto& c : changes) {
      ASSERT_NO_THROW(validate(c.changed, c.dotted())) << "the test's change is not valid";
      EXPECT_FALSE(c.changed == base) << c.dotted();
      EXPECT_TRUE(c.changed == Scenario(c.changed)) << c.dotted();
    }
  }
}

TEST(ScenarioFields, AnyOneFieldIsWrittenUnderItsKeyAndReadBack) {
  for (const Scenario& base : {Scenario{}, load_preset("paper-hysteresis")}) {
    const json base_doc = scenario_to_json(base);
    for (const auto& c : every_field_change(base)) {
      const json doc = scenario_to_json(c.changed);
      const json& section = c.section.empty() ? doc : doc.at(c.section);
      const json& was = c.section.empty() ? base_doc : base_doc.at(c.section);
      EXPECT_NE(section.at(c.key), was.at(c.key)) << c.dotted();
      const Scenario back = scenario_from_json(json::parse(doc.dump()), "round trip");
      EXPECT_TRUE(back == c.changed) << c.dotted();
    }
  }
}

TEST(ScenarioFields, EveryKeyIsInTheModelPage) {
  std::ifstream in(SMARM_DOCS_DIR "/model.md");
  ASSERT_TRUE(in) << "cannot read docs/model.md";
  std::stringstream text;
  text << in.rdbuf();
  for (const auto& c : every_field_change(Scenario{})) {
    EXPECT_NE(text.str().find("`" + c.key + "`"), std::string::npos) << c.dotted();
  }
}

// The rules as docs/model.md §7 states them, each at its edge: inside is kept, just outside
// refused with the field's key.
TEST(ScenarioFields, EachRuleHoldsAtItsEdges) {
  struct Edge {
    const char* key;
    double inside;
    double outside;
  };
  const Edge edges[] = {
      {"duration_s", 1e6, 1e6 * (1 + 1e-15)},
      {"duration_s", 1e-300, 0.0},
      {"output_rate_hz", 0.01, 0.0},
      {"output_rate_hz", 10000.0, 10000.0 * (1 + 1e-15)},
      {"metrics_from_s", 0.0, -1e-300},
      {"solver.rtol", 1e-12, 1e-12 * (1 - 1e-15)},
      {"solver.rtol", 0.1, 0.1 * (1 + 1e-15)},
      {"solver.atol", 1.0, 1.0 + 1e-15},
      {"solver.atol", 1e-300, 0.0},
      {"solver.max_step_s", 1e300, 0.0},
      {"solver.switch_hysteresis", 1e-15, 1e-15 * (1 - 1e-15)},
      {"solver.switch_hysteresis", 1e-3, 1e-3 * (1 + 1e-15)},
      {"solver.step_growth", 1.0 + 1e-15, 1.0},
      {"solver.step_growth", 10.0, 10.0 + 1e-14},
  };
  for (const Edge& e : edges) {
    auto with = [&](double v) {
      json doc = {{"output_rate_hz", 1.0}};  // 1e6 s of samples stay below the 2e7 allowed
      apply_override(doc, std::string(e.key) + "=" + json(v).dump());
      return doc;
    };
    EXPECT_NO_THROW(scenario_from_json(with(e.inside), "t")) << e.key << " = " << e.inside;
    try {
      scenario_from_json(with(e.outside), "t");
      ADD_FAILURE() << e.key << " = " << e.outside << " is kept";
    } catch (const ScenarioError& err) {
      EXPECT_EQ(err.key(), e.key) << err.what();
    }
  }
  Scenario s;
  s.solver.max_steps = 0;  // a file cannot say 0.5, but 0 it can
  EXPECT_THROW(validate(s, "t"), ScenarioError);
  s.solver.max_steps = 1;
  EXPECT_NO_THROW(validate(s, "t"));
}

}  // namespace
}  // namespace smarm
