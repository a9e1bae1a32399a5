#include "core/control/sliding_mode_controller.hpp"

#include <algorithm>

namespace smarm {

SlidingModeController::SlidingModeController(const ControllerSettings& c,
                                             const ActuatorSettings& a) {
  set_parameters(c, a);
}

void SlidingModeController::set_parameters(const ControllerSettings& c,
                                           const ActuatorSettings& /*a*/) {
  lambda_ = c["lambda"];
  k_ = c["k_V"];
  phi_ = c["phi"];
  u_eq_ = c["u_eq_V"];
  transfer_s_ = c["transfer_s"];
}

double SlidingModeController::surface(const ControllerInput& in) const {
  const double e = in.theta_ref_rad - in.theta_rad;
  return (in.theta_ref_rate_rad_s - in.omega_rad_s) + lambda_ * e;
}

double SlidingModeController::command_V(const ControllerInput& in,
                                        std::span<const double> x) const {
  return u_eq_ + k_ * std::clamp(surface(in) / phi_, -1.0, 1.0) + x[0];
}

void SlidingModeController::derivatives(const ControllerInput& /*in*/, std::span<const double> x,
                                        double /*excess_V*/, std::span<double> dx) const {
  dx[0] = -x[0] / transfer_s_;
}

void SlidingModeController::bumpless(const ControllerInput& in, double V_now,
                                     std::span<double> x) const {
  x[0] = 0.0;
  x[0] = V_now - command_V(in, x);
}

void SlidingModeController::roots(const ControllerInput& in, std::span<const double> /*x*/,
                                  double /*excess_V*/, std::span<double> g) const {
  const double s = surface(in);
  g[0] = s - phi_;
  g[1] = s + phi_;
}

}  // namespace smarm
