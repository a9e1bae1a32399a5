// Parameters: defaults against docs/model.md §2, and validate() against every rule it names.
#include "core/model/parameters.hpp"
#include "core/control/controller_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>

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
