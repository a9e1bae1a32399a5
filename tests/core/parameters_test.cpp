// Parameters: defaults against docs/model.md §2, and validate() against every rule it names.
#include "core/model/parameters.hpp"
#include "core/control/controller_registry.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace smarm {
namespace {

bool names(const std::vector<ParameterError>& errors, const std::string& field) {
  for (const auto& e : errors) {
    if (e.field == field) return true;
  }
  return false;
}

TEST(Parameters, DefaultsAreTheSpecTable) {
  const PlantParameters p;
  EXPECT_DOUBLE_EQ(p.E_M_Pa, 28e9);
  EXPECT_DOUBLE_EQ(p.E_A_Pa, 75e9);
  EXPECT_DOUBLE_EQ(p.A_s_C, 88.0);
  EXPECT_DOUBLE_EQ(p.A_f_C, 98.0);
  EXPECT_DOUBLE_EQ(p.M_s_C, 72.0);
  EXPECT_DOUBLE_EQ(p.M_f_C, 62.0);
  EXPECT_DOUBLE_EQ(p.C_A_Pa_per_K, 10e6);
  EXPECT_DOUBLE_EQ(p.C_M_Pa_per_K, 10e6);
  EXPECT_DOUBLE_EQ(p.T_amb_C, 25.0);
  EXPECT_DOUBLE_EQ(p.wire_area_m2, 4.9e-8);
  EXPECT_DOUBLE_EQ(p.wire_surface_m2, 290.45e-6);
  EXPECT_DOUBLE_EQ(p.c_p_J_per_kgK, 320.0);
  EXPECT_DOUBLE_EQ(p.wire_mass_per_length_kg_per_m, 6.8e-4);
  EXPECT_DOUBLE_EQ(p.wire_resistance_ohm_per_m, 20.0);
  EXPECT_DOUBLE_EQ(p.wire_length_m, 0.37);
  EXPECT_DOUBLE_EQ(p.eps_L, 0.023);
  EXPECT_DOUBLE_EQ(p.h0_W_per_m2K, 20.0);
  EXPECT_DOUBLE_EQ(p.h2_W_per_m2K3, 0.001);
  EXPECT_DOUBLE_EQ(p.Theta_Pa_per_K, -0.055e6);
  EXPECT_DOUBLE_EQ(p.latent_heat_J_per_m3, 0.06183 / 1e-9);  // 0.06183 J/mm³
  EXPECT_DOUBLE_EQ(p.coupler_radius_m, 7.5e-3);
  EXPECT_NEAR(p.k_s_Nm_per_rad, 0.10313, 1e-5);  // 0.0018 N m per degree
  EXPECT_DOUBLE_EQ(p.b_s_Nms_per_rad, 0.5);
  EXPECT_DOUBLE_EQ(p.c_Nms_per_rad, 0.1);
  EXPECT_DOUBLE_EQ(p.link_mass_kg, 0.015);
  EXPECT_DOUBLE_EQ(p.link_length_m, 0.150);
  EXPECT_DOUBLE_EQ(p.gravity_m_per_s2, 9.81);
  EXPECT_DOUBLE_EQ(p.theta_min_rad, 0.0);
  EXPECT_NEAR(p.theta_max_rad * 180.0 / std::numbers::pi, 85.0, 1e-12);
  EXPECT_FALSE(p.latent_heat);
  // Derived, as docs/model.md §2 lumps them.
  EXPECT_NEAR(p.wire_resistance_ohm(), 7.4, 1e-12);
  EXPECT_NEAR(p.wire_mass_kg(), 6.8e-4 * 0.37, 1e-15);
  EXPECT_NEAR(p.inertia_kgm2(), 0.015 * 0.15 * 0.15 / 3.0, 1e-15);
  EXPECT_NEAR(p.wire_surface_m2, std::numbers::pi * 0.25e-3 * 0.37, 1e-6);  // = π d l0

  // The paper's gains (§4) and the actuator's 0–10 V.
  const ControllerSettings c = default_controller_settings("adaptive");
  EXPECT_DOUBLE_EQ(c["K"], 10.0);
  EXPECT_DOUBLE_EQ(c["alpha"], 2.0);
  EXPECT_DOUBLE_EQ(c["Gamma"], 0.2);
  EXPECT_FALSE(c.flag("anti_windup"));
  EXPECT_FALSE(c.flag("projection"));
  const ActuatorSettings a;
  EXPECT_DOUBLE_EQ(a.v_min_V, 0.0);
  EXPECT_DOUBLE_EQ(a.v_max_V, 10.0);
}

TEST(Parameters, DefaultsAreValid) {
  EXPECT_TRUE(validate(PlantParameters{}).empty());
  for (const auto& kind : controller_kinds()) {
    EXPECT_FALSE(check(default_controller_settings(kind.type))) << kind.type;
  }
  EXPECT_FALSE(check(ActuatorSettings{}));
}

TEST(Parameters, RejectsTransformationTemperaturesOutOfOrder) {
  PlantParameters p;
  p.A_f_C = p.A_s_C;  // A_f ≤ A_s
  auto errors = validate(p);
  ASSERT_TRUE(names(errors, "plant.A_f_C"));
  EXPECT_NE(errors.front().message.find("A_s_C"), std::string::npos) << errors.front().message;

  p = {};
  p.M_s_C = 60.0;  // M_s ≤ M_f
  EXPECT_TRUE(names(validate(p), "plant.M_s_C"));
}

TEST(Parameters, RejectsNonPositiveGeometryMassAndResistance) {
  for (auto member : {&PlantParameters::wire_length_m, &PlantParameters::wire_area_m2,
                      &PlantParameters::wire_mass_per_length_kg_per_m,
                      &PlantParameters::wire_resistance_ohm_per_m, &PlantParameters::link_mass_kg,
                      &PlantParameters::link_length_m, &PlantParameters::coupler_radius_m}) {
    for (double bad : {0.0, -1.0}) {
      PlantParameters p;
      p.*member = bad;
      const auto errors = validate(p);
      ASSERT_EQ(errors.size(), 1u);
      EXPECT_NE(errors.front().message.find("positive"), std::string::npos);
    }
  }
}

TEST(Parameters, RejectsNaNInEveryField) {
  for (const auto& info : plant_parameter_table()) {
    PlantParameters p;
    p.*info.member = std::numeric_limits<double>::quiet_NaN();
    const auto errors = validate(p);
    EXPECT_TRUE(names(errors, "plant." + std::string(info.key))) << info.key;
  }
  for (const auto& kind : controller_kinds()) {
    for (const auto& param : kind.params) {
      ControllerSettings c = default_controller_settings(kind.type);
      c.set(param.key, std::numeric_limits<double>::quiet_NaN());
      const auto err = check(c);
      ASSERT_TRUE(err) << kind.type << "." << param.key;
      EXPECT_EQ(err->key, param.key);
    }
  }
}

TEST(Parameters, RejectsNegativeGainsAndZeroGamma) {
  auto refused = [](std::string_view type, std::string_view key, double v) {
    ControllerSettings c = default_controller_settings(type);
    c.set(key, v);
    const auto err = check(c);
    return err && err->key == key;
  };
  EXPECT_TRUE(refused("adaptive", "K", -1.0));
  EXPECT_TRUE(refused("adaptive", "alpha", -0.5));
  EXPECT_TRUE(refused("adaptive", "Gamma", 0.0));  // dβ̂/dt = Γ⁻¹ r
  EXPECT_TRUE(refused("sliding_mode", "k_V", -1.0));
  EXPECT_TRUE(refused("sliding_mode", "phi", 0.0));      // sat(s/φ)
  EXPECT_TRUE(refused("adaptive", "anti_windup", 0.5));  // a flag is 0 or 1
}

TEST(Parameters, RejectsVoltageLimitsOutOfOrder) {
  ActuatorSettings a;
  a.v_min_V = 10.0;
  a.v_max_V = 10.0;
  ASSERT_TRUE(check(a));
  EXPECT_EQ(check(a)->key, "v_max_V");
  a.v_min_V = 5.0;
  a.v_max_V = 2.0;
  EXPECT_EQ(check(a)->key, "v_max_V");
  a = {};
  a.anti_windup_time_s = 0.0;
  EXPECT_EQ(check(a)->key, "anti_windup_time_s");
}

// 1e308 °C is no ambient temperature: refused by validate() (so by a scenario, --set and the
// window's parameter editor alike), not left to overflow inside the solver.
TEST(Parameters, RefusesPhysicallyAbsurdValues) {
  PlantParameters p;
  p.T_amb_C = 1e308;
  auto errors = validate(p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors.front().field, "plant.T_amb_C");
  EXPECT_EQ(errors.front().message, "must be at most 1500 °C (got 1e+308)");
  p = {};
  p.wire_area_m2 = 1e-300;
  errors = validate(p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors.front().message, "must be at least 1e-12 m² (got 1e-300)");
  p = {};
  p.Theta_Pa_per_K = -1e300;
  errors = validate(p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors.front().message, "must be at least -1e+09 Pa/K (got -1e+300)");
  // A value that breaks its rule is told the rule only: one error for one value.
  p = {};
  p.wire_length_m = -1e300;
  errors = validate(p);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors.front().message, "must be positive (got -1e+300)");
}

