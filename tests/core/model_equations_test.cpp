// The equations Help ▸ Model shows (docs/model.md §3.7, §4.6): their markup, and every
// symbol they use found in the parameter table, the sample's fields or the derived
// quantities, with the unit docs/model.md's tables give it (§2, §3.7, §4, §8, read here).
#include "core/model/model_equations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/control/control_law.hpp"
#include "core/control/controller_registry.hpp"
#include "core/model/plant_quantities.hpp"
#include "core/sim/model_readout.hpp"

namespace smarm {
namespace {

TEST(EquationMarkup, WritesSubscriptsAndEscapesHtml) {
  EXPECT_EQ(equation_html("T − T_amb"), "T − T<sub>amb</sub>");
  EXPECT_EQ(equation_html("ξ_M/2"), "ξ<sub>M</sub>/2");
  EXPECT_EQ(equation_html("x*_A = A_s(σ)"), "x*<sub>A</sub> = A<sub>s</sub>(σ)");
  EXPECT_EQ(equation_html("θ_min−θ, V_max"), "θ<sub>min</sub>−θ, V<sub>max</sub>");
  EXPECT_EQ(equation_html("b_s + c"), "b<sub>s</sub> + c");
  EXPECT_EQ(equation_html("ε_L²"), "ε<sub>L</sub>²");
  EXPECT_EQ(equation_html("a < b & c > d"), "a &lt; b &amp; c &gt; d");
  EXPECT_EQ(equation_html("a,   b"), "a,&nbsp;&nbsp; b");  // two formulas on one line
  // An underscore that subscripts nothing stays as it is.
  EXPECT_EQ(equation_html("_x a_ b_(c)"), "_x a_ b_(c)");
}

// symbol → unit of a docs/model.md table, from the rows between `from` and `to` whose
// first cell matches `first`; the symbol and unit are cells `symbol` and `unit`.
using Units = std::map<std::string, std::string>;

std::string model_page() {
  std::ifstream in(SMARM_DOCS_DIR "/model.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string section(const std::string& doc, const std::string& from, const std::string& to) {
  const std::size_t a = doc.find(from);
  const std::size_t b = doc.find(to, a);
  EXPECT_NE(a, std::string::npos) << "docs/model.md has no " << from;
  EXPECT_NE(b, std::string::npos) << "docs/model.md has no " << to << " after " << from;
  return a == std::string::npos || b == std::string::npos ? "" : doc.substr(a, b - a);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      const auto first = cell.find_first_not_of(' ');
      const auto last = cell.find_last_not_of(' ');
      out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

void add_rows(Units& units, const std::string& text, bool first_is_key, std::size_t symbol,
              std::size_t unit) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("| ")) continue;
    const auto c = cells(line);
    if (c.size() <= std::max(symbol, unit) || c[0].starts_with("---")) continue;
    if (first_is_key != c[0].starts_with("`")) continue;
    if (c[symbol].empty() || c[symbol] == "—" || c[symbol] == "symbol") continue;
    const auto [at, fresh] = units.emplace(c[symbol], c[unit]);
    EXPECT_TRUE(fresh || at->second == c[unit])
        << "docs/model.md gives " << c[symbol] << " two units: " << at->second << ", " << c[unit];
  }
}

// The plant's symbols: §2 (symbol, key, unit), §3.7 (symbol, unit), §8 (column, symbol, unit).
Units plant_units() {
  const std::string doc = model_page();
  Units u;
  add_rows(u, section(doc, "\n## 2. Parameters", "\n## 3."), false, 0, 2);
  add_rows(u, section(doc, "\n### 3.7", "\n## 4."), false, 0, 1);
  add_rows(u, section(doc, "\n## 8. Outputs", "\n## 9."), true, 1, 2);
  return u;
}

// The laws' symbols: the actuator's and each kind's parameter tables of §4.1–4.4 (key,
// symbol, unit), the states ("`beta_hat` (β̂, V)") and §4.6 (symbol, unit).
Units control_units() {
  const std::string doc = model_page();
  Units u;
  const std::string laws = section(doc, "\n## 4. Controllers", "\n### 4.5");
  add_rows(u, laws, true, 1, 2);
  const std::regex state("`([A-Za-z_]+)` \\(([^,()]+), ([^)]+)\\)");
  for (std::sregex_iterator it(laws.begin(), laws.end(), state), end; it != end; ++it) {
    u.emplace((*it)[2].str(), (*it)[3].str());
  }
  add_rows(u, section(doc, "\n### 4.6", "\n## 5."), false, 0, 1);
  return u;
}

// Every setting that changes the text of a law: each flag and choice at each of its values.
std::vector<ControllerSettings> law_variants() {
  std::vector<ControllerSettings> out;
  for (const ControllerKind& k : controller_kinds()) {
    out.push_back(default_controller_settings(k.type));
    for (const ControllerParam& p : k.params) {
      if (p.kind == ParamKind::number) continue;
      for (double v = 0.0; v <= p.max; v += 1.0) {
        ControllerSettings c = default_controller_settings(k.type);
        c.set(p.key, v);
        out.push_back(c);
      }
    }
  }
  return out;
}

std::vector<PlantParameters> plant_variants() {
  std::vector<PlantParameters> out;
  for (const BranchRule rule : kBranchRules) {
    for (const bool latent : {false, true}) {
      PlantParameters p;
      p.branch_rule = rule;
      p.latent_heat = latent;
      out.push_back(p);
    }
  }
  return out;
}

void expect_symbols_in_text(const EquationGroup& g) {
  for (const Equation& e : g.equations) {
    EXPECT_FALSE(e.symbols.empty()) << g.title << ": " << e.text;
    for (const std::string& s : e.symbols) {
      EXPECT_NE(e.text.find(s), std::string::npos)
          << g.title << ": \"" << e.text << "\" lists " << s << " but does not write it";
    }
  }
}

TEST(ModelEquations, EachEquationWritesEverySymbolItLists) {
  for (const PlantParameters& p : plant_variants()) {
    for (const EquationGroup& g : plant_equations(p)) expect_symbols_in_text(g);
  }
  for (const ControllerSettings& c : law_variants()) expect_symbols_in_text(control_equations(c));
}

TEST(ModelEquations, ThePlantsCoverEquationsOneToThirteenInTheOrderOfTheDocs) {
  std::string numbers;
  for (const EquationGroup& g : plant_equations(PlantParameters{})) {
    for (const Equation& e : g.equations) numbers += e.number;
  }
  EXPECT_EQ(numbers, "(1)(2)(6)(6)(7)(8)(9)(10)(11)(12)(13)");
}

Sample a_sample(std::string_view type) {
  Sample x;
  x.t_s = 12.0;
  x.theta_deg = 20.0;
  x.theta_ref_deg = 30.0;
  x.temperature_C = 90.0;
  x.martensite = 0.6;
  x.stress_MPa = 200.0;
  x.voltage_V = 3.0;
  const ControllerKind* kind = find_controller_kind(type);
  x.controller_kind = static_cast<int>(kind - controller_kinds().data());
  for (std::size_t i = 0; i < kind->states.size(); ++i) x.controller_state[i] = 0.5;
  return x;
}

TEST(ModelEquations, EveryPlantSymbolHasAValueAndTheDocsUnit) {
  const Units units = plant_units();
  for (const PlantParameters& p : plant_variants()) {
    Scenario s;
    s.plant = p;
    const ModelReadout r = model_readout(s, a_sample(s.controller.type), PhaseMemory{});
    for (const EquationGroup& g : r.plant) {
      for (const Equation& e : g.equations) {
        for (const std::string& symbol : e.symbols) {
          const Quantity* q = r.plant_symbol(symbol);
          ASSERT_NE(q, nullptr) << g.title << ": " << symbol << " has no value";
          const auto doc = units.find(symbol);
          ASSERT_NE(doc, units.end()) << symbol << " is in no table of docs/model.md §2, §3.7, §8";
          EXPECT_EQ(q->unit, doc->second) << symbol;
          // ±∞ is a value (a take-over point that cannot be reached); NaN is none.
          EXPECT_FALSE(std::isnan(q->value)) << symbol << " at a sample with every value";
        }
      }
    }
  }
}

TEST(ModelEquations, EveryLawSymbolHasAValueAndTheDocsUnit) {
  const Units plant = plant_units();
  const Units control = control_units();
  for (const ControllerSettings& c : law_variants()) {
    Scenario s;
    s.controller = c;
    const ModelReadout r = model_readout(s, a_sample(c.type), PhaseMemory{});
    for (const Equation& e : r.control.equations) {
      for (const std::string& symbol : e.symbols) {
        const Quantity* q = r.control_symbol(symbol);
        ASSERT_NE(q, nullptr) << c.type << ": " << symbol << " has no value";
        const Units& table = control.contains(symbol) ? control : plant;
        ASSERT_TRUE(table.contains(symbol))
            << c.type << ": " << symbol << " is in no table of docs/model.md";
        EXPECT_EQ(q->unit, table.at(symbol)) << c.type << ": " << symbol;
        EXPECT_FALSE(std::isnan(q->value)) << c.type << ": " << symbol;
      }
    }
  }
}

TEST(ModelEquations, TheDerivedTableOfTheDocsIsTheCoresTable) {
  const std::string text = section(model_page(), "\n### 3.7", "\n## 4.");
  std::istringstream in(text);
  std::vector<std::pair<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    const auto c = cells(line);
    if (!line.starts_with("| ") || c.size() < 3 || c[0] == "symbol" || c[0].starts_with("---"))
      continue;
    rows.emplace_back(c[0], c[1]);
  }
  const auto table = plant_quantity_table();
  ASSERT_EQ(rows.size(), table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(rows[i].first, table[i].symbol) << "row " << i;
    EXPECT_EQ(rows[i].second, table[i].unit) << table[i].symbol;
  }
}

