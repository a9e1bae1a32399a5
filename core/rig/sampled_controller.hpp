// A scenario's controller run in discrete time against measured angles (docs/rig.md,
// "The controller on the rig"). In the Simulator the law's states are integrated with the
// plant in one ODE; on a rig the PC sees θ only at the samples, so between two samples the
// law's own ODE is integrated over the sample period with the measurement held (RK4, steps
// of at most 1 ms), and the rate ω that a law needs is estimated from θ by a first-order
// filtered difference:
//
//   ω̂_k = ω̂_{k−1} + Δt_k / (τ + Δt_k) · ((θ_k − θ_{k−1}) / Δt_k − ω̂_{k−1}),   ω̂_0 = 0.
//
// The command u_k = law(t_k, θ_k, ω̂_k, θ_d(t_k), x_k) is clamped to [V_lo, V_hi], the
// intersection of the scenario's actuator limits and the rig's [0, v_max].
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/control/controller.hpp"
#include "core/control/controller_settings.hpp"
#include "core/control/signal.hpp"

namespace smarm {

/// The filter's time constant τ of ω̂ unless told otherwise, s. Ten samples at 100 Hz: a
/// difference of two readings with 0.1° of noise is 14 °/s of noise in the rate, which the
/// adaptive law's gain turns into volts and its adaptation into drift (τ = 20 ms tracks 1.7°
/// RMS worse on the 20° step of docs/rig.md, τ = 0.1 s 0.5°); the arm's own motions take a
/// second or more, so the filter's 0.1 s of lag costs them little.
inline constexpr double kDefaultOmegaFilter_s = 0.1;
/// The longest step of the law's ODE between two samples, s.
inline constexpr double kSampledControllerStep_s = 1e-3;

class SampledController {
 public:
  /// The law of `c` under `a`, tracking `reference` (degrees; none: θ_d is NaN), with the
  /// command clamped to [max(a.v_min_V, 0), min(a.v_max_V, rig_v_max_V)]. Throws
  /// std::invalid_argument on settings check() refuses or an empty voltage range.
  SampledController(const ControllerSettings& c, const ActuatorSettings& a,
                    const std::optional<SignalSpec>& reference, double rig_v_max_V,
                    double omega_filter_s = kDefaultOmegaFilter_s);
  ~SampledController();
  SampledController(SampledController&&) noexcept;
  SampledController& operator=(SampledController&&) noexcept;

  /// What one sample gives.
  struct Step {
    double command_V = 0.0;      ///< The law's command before the clamp, V.
    double applied_V = 0.0;      ///< The command clamped: what is sent, V.
    double theta_ref_deg = 0.0;  ///< θ_d(t_k), deg (NaN without a reference).
    double omega_deg_s = 0.0;    ///< ω̂_k, deg/s.
  };
  /// The sample at t_s (after the previous one) with measured θ: advances the law's states
  /// from the previous sample to t_s, then gives the command. Throws std::invalid_argument
  /// when t_s does not increase or θ is not finite.
  Step sample(double t_s, double theta_deg);

  /// New settings of the law from the next sample on: the same type keeps its states, another
  /// starts bumplessly from the voltage applied last (Controller::bumpless). Throws
  /// std::invalid_argument on settings check() refuses.
  void set_controller(const ControllerSettings& c);

  /// The law's states now, in the order of its kind's `states`.
  const std::vector<double>& state() const { return x_; }
  double v_low_V() const { return v_lo_; }
  double v_high_V() const { return v_hi_; }

 private:
  ControllerInput input_at(double t_s) const;
  double clamp(double u) const;
  void advance_states(double t_to_s);

  ControllerSettings settings_;
  ActuatorSettings actuator_;
  std::unique_ptr<Controller> law_;
  std::optional<Signal> reference_;  ///< In radians.
  double v_lo_ = 0.0, v_hi_ = 0.0;
  double tau_s_ = kDefaultOmegaFilter_s;
  std::vector<double> x_;
  bool started_ = false;
  double t_s_ = 0.0;        ///< The last sample's time.
  double theta_rad_ = 0.0;  ///< The last sample's θ, held until the next.
  double omega_rad_s_ = 0.0;
  double last_applied_V_ = 0.0;
};

}  // namespace smarm