// Each range is closed: at an end, no error names the value (an order between parameters
// still may: A_s at 1500 °C leaves no room for A_f); a step beyond it is refused, naming it.
// The spec's every default lies a decade or more inside (docs/model.md §2).
TEST(Parameters, EveryRangeIsClosedAndHoldsTheSpecsDefaultsWellInside) {
  const PlantParameters defaults;
  for (const auto& info : plant_parameter_table()) {
    const std::string key = "plant." + std::string(info.key);
    const double d = defaults.*info.member / info.to_si;
    ASSERT_LT(info.min, info.max) << key;
    if (std::isfinite(info.max) && info.max > 0.0) {
      EXPECT_LE(d * 10.0, info.max) << key;
    }
    if (info.min > 0.0) {
      EXPECT_GE(d, info.min * 10.0) << key;
    }
    if (std::isfinite(info.min) && info.min < 0.0) {
      EXPECT_GE(d * 10.0, info.min) << key;
    }
    for (const double edge : {info.min, info.max}) {
      if (!std::isfinite(edge)) continue;
      PlantParameters p;
      p.*info.member = edge * info.to_si;
      EXPECT_FALSE(names(validate(p), key)) << key << " = " << edge;
      const double beyond =
          std::nextafter(edge, edge == info.max ? HUGE_VAL : -HUGE_VAL) * info.to_si;
      p.*info.member = beyond;
      EXPECT_TRUE(names(validate(p), key)) << key << " = " << beyond;
    }
  }
}

