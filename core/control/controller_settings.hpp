// What a scenario says about the controller and the actuator, as data (docs/model.md §4):
// the controller's type, names its kind in the registry (core/control/controller_registry.hpp), and
// its parameters are values by key, checked against that kind's table.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

#include "core/control/signal.hpp"

namespace smarm {

/// The controller a scenario has when it names none: the paper's (docs/model.md §4).
inline constexpr std::string_view kDefaultControllerKind = "adaptive";

/// The most states a controller may have (each is logged in a Sample; the registry refuses a
/// kind with more).
inline constexpr std::size_t kMaxControllerStates = 4;

/// The actuator between the controller and the wire: the voltage it can apply, and the
/// tracking time of a back-calculation anti-windup (whichever controller uses one).
struct ActuatorSettings {
  double v_min_V = 0.0;             ///< Lower voltage limit (the wire heats the same either way).
  double v_max_V = 10.0;            ///< Upper voltage limit.
  double anti_windup_time_s = 0.1;  ///< Back-calculation tracking time T_t.
  bool operator==(const ActuatorSettings&) const = default;
};

struct ControllerSettings {
  std::string type{kDefaultControllerKind};
  /// Every parameter of the kind, by key (numbers; flags are 0 or 1; a choice is its index).
  std::map<std::string, double, std::less<>> params;
  SignalSpec voltage;  ///< The program of an open-loop controller, V.

  /// The value of a parameter; throws std::out_of_range naming it when the kind has none.
  double operator[](std::string_view key) const;
  bool flag(std::string_view key) const { return (*this)[key] != 0.0; }
  void set(std::string_view key, double value) { params[std::string(key)] = value; }
  bool operator==(const ControllerSettings&) const = default;
};

/// The settings of a kind with every parameter at its default (the kind's row in
/// core/control/controller_registry.cpp); throws std::invalid_argument for an unknown kind.
ControllerSettings default_controller_settings(std::string_view type);

}  // namespace smarm
