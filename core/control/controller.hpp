// The controller interface: a block from (time, measured θ, ω, reference) to a voltage
// command, with its own continuous state and, where its law has corners or modes, its own
// switching functions. The simulator saturates the command to the actuator's limits and
// tells the controller by how much (for anti-windup). docs/model.md §4.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "core/control/controller_settings.hpp"

namespace smarm {

struct ControllerInput {
  double t_s = 0.0;
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
  double theta_ref_rad = 0.0;         ///< NaN when the run has no reference.
  double theta_ref_rate_rad_s = 0.0;  ///< NaN when the run has no reference.
};

enum class Saturation { none, low, high };

/// A law's command and state derivatives differentiated at fixed modes, for the solver's
/// Jacobian (docs/model.md §4.7): with respect to θ (rad), ω (rad/s), the law's own states
/// and the saturation excess u − V (V), which the simulator chains through the actuator.
struct ControllerPartials {
  static constexpr int kMaxStates = 4;
  double du_dtheta = 0.0;  ///< V/rad
  double du_domega = 0.0;  ///< V s/rad
  std::array<double, kMaxStates> du_dx{};
  std::array<double, kMaxStates> ddx_dtheta{};                      ///< ∂ẋ_i/∂θ
  std::array<double, kMaxStates> ddx_domega{};                      ///< ∂ẋ_i/∂ω
  std::array<double, kMaxStates> ddx_dexcess{};                     ///< ∂ẋ_i/∂(u − V)
  std::array<std::array<double, kMaxStates>, kMaxStates> ddx_dx{};  ///< [i][j]: ∂ẋ_i/∂x_j
};

class Controller {
 public:
  virtual ~Controller() = default;

  /// Number of continuous states (their names are the kind's `states`).
  virtual int state_size() const = 0;
  virtual void initial_state(std::span<double> x) const = 0;
  /// Voltage command before saturation, V.
  virtual double command_V(const ControllerInput& in, std::span<const double> x) const = 0;
  /// State derivatives. `excess_V` is the command minus the applied voltage: zero unless the
  /// command is beyond a limit.
  virtual void derivatives(const ControllerInput& in, std::span<const double> x, double excess_V,
                           std::span<double> dx) const = 0;
  /// Whether partials() gives the law's derivatives; without them the solver forms its
  /// Jacobian by differences.
  virtual bool has_partials() const { return false; }
  /// The derivatives of command_V() and derivatives() at (in, x, excess_V) with the present
  /// modes (docs/model.md §4.7); `out` starts zeroed.
  virtual void partials(const ControllerInput& /*in*/, std::span<const double> /*x*/,
                        double /*excess_V*/, ControllerPartials& /*out*/) const {}
  /// Next time after t_s at which the command itself (not through θ) is discontinuous.
  virtual std::optional<double> next_breakpoint(double /*t_s*/) const { return std::nullopt; }

  /// Sets the state so that the command at `in` is `V_now`: a bumpless switch to this
  /// controller. A controller without state cannot, and starts from its law.
  virtual void bumpless(const ControllerInput& in, double V_now, std::span<double> x) const;

  /// Switching functions of the law itself (its corners and modes), which the simulator
  /// locates like the plant's (docs/model.md §6).
  virtual int num_roots() const { return 0; }
  virtual void roots(const ControllerInput& /*in*/, std::span<const double> /*x*/,
                     double /*excess_V*/, std::span<double> /*g*/) const {}
  /// Some crossed (+1 up, −1 down, 0 not): updates the law's modes.
  virtual void on_roots(std::span<const int> /*crossed*/, const ControllerInput& /*in*/,
                        std::span<const double> /*x*/, double /*excess_V*/) {}
  /// Chooses the law's modes from the state and the saturation (at the start, after a
  /// restart or a change of saturation).
  virtual void settle(const ControllerInput& /*in*/, std::span<const double> /*x*/,
                      double /*excess_V*/) {}

  /// New parameters of the same kind and actuator, from the next evaluation on (checked by
  /// the caller).
  virtual void set_parameters(const ControllerSettings& c, const ActuatorSettings& a) = 0;
};

}  // namespace smarm
