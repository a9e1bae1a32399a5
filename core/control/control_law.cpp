#include "core/control/control_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/base/units.hpp"

namespace smarm {
namespace {

constexpr double kDeg = units::kDegPerRad;

const Equation kSaturation = {"",
                              "V = clamp(u, V_min, V_max)",
                              {"V", "u", "V_min", "V_max"},
                              "the actuator: the excess u − V drives any anti-windup"};
const Equation kError = {"(14)",
                         "e = θ_d − θ,   ė = dθ_d/dt − ω",
                         {"e", "θ_d", "θ", "ė", "dθ_d/dt", "ω"},
                         "θ in radians inside the law: gains are per radian"};

EquationGroup adaptive(const ControllerSettings& c) {
  std::vector<Equation> eqs = {
      kError,
      {"(15)", "r = ė + α e", {"r", "ė", "α", "e"}, "the filtered tracking error"},
      {"(20)", "u = β̂ + K r", {"u", "β̂", "K", "r"}, ""},
  };
  if (c.flag("anti_windup")) {
    eqs.push_back({"(21)",
                   "dβ̂/dt = Γ⁻¹ r − (u − V)/T_t",
                   {"β̂", "Γ", "r", "u", "V", "T_t"},
                   "with back-calculation anti-windup"});
  } else {
    eqs.push_back({"(21)", "dβ̂/dt = Γ⁻¹ r", {"β̂", "Γ", "r"}, "the paper's update law"});
  }
  if (c.flag("projection")) {
    eqs.push_back({"",
                   "dβ̂/dt = 0 while β̂ = V_max and r > 0, or β̂ = V_min and r < 0",
                   {"β̂", "V_max", "V_min", "r"},
                   "projection: β̂ stays within what the actuator can apply"});
  }
  eqs.push_back(kSaturation);
  return {"Adaptive controller", "§4.1, eq. 14–21", std::move(eqs)};
}

EquationGroup pid(const ControllerSettings& c) {
  std::vector<Equation> eqs = {
      {"", "e = θ_d − θ", {"e", "θ_d", "θ"}, "θ in radians inside the law: gains are per radian"},
      {"", "u = K_p e + I + D", {"u", "K_p", "e", "I", "D"}, ""},
  };
  switch (static_cast<int>(c["anti_windup"])) {
    case 1:
      eqs.push_back({"",
                     "dI/dt = K_i e − (u − V)/T_t",
                     {"I", "K_i", "e", "u", "V", "T_t"},
                     "back-calculation anti-windup"});
      break;
    case 2:
      eqs.push_back({"",
                     "dI/dt = K_i e,   held while u is beyond a limit and K_i e pushes on",
                     {"I", "K_i", "e", "u"},
                     "clamping anti-windup: the hold lasts until e turns back"});
      break;
    default:
      eqs.push_back({"", "dI/dt = K_i e", {"I", "K_i", "e"}, "no anti-windup"});
  }
  eqs.push_back({"",
                 "D = K_d (m − x_f)/T_f,   dx_f/dt = (m − x_f)/T_f",
                 {"D", "K_d", "m", "x_f", "T_f"},
                 "the derivative, filtered by a first-order lag"});
  if (c.flag("derivative_on_measurement")) {
    eqs.push_back({"", "m = −θ", {"m", "θ"}, "derivative on the measurement: no kick at a step"});
  } else {
    eqs.push_back({"", "m = e", {"m", "e"}, "derivative on the error"});
  }
  eqs.push_back(kSaturation);
  return {"PID controller", "§4.2", std::move(eqs)};
}

EquationGroup sliding_mode(const ControllerSettings&) {
  return {"Sliding-mode controller",
          "§4.3",
          {
              kError,
              {"", "s = ė + λ e", {"s", "ė", "λ", "e"}, "the sliding surface"},
              {"",
               "u = u_eq + k sat(s/φ) + b",
               {"u", "u_eq", "k", "sat(s/φ)", "b"},
               "sat(x) = clamp(x, −1, 1): linear inside the boundary layer |s| ≤ φ"},
              {"", "db/dt = −b/T_b", {"b", "T_b"}, "the bumpless transfer offset fades"},
              kSaturation,
          }};
}

EquationGroup open_loop(const ControllerSettings&) {
  return {"Open loop",
          "§4.4",
          {
              {"", "u = program(t)", {"u", "t"}, "the voltage program, whatever the arm does"},
              kSaturation,
          }};
}

}  // namespace

EquationGroup control_equations(const ControllerSettings& c) {
  if (c.type == "adaptive") return adaptive(c);
  if (c.type == "pid") return pid(c);
  if (c.type == "sliding_mode") return sliding_mode(c);
  if (c.type == "open_loop") return open_loop(c);
  throw std::invalid_argument("no law to show for controller type '" + c.type + "'");
}

std::vector<std::string_view> control_state_symbols(std::string_view type) {
  if (type == "adaptive") return {"β̂"};
  if (type == "pid") return {"I", "x_f"};
  if (type == "sliding_mode") return {"b"};
  return {};
}

std::vector<LawQuantity> law_quantities(const ControllerSettings& c, const ControllerInput& in,
                                        std::span<const double> x) {
  // Without a reference the inputs' θ_d is NaN, and so is every error: nothing that looks
  // like a number.
  const double e = in.theta_ref_rad - in.theta_rad;
  const double e_rate = in.theta_ref_rate_rad_s - in.omega_rad_s;
  const LawQuantity ref_rate = {"dθ_d/dt", "deg/s", "rate of the reference",
                                in.theta_ref_rate_rad_s * kDeg};
  const LawQuantity error_rate = {"ė", "deg/s", "rate of the error", e_rate * kDeg};
  if (c.type == "adaptive") {
    return {ref_rate,
            error_rate,
            {"r", "rad/s", "filtered tracking error, ė + α e", e_rate + c["alpha"] * e}};
  }
  if (c.type == "pid") {
    const double m = c.flag("derivative_on_measurement") ? -in.theta_rad : e;
    const double x_f = x.size() > 1 ? x[1] : std::nan("");
    return {{"m", "rad", "what the derivative acts on", m},
            {"D", "V", "filtered derivative term", c["Kd"] * (m - x_f) / c["Tf_s"]}};
  }
  if (c.type == "sliding_mode") {
    const double s = e_rate + c["lambda"] * e;
    return {ref_rate,
            error_rate,
            {"s", "rad/s", "sliding surface, ė + λ e", s},
            {"sat(s/φ)", "", "saturated surface, clamp(s/φ, −1, 1)",
             std::isnan(s) ? s : std::clamp(s / c["phi"], -1.0, 1.0)}};
  }
  return {};
}

}  // namespace smarm
