#include "core/control/controller_registry.hpp"

#include <cmath>
#include <stdexcept>

#include "core/base/text.hpp"
#include "core/control/adaptive_controller.hpp"
#include "core/control/open_loop_controller.hpp"
#include "core/control/pid_controller.hpp"
#include "core/control/sliding_mode_controller.hpp"

namespace smarm {
namespace {

template <typename T>
std::unique_ptr<Controller> make(const ControllerSettings& c, const ActuatorSettings& a) {
  return std::make_unique<T>(c, a);
}

ControllerParam number(std::string_view key, std::string_view symbol, std::string_view unit,
                       std::string_view tooltip, double def, double min, double max,
                       double slider_min, double slider_max, bool log, int decimals,
                       bool min_exclusive = false) {
  ControllerParam p;
  p.key = key;
  p.symbol = symbol;
  p.unit = unit;
  p.tooltip = tooltip;
  p.default_value = def;
  p.min = min;
  p.max = max;
  p.min_exclusive = min_exclusive;
  p.slider_min = slider_min;
  p.slider_max = slider_max;
  p.log_scale = log;
  p.decimals = decimals;
  return p;
}

ControllerParam flag(std::string_view key, std::string_view label, std::string_view tooltip,
                     bool def) {
  ControllerParam p;
  p.key = key;
  p.symbol = label;
  p.tooltip = tooltip;
  p.kind = ParamKind::flag;
  p.default_value = def ? 1.0 : 0.0;
  p.max = 1.0;
  return p;
}

// One of a few named options (the PID's anti-windup), stored as the option's index.
ControllerParam choice(std::string_view key, std::string_view label, std::string_view tooltip,
                       std::vector<std::string_view> choices, int def) {
  ControllerParam p;
  p.key = key;
  p.symbol = label;
  p.tooltip = tooltip;
  p.kind = ParamKind::choice;
  p.choices = std::move(choices);
  p.default_value = def;
  p.max = static_cast<double>(p.choices.size() - 1);
  return p;
}

std::vector<ControllerKind> build_kinds() {
  std::vector<ControllerKind> kinds;
  kinds.push_back(
      {"adaptive",
       "Adaptive (paper §3)",
       "Adaptive",
       true,
       false,
       {number("K", "K", "V s/rad", "Gain on the filtered error r = ė + α e (u = β̂ + K r)", 10.0,
               0.0, 1e4, 0.1, 100.0, true, 2),
        number("alpha", "α", "1/s", "Filter gain in r = ė + α e", 2.0, 0.0, 1e3, 0.05, 20.0, true,
               2),
        number("Gamma", "Γ", "rad/V", "Adaptation gain: dβ̂/dt = r / Γ (smaller Γ adapts faster)",
               0.2, 0.0, 1e4, 0.01, 10.0, true, 3, true),
        flag("anti_windup", "Anti-windup (back-calculation)",
             "Bleeds the saturation excess out of β̂: dβ̂/dt = r/Γ − (u − V)/T_t; off in the paper",
             false),
        flag("projection", "Projection of β̂ onto the voltage limits",
             "Holds β̂ inside [V_min, V_max] while r pushes it out", false)},
       {"beta_hat"},
       {"V"},
       &make<AdaptiveController>});
  kinds.push_back(
      {"pid",
       "PID",
       "PID",
       true,
       false,
       {number("Kp", "K_p", "V/rad", "Proportional gain on e = θ_d − θ", 20.0, 0.0, 1e4, 0.1, 200.0,
               true, 2),
        number("Ki", "K_i", "V/(rad s)", "Integral gain", 4.0, 0.0, 1e4, 0.01, 100.0, true, 3),
        number("Kd", "K_d", "V s/rad", "Derivative gain (filtered)", 12.0, 0.0, 1e3, 0.001, 20.0,
               true, 3),
        number("Tf_s", "T_f", "s", "Time constant of the derivative's filter", 0.05, 1e-3, 10.0,
               0.001, 1.0, true, 3),
        flag("derivative_on_measurement", "Derivative on the measurement",
             "On −θ instead of e: a step of the reference gives no kick", true),
        choice("anti_windup", "Anti-windup",
               "Back-calculation: the integral bleeds the saturation excess with T_t; clamping: it "
               "holds from a saturation with e pushing further until e turns back",
               {"none", "back_calculation", "clamping"}, 1)},
       {"integral_V", "filter_rad"},
       {"V", "rad"},
       &make<PidController>});
  kinds.push_back(
      {"sliding_mode",
       "Sliding mode",
       "Sliding mode",
       true,
       false,
       {number("lambda", "λ", "1/s", "Surface s = ė + λ e", 1.0, 0.0, 1e3, 0.05, 20.0, true, 2,
               true),
        number("k_V", "k", "V", "Switching gain: u = u_eq + k sat(s/φ)", 5.0, 0.0, 100.0, 0.1, 20.0,
               true, 2),
        number("phi", "φ", "rad/s",
               "Boundary layer: sat is linear inside |s| ≤ φ; small φ is the discontinuous law "
               "and chatters",
               0.1, 1e-3, 100.0, 0.001, 10.0, true, 3),
        number("u_eq_V", "u_eq", "V", "Holding voltage", 2.5, -100.0, 100.0, 0.0, 10.0, false, 2),
        number("transfer_s", "T_b", "s",
               "Bumpless transfer: after a switch into this law, the difference to the voltage "
               "applied then fades with this time constant (no effect from rest)",
               2.0, 1e-3, 1e3, 0.01, 100.0, true, 2)},
       {"transfer_V"},
       {"V"},
       &make<SlidingModeController>});
  kinds.push_back({"open_loop",
                   "Open loop (voltage program)",
                   "Open loop",
                   false,
                   true,
                   {},
                   {},
                   {},
                   &make<OpenLoopController>});
  return kinds;
}

}  // namespace

const ControllerParam* ControllerKind::param(std::string_view key) const {
  for (const auto& p : params) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

std::string ControllerKind::param_list() const {
  std::string out;
  for (const auto& p : params) out += (out.empty() ? "" : ", ") + std::string(p.key);
  return out.empty() ? "none" : out;
}

const std::vector<ControllerKind>& controller_kinds() {
  static const std::vector<ControllerKind> kinds = [] {
    auto k = build_kinds();
    for (const auto& kind : k) {
      if (kind.states.size() > kMaxControllerStates ||
          kind.states.size() != kind.state_units.size())
        throw std::logic_error("controller kind " + std::string(kind.type) +
                               ": states and state_units must match, at most kMaxControllerStates");
    }
    return k;
  }();
  return kinds;
}

const ControllerKind* find_controller_kind(std::string_view type) {
  for (const auto& k : controller_kinds()) {
    if (k.type == type) return &k;
  }
  return nullptr;
}

bool is_controller_state_name(std::string_view name) {
  for (const auto& k : controller_kinds()) {
    for (const auto s : k.states) {
      if (s == name) return true;
    }
  }
  return false;
}

std::string controller_type_list() {
  std::string out;
  for (const auto& k : controller_kinds()) out += (out.empty() ? "" : ", ") + std::string(k.type);
  return out;
}

ControllerSettings default_controller_settings(std::string_view type) {
  const ControllerKind* kind = find_controller_kind(type);
  if (!kind) throw std::invalid_argument("unknown controller type " + std::string(type));
  ControllerSettings c;
  c.type = std::string(type);
  for (const auto& p : kind->params) c.params[std::string(p.key)] = p.default_value;
  return c;
}

std::string summary(const ControllerSettings& c, std::size_t max_numbers) {
  std::string out = c.type;
  const ControllerKind* kind = find_controller_kind(c.type);
  if (!kind) return out;
  std::size_t n = 0;
  for (const auto& p : kind->params) {
    const auto it = c.params.find(p.key);
    if (p.kind != ParamKind::number || it == c.params.end() || n == max_numbers) continue;
    out += (n++ ? ", " : ": ") + std::string(p.symbol) + " " + num(it->second);
  }
  return out;
}

std::optional<SettingsError> check(const ControllerSettings& c) {
  const ControllerKind* kind = find_controller_kind(c.type);
  if (!kind) {
    return SettingsError{
        "type", "unknown controller type '" + c.type + "' (known: " + controller_type_list() + ")"};
  }
  for (const auto& [key, value] : c.params) {
    if (!kind->param(key)) {
      return SettingsError{
          key, "unknown parameter of " + c.type + " (it takes " + kind->param_list() + ")"};
    }
  }
  for (const auto& p : kind->params) {
    const auto it = c.params.find(p.key);
    if (it == c.params.end()) return SettingsError{std::string(p.key), "missing"};
    const double v = it->second;
    if (!std::isfinite(v)) return SettingsError{std::string(p.key), "must be a finite number"};
    switch (p.kind) {
      case ParamKind::flag:
        if (v != 0.0 && v != 1.0) return SettingsError{std::string(p.key), "must be true or false"};
        break;
      case ParamKind::choice:
        if (v < 0.0 || v > p.max || v != std::floor(v))
          return SettingsError{std::string(p.key), "not one of the choices"};
        break;
      case ParamKind::number: {
        const bool low = p.min_exclusive ? !(v > p.min) : !(v >= p.min);
        if (low || v > p.max) {
          return SettingsError{std::string(p.key),
                               "must be in " + std::string(p.min_exclusive ? "(" : "[") +
                                   num(p.min) + ", " + num(p.max) + "] " + std::string(p.unit) +
                                   " (got " + num(v) + ")"};
        }
        break;
      }
    }
  }
  return std::nullopt;
}

std::optional<SettingsError> check(const ActuatorSettings& a) {
  for (auto [v, key] : {std::pair{a.v_min_V, "v_min_V"},
                        {a.v_max_V, "v_max_V"},
                        {a.anti_windup_time_s, "anti_windup_time_s"}}) {
    if (!std::isfinite(v)) return SettingsError{key, "must be a finite number"};
  }
  if (a.v_min_V < 0.0) {
    return SettingsError{"v_min_V",
                         "must not be negative (the wire heats the same with either "
                         "polarity; got " +
                             num(a.v_min_V) + " V)"};
  }
  if (a.v_min_V >= a.v_max_V) {
    return SettingsError{"v_max_V", "must be greater than actuator.v_min_V (" + num(a.v_min_V) +
                                        " V, got " + num(a.v_max_V) + " V)"};
  }
  if (!(a.anti_windup_time_s > 0.0)) {
    return SettingsError{"anti_windup_time_s",
                         "must be positive (got " + num(a.anti_windup_time_s) + " s)"};
  }
  return std::nullopt;
}

std::unique_ptr<Controller> make_controller(const ControllerSettings& c,
                                            const ActuatorSettings& a) {
  if (const auto err = check(c)) throw std::invalid_argument(err->key + ": " + err->message);
  return find_controller_kind(c.type)->make(c, a);
}

}  // namespace smarm
