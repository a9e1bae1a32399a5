// What a scenario says about the controller and the actuator, as data (docs/model.md §4):
// the controller's type, names its kind in the registry (core/controller_registry.hpp), and
// its parameters are values by key, checked against that kind's table.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "core/signal.hpp"

namespace smarm {

/// The actuator between the controller and the wire: the voltage it can apply, and the
/// tracking time of a back-calculation anti-windup (whichever controller uses one).
struct ActuatorSettings {
  double v_min_V = 0.0;             ///< Lower voltage limit (the wire heats the same either way).
  double v_max_V = 10.0;            ///< Upper voltage limit.
  double anti_windup_time_s = 0.1;  ///< Back-calculation tracking time T_t.
  bool operator==(const ActuatorSettings&) const = default;
};

struct ControllerSettings {
  std::string type = "adaptive";
  /// Every parameter of the kind, by key (numbers; flags are 0 or 1; a choice is its index).
  std::map<std::string, double, std::less<>> params;
  SignalSpec voltage;  ///< The program of an open-loop controller, V.

  /// The value of a parameter; throws std::out_of_range naming it when the kind has none.
  double operator[](std::string_view key) const;
  bool flag(std::string_view key) const { return (*this)[key] != 0.0; }
  void set(std::string_view key, double value) { params[std::string(key)] = value; }
  bool operator==(const ControllerSettings&) const = default;
};

}  // namespace smarm
