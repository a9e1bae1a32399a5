// The controller interface: a block from (time, measured θ, ω, reference) to a voltage
// command, with its own continuous state. The simulator saturates the command to
// [v_min_V, v_max_V] and tells the controller by how much (for anti-windup).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "core/parameters.hpp"

namespace smarm {

struct ControllerInput {
  double t_s = 0.0;
  double theta_rad = 0.0;
  double omega_rad_s = 0.0;
  double theta_ref_rad = 0.0;         ///< NaN when the run has no reference.
  double theta_ref_rate_rad_s = 0.0;  ///< NaN when the run has no reference.
};

enum class Saturation { none, low, high };

class Controller {
 public:
  virtual ~Controller() = default;

  virtual std::string_view name() const = 0;
  /// Number of continuous states (β̂ for the adaptive controller).
  virtual int state_size() const = 0;
  virtual void initial_state(std::span<double> x) const = 0;
  /// Voltage command before saturation, V.
  virtual double command_V(const ControllerInput& in, std::span<const double> x) const = 0;
  /// State derivatives. `excess_V` is the command minus the applied voltage: zero unless
  /// the command is beyond a limit.
  virtual void derivatives(const ControllerInput& in, std::span<const double> x, double excess_V,
                           std::span<double> dx) const = 0;
  /// Next time after t_s at which the command itself (not through θ) is discontinuous.
  virtual std::optional<double> next_breakpoint(double /*t_s*/) const { return std::nullopt; }
  /// Value reported as β̂ in samples (NaN when the controller has no such state).
  virtual double beta_hat(std::span<const double> /*x*/) const;

  const ControllerParameters& parameters() const { return params_; }
  /// Gains and limits, effective from the next evaluation (validated by the caller).
  void set_parameters(const ControllerParameters& p) { params_ = p; }

 protected:
  explicit Controller(const ControllerParameters& p) : params_(p) {}

 private:
  ControllerParameters params_;
};

}  // namespace smarm
