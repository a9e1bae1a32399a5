// Each controller kind's law as Help ▸ Model shows it (docs/model.md §4): its equations as
// data (the one text of them outside the docs), the symbols of its states, and the
// quantities inside the law at an instant (r, s, D …) that no sample logs. A test holds
// every kind of the registry to having a law here, and every symbol to docs/model.md.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "core/base/equation.hpp"
#include "core/control/controller.hpp"
#include "core/control/controller_settings.hpp"

namespace smarm {

/// The law of `c.type` under its settings (anti-windup, projection, what the derivative acts
/// on choose the text), then the actuator's saturation V = clamp(u, V_min, V_max). Throws
/// std::invalid_argument for a type without a law.
EquationGroup control_equations(const ControllerSettings& c);

/// The symbols of the kind's states, in the order of its `states` (β̂ for beta_hat …);
/// empty for a type without states or without a law.
std::vector<std::string_view> control_state_symbols(std::string_view type);

/// One quantity inside a law: its symbol as the law writes it, unit, meaning and value.
struct LawQuantity {
  std::string_view symbol;
  std::string_view unit;
  std::string_view description;
  double value = 0.0;
};

/// The law's inner quantities at `in` with the controller state `x` (the kind's states, in
/// order): the reference's rate dθ_d/dt and ė (deg/s), and r (adaptive), m and D (pid), s and
/// sat(s/φ) (sliding mode), in docs/model.md §4's units. Without a reference they are NaN.
/// Empty for open loop.
std::vector<LawQuantity> law_quantities(const ControllerSettings& c, const ControllerInput& in,
                                        std::span<const double> x);

}  // namespace smarm
