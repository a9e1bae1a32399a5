#include "core/control/adaptive_controller.hpp"

namespace smarm {

AdaptiveController::AdaptiveController(const ControllerSettings& c, const ActuatorSettings& a) {
  set_parameters(c, a);
}

void AdaptiveController::set_parameters(const ControllerSettings& c, const ActuatorSettings& a) {
  K_ = c["K"];
  alpha_ = c["alpha"];
  Gamma_ = c["Gamma"];
  anti_windup_ = c.flag("anti_windup");
  projection_ = c.flag("projection");
  actuator_ = a;
  if (!projection_) held_ = Held::no;
}

double AdaptiveController::filtered_error(const ControllerInput& in) const {
  const double e = in.theta_ref_rad - in.theta_rad;  // eq. (14)
  const double e_rate = in.theta_ref_rate_rad_s - in.omega_rad_s;
  return e_rate + alpha_ * e;  // eq. (15)
}

double AdaptiveController::command_V(const ControllerInput& in, std::span<const double> x) const {
  return x[0] + K_ * filtered_error(in);  // eq. (20)
}

void AdaptiveController::derivatives(const ControllerInput& in, std::span<const double> /*x*/,
                                     double excess_V, std::span<double> dx) const {
  if (held_ != Held::no) {
    dx[0] = 0.0;  // projected: β̂ stays at the limit while r pushes it out
    return;
  }
  dx[0] = filtered_error(in) / Gamma_;  // eq. (21)
  if (anti_windup_) dx[0] -= excess_V / actuator_.anti_windup_time_s;
}

void AdaptiveController::partials(const ControllerInput& /*in*/, std::span<const double> /*x*/,
                                  double /*excess_V*/, ControllerPartials& out) const {
  // u = β̂ + K (ė + α e) with e = θ_d − θ, ė = θ̇_d − ω (eq. 14, 15, 20).
  out.du_dtheta = -K_ * alpha_;
  out.du_domega = -K_;
  out.du_dx[0] = 1.0;
  if (held_ != Held::no) return;  // projected: β̂ holds
  // dβ̂/dt = r/Γ [− (u − V)/T_t] (eq. 21, §4.1).
  out.ddx_dtheta[0] = -alpha_ / Gamma_;
  out.ddx_domega[0] = -1.0 / Gamma_;
  if (anti_windup_) out.ddx_dexcess[0] = -1.0 / actuator_.anti_windup_time_s;
}

void AdaptiveController::bumpless(const ControllerInput& in, double V_now,
                                  std::span<double> x) const {
  x[0] = V_now - K_ * filtered_error(in);  // u = β̂ + K r = V_now
}

void AdaptiveController::roots(const ControllerInput& in, std::span<const double> x,
                               double /*excess_V*/, std::span<double> g) const {
  g[0] = g[1] = g[2] = 1.0;
  if (!projection_) return;
  if (held_ == Held::no) {
    g[0] = x[0] - actuator_.v_max_V;
    g[1] = x[0] - actuator_.v_min_V;
  } else {
    g[2] = filtered_error(in);  // the drive of β̂ turns back
  }
}

void AdaptiveController::on_roots(std::span<const int> crossed, const ControllerInput& in,
                                  std::span<const double> /*x*/, double /*excess_V*/) {
  if (!projection_) return;
  const double r = filtered_error(in);
  if (held_ == Held::no) {
    if (crossed[0] > 0 && r > 0.0) held_ = Held::high;
    if (crossed[1] < 0 && r < 0.0) held_ = Held::low;
  } else if (crossed[2] != 0) {
    const bool released = held_ == Held::high ? crossed[2] < 0 : crossed[2] > 0;
    if (released) held_ = Held::no;
  }
}

void AdaptiveController::settle(const ControllerInput& in, std::span<const double> x,
                                double /*excess_V*/) {
  held_ = Held::no;
  if (!projection_) return;
  const double r = filtered_error(in);
  if (x[0] >= actuator_.v_max_V && r > 0.0) held_ = Held::high;
  if (x[0] <= actuator_.v_min_V && r < 0.0) held_ = Held::low;
}

}  // namespace smarm
