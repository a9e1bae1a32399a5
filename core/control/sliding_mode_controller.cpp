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

void SlidingModeController::partials(const ControllerInput& in, std::span<const double> /*x*/,
                                     double /*excess_V*/, ControllerPartials& out) const {
  // u = u_eq + k sat(s/φ) + b, s = ė + λ e (§4.3): sat is linear inside the layer, flat
  // outside it (its corners are events, so a mode lies on one side).
  const double s = surface(in) / phi_;
  const double slope = s > -1.0 && s < 1.0 ? k_ / phi_ : 0.0;
  out.du_dtheta = -slope * lambda_;
  out.du_domega = -slope;
  out.du_dx[0] = 1.0;
  out.ddx_dx[0][0] = -1.0 / transfer_s_;  // db/dt = −b/T_b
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