TEST(ModelEquations, EveryKindHasALawAndASymbolForEachState) {
  for (const ControllerKind& k : controller_kinds()) {
    EXPECT_NO_THROW(control_equations(default_controller_settings(k.type))) << k.type;
    EXPECT_EQ(control_state_symbols(k.type).size(), k.states.size()) << k.type;
  }
  ControllerSettings unknown;
  unknown.type = "bang_bang";
  EXPECT_THROW(control_equations(unknown), std::invalid_argument);
}

TEST(ModelEquations, AtATimeAnotherLawRanItsStatesAreNotShown) {
  Scenario s;
  s.controller = default_controller_settings("pid");
  const ModelReadout r = model_readout(s, a_sample("adaptive"), PhaseMemory{});
  EXPECT_TRUE(r.other_law_at_sample);
  ASSERT_NE(r.control_symbol("I"), nullptr);
  EXPECT_TRUE(std::isnan(r.control_symbol("I")->value));  // the sample holds β̂, not I
  const ModelReadout own = model_readout(s, a_sample("pid"), PhaseMemory{});
  EXPECT_FALSE(own.other_law_at_sample);
  EXPECT_EQ(own.control_symbol("I")->value, 0.5);
}

TEST(ModelEquations, ALawsSymbolsComeFirstInItsEquations) {
  // r is the filtered error in the adaptive law and the coupler radius in eq. (13).
  Scenario s;
  const ModelReadout r = model_readout(s, a_sample("adaptive"), PhaseMemory{});
  EXPECT_EQ(r.control_symbol("r")->unit, "rad/s");
  EXPECT_EQ(r.plant_symbol("r")->unit, "m");
  EXPECT_EQ(r.plant_symbol("r")->value, 0.0075);
  EXPECT_EQ(r.control_symbol("θ")->value, 20.0);  // the sample's, through the plant's list
}

}  // namespace
}  // namespace smarm
