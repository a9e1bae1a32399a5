// The quantities inside each law that Help ▸ Model shows (docs/model.md §4.6), against the
// law's formulas by hand, and against the controller's own command: the law's terms put
// together give the voltage the controller asks for.
#include "core/control/control_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/base/units.hpp"
#include "core/control/controller_registry.hpp"

namespace smarm {
namespace {

std::map<std::string, double> by_symbol(const std::vector<LawQuantity>& qs) {
  std::map<std::string, double> out;
  for (const LawQuantity& q : qs) out[std::string(q.symbol)] = q.value;
  return out;
}

// θ = 0.1 rad rising at 0.05 rad/s; θ_d = 0.3 rad rising at 0.02 rad/s: e = 0.2 rad,
// ė = −0.03 rad/s.
ControllerInput an_input() {
  ControllerInput in;
  in.t_s = 5.0;
  in.theta_rad = 0.1;
  in.omega_rad_s = 0.05;
  in.theta_ref_rad = 0.3;
  in.theta_ref_rate_rad_s = 0.02;
  return in;
}

double command(const ControllerSettings& c, const ControllerInput& in, std::vector<double> state) {
  return make_controller(c, ActuatorSettings{})->command_V(in, state);
}

TEST(ControlLaw, AdaptiveFilteredErrorIsEquation15) {
  const ControllerSettings c = default_controller_settings("adaptive");  // K 10, α 2
  const std::vector<double> x = {1.5};                                   // β̂, V
  const auto q = by_symbol(law_quantities(c, an_input(), x));
  EXPECT_NEAR(q.at("dθ_d/dt"), 0.02 * units::kDegPerRad, 1e-12);
  EXPECT_NEAR(q.at("ė"), -0.03 * units::kDegPerRad, 1e-12);
  EXPECT_NEAR(q.at("r"), -0.03 + 2.0 * 0.2, 1e-15);  // 0.37 rad/s
  // u = β̂ + K r (eq. 20) is the controller's command: 1.5 + 3.7 V.
  EXPECT_NEAR(command(c, an_input(), x), 1.5 + 10.0 * q.at("r"), 1e-12);
}

TEST(ControlLaw, PidDerivativeIsTheFilteredLag) {
  ControllerSettings c = default_controller_settings("pid");  // Kp 20, Kd 12, Tf 0.05
  const std::vector<double> x = {0.4, -0.12};                 // I (V), x_f (rad)
  auto q = by_symbol(law_quantities(c, an_input(), x));
  EXPECT_EQ(q.at("m"), -0.1);                                  // on the measurement: −θ
  EXPECT_NEAR(q.at("D"), 12.0 * (-0.1 + 0.12) / 0.05, 1e-12);  // 4.8 V
  EXPECT_NEAR(command(c, an_input(), x), 20.0 * 0.2 + 0.4 + q.at("D"), 1e-12);
  c.set("derivative_on_measurement", 0.0);
  q = by_symbol(law_quantities(c, an_input(), x));
  EXPECT_NEAR(q.at("m"), 0.2, 1e-15);  // on the error
  EXPECT_NEAR(command(c, an_input(), x), 20.0 * 0.2 + 0.4 + q.at("D"), 1e-12);
}

TEST(ControlLaw, SlidingSurfaceAndItsSaturation) {
  ControllerSettings c = default_controller_settings("sliding_mode");  // λ 1, k 5, φ 0.1, u_eq 2.5
  const std::vector<double> x = {-0.3};                                // b, V
  auto q = by_symbol(law_quantities(c, an_input(), x));
  EXPECT_NEAR(q.at("s"), -0.03 + 0.2, 1e-15);  // 0.17 rad/s: outside the layer
  EXPECT_EQ(q.at("sat(s/φ)"), 1.0);
  EXPECT_NEAR(command(c, an_input(), x), 2.5 + 5.0 * 1.0 - 0.3, 1e-12);
  c.set("phi", 0.5);  // inside the layer: linear
  q = by_symbol(law_quantities(c, an_input(), x));
  EXPECT_NEAR(q.at("sat(s/φ)"), 0.34, 1e-15);
  EXPECT_NEAR(command(c, an_input(), x), 2.5 + 5.0 * 0.34 - 0.3, 1e-12);
}

TEST(ControlLaw, WithoutAReferenceTheErrorsAreNotNumbers) {
  ControllerInput in = an_input();
  in.theta_ref_rad = std::nan("");
  in.theta_ref_rate_rad_s = std::nan("");
  for (const char* type : {"adaptive", "sliding_mode"}) {
    for (const LawQuantity& q :
         law_quantities(default_controller_settings(type), in, std::vector<double>{0.0})) {
      EXPECT_TRUE(std::isnan(q.value)) << type << " " << q.symbol;
    }
  }
  EXPECT_TRUE(law_quantities(default_controller_settings("open_loop"), in, {}).empty());
}

TEST(ControlLaw, TheTextFollowsTheSettings) {
  auto texts = [](const ControllerSettings& c) {
    std::string all;
    for (const Equation& e : control_equations(c).equations) all += e.text + "\n";
    return all;
  };
  ControllerSettings a = default_controller_settings("adaptive");
  EXPECT_EQ(texts(a).find("T_t"), std::string::npos);  // the paper's: no anti-windup
  a.set("anti_windup", 1.0);
  EXPECT_NE(texts(a).find("dβ̂/dt = Γ⁻¹ r − (u − V)/T_t"), std::string::npos);
  ControllerSettings p = default_controller_settings("pid");
  EXPECT_NE(texts(p).find("m = −θ"), std::string::npos);
  EXPECT_NE(texts(p).find("K_i e − (u − V)/T_t"), std::string::npos);  // back-calculation
  p.set("derivative_on_measurement", 0.0);
  p.set("anti_windup", 0.0);
  EXPECT_NE(texts(p).find("m = e"), std::string::npos);
  EXPECT_NE(texts(p).find("dI/dt = K_i e\n"), std::string::npos);
  for (const ControllerKind& k : controller_kinds()) {
    EXPECT_NE(texts(default_controller_settings(k.type)).find("V = clamp(u, V_min, V_max)"),
              std::string::npos)
        << k.type;
  }
}

}  // namespace
}  // namespace smarm
