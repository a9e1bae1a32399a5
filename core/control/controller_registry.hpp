// The kinds of controller, as one table (docs/model.md §4, docs/architecture.md): each row
// gives the type name, a label, a short name, whether it needs a reference, its parameters
// as data (key, symbol, unit, range, scale, default, tooltip), the names of its states (logged
// as CSV columns), and a factory. Scenario reading and writing, validation, --set and --grid keys,
// equality, the workbench's controls and undo all follow it. A new controller is its own
// core/NAME_controller.{hpp,cpp} and one row in controller_registry.cpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/control/controller.hpp"
#include "core/control/controller_settings.hpp"

namespace smarm {

enum class ParamKind {
  number,  ///< A real number in [min, max] (min excluded when min_exclusive).
  flag,    ///< true or false (JSON booleans; stored as 1 or 0).
  choice,  ///< One of `choices` (JSON strings; stored as the index).
};

struct ControllerParam {
  std::string_view key;  ///< Scenario key, e.g. "K".
  std::string_view symbol;
  std::string_view unit;
  std::string_view tooltip;
  ParamKind kind = ParamKind::number;
  double default_value = 0.0;
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;
  bool log_scale = false;   ///< Sliders move logarithmically.
  double slider_min = 0.0;  ///< The range a slider offers (within [min, max]).
  double slider_max = 0.0;
  int decimals = 2;
  std::vector<std::string_view> choices;
};

struct ControllerKind {
  std::string_view type;   ///< The scenario's controller.type: "adaptive", "open_loop", …
  std::string_view label;  ///< For the controller menu: "Adaptive (paper §3)".
  /// What a comparison calls a run of it, where an audience reads it: "Adaptive", "PID".
  std::string_view name;
  bool needs_reference = true;
  bool has_program = false;  ///< Runs a voltage program (open loop).
  std::vector<ControllerParam> params;
  std::vector<std::string_view> states;  ///< CSV columns of the controller's state.
  std::vector<std::string_view> state_units;
  std::unique_ptr<Controller> (*make)(const ControllerSettings& c, const ActuatorSettings& a);

  const ControllerParam* param(std::string_view key) const;
  /// "K, alpha, Gamma, anti_windup, projection": for messages.
  std::string param_list() const;
};

/// Every kind, in menu order.
const std::vector<ControllerKind>& controller_kinds();
/// The kind of a type name, or nullptr.
const ControllerKind* find_controller_kind(std::string_view type);
/// Whether some kind has a state of that name (a CSV column of the controller's state).
bool is_controller_state_name(std::string_view name);
/// The type names in menu order, "adaptive, …, open_loop".
std::string controller_type_list();

/// A short description of the settings: the type and its first `max_numbers` numeric
/// parameters by symbol, "adaptive: K 10, α 2, Γ 0.2" ("open_loop" alone).
std::string summary(const ControllerSettings& c, std::size_t max_numbers = 3);

/// What is wrong with the settings (unknown type or parameter, a value out of range), or
/// nothing. `key` of the result is the parameter's scenario key.
struct SettingsError {
  std::string key;
  std::string message;
};
std::optional<SettingsError> check(const ControllerSettings& c);
std::optional<SettingsError> check(const ActuatorSettings& a);

/// A controller for the settings (checked first: throws std::invalid_argument).
std::unique_ptr<Controller> make_controller(const ControllerSettings& c, const ActuatorSettings& a);

}  // namespace smarm