// What the ranges accept, the solver integrates: the step preset with one parameter at an end
// of its range runs 2 s to a finite state.
TEST(Parameters, EveryEndOfEveryRangeIntegrates) {
  const Scenario step = load_preset("step");
  for (const auto& info : plant_parameter_table()) {
    for (const double edge : {info.min, info.max}) {
      if (!std::isfinite(edge)) continue;
      Scenario s = step;
      s.duration_s = 2.0;
      s.plant.*info.member = edge * info.to_si;
      // A_s at 1500 °C leaves A_f no room: an end that breaks an order is not a plant.
      if (!validate(s.plant).empty()) continue;
      const std::string what = std::string(info.key) + " = " + std::to_string(edge);
      std::vector<Sample> samples;
      ASSERT_NO_THROW(samples = Simulator(s).run_to_end()) << what;
      ASSERT_EQ(samples.size(), 201u) << what;
      EXPECT_TRUE(std::isfinite(samples.back().theta_deg)) << what;
      EXPECT_TRUE(std::isfinite(samples.back().temperature_C)) << what;
      EXPECT_TRUE(std::isfinite(samples.back().stress_MPa)) << what;
    }
  }
}

// docs/model.md §2 gives each range, in its "range" column, as the table has it.
TEST(Parameters, TheModelDocumentGivesEveryRange) {
  std::ifstream in(SMARM_DOCS_DIR "/model.md");
  ASSERT_TRUE(in) << "cannot read docs/model.md";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t section = text.find("## 2. Parameters");
  ASSERT_NE(section, std::string::npos);
  const std::size_t section_end = text.find("\n## 3.", section);
  // The numbers of a cell ("> −273.15 … 1500": −273.15 and 1500).
  auto numbers = [](const std::string& cell) {
    std::string ascii;  // "−" (U+2212) as "-"
    for (std::size_t i = 0; i < cell.size(); ++i) {
      const bool minus = cell.compare(i, 3, "−") == 0;
      ascii += minus ? '-' : cell[i];
      if (minus) i += 2;
    }
    std::vector<double> found;
    std::stringstream words(ascii);
    for (std::string w; words >> w;) {
      char* end = nullptr;
      const double v = std::strtod(w.c_str(), &end);
      if (end == w.c_str() + w.size()) found.push_back(v);
    }
    return found;
  };
  for (const auto& info : plant_parameter_table()) {
    const std::string cell = "| `" + std::string(info.key) + "` |";
    const std::size_t row = text.find(cell, section);
    ASSERT_TRUE(row != std::string::npos && row < section_end) << info.key;
    const std::size_t begin = text.rfind('\n', row) + 1;
    const std::string line = text.substr(begin, text.find('\n', row) - begin);
    // | symbol | key | unit | default | range | meaning |
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, '|');) cells.push_back(c);
    ASSERT_GE(cells.size(), 6u) << line;
    const std::string range = cells[5];
    const std::vector<double> given = numbers(range);
    for (const double bound : {info.min, info.max}) {
      if (std::isfinite(bound)) {
        EXPECT_NE(std::find(given.begin(), given.end(), bound), given.end())
            << info.key << ": the range column '" << range << "' lacks " << bound;
      }
    }
  }
}

TEST(Parameters, TableCoversEveryNumericFieldOnce) {
  // Every key is unique and ends in a unit (or is the dimensionless strain).
  std::set<std::string> keys;
  for (const auto& info : plant_parameter_table()) {
    EXPECT_TRUE(keys.insert(std::string(info.key)).second) << info.key;
    EXPECT_FALSE(info.unit.empty()) << info.key;
  }
  EXPECT_EQ(keys.size(), 32u);
}

}  // namespace
}  // namespace smarm
