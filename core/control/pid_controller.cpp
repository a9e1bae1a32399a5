#include "core/control/pid_controller.hpp"

namespace smarm {

PidController::PidController(const ControllerSettings& c, const ActuatorSettings& a) {
  set_parameters(c, a);
}

void PidController::set_parameters(const ControllerSettings& c, const ActuatorSettings& a) {
  Kp_ = c["Kp"];
  Ki_ = c["Ki"];
  Kd_ = c["Kd"];
  Tf_ = c["Tf_s"];
  on_measurement_ = c.flag("derivative_on_measurement");
  anti_windup_ = static_cast<AntiWindup>(static_cast<int>(c["anti_windup"]));
  actuator_ = a;
  if (anti_windup_ != AntiWindup::clamping) held_ = 0.0;
}

void PidController::initial_state(std::span<double> x) const {
  x[0] = 0.0;
  x[1] = 0.0;  // θ = 0 and e = 0 at the start of a run from rest: no derivative kick
}

double PidController::measured(const ControllerInput& in) const {
  return on_measurement_ ? -in.theta_rad : error(in);
}

double PidController::command_V(const ControllerInput& in, std::span<const double> x) const {
  const double D = Kd_ * (measured(in) - x[1]) / Tf_;  // the filtered derivative
  return Kp_ * error(in) + x[0] + D;
}

double PidController::clamp_direction(double e, double excess_V) const {
  // Beyond a limit, integrating e would push the command further beyond it.
  if (anti_windup_ != AntiWindup::clamping || excess_V == 0.0 || !(Ki_ * e * excess_V > 0.0))
    return 0.0;
  return excess_V > 0.0 ? 1.0 : -1.0;
}

void PidController::derivatives(const ControllerInput& in, std::span<const double> x,
                                double excess_V, std::span<double> dx) const {
  const double e = error(in);
  dx[0] = held_ != 0.0 ? 0.0 : Ki_ * e;
  if (anti_windup_ == AntiWindup::back_calculation)
    dx[0] -= excess_V / actuator_.anti_windup_time_s;
  dx[1] = (measured(in) - x[1]) / Tf_;
}

void PidController::partials(const ControllerInput& /*in*/, std::span<const double> /*x*/,
                             double /*excess_V*/, ControllerPartials& out) const {
  // u = K_p e + I + K_d (m − x_f)/T_f, m = −θ or e, e = θ_d − θ (§4.2).
  const double m_theta = -1.0;  // ∂m/∂θ either way
  out.du_dtheta = -Kp_ + Kd_ * m_theta / Tf_;
  out.du_dx[0] = 1.0;
  out.du_dx[1] = -Kd_ / Tf_;
  // dI/dt = K_i e [− (u − V)/T_t], 0 while clamped; dx_f/dt = (m − x_f)/T_f.
  if (held_ == 0.0) out.ddx_dtheta[0] = -Ki_;
  if (anti_windup_ == AntiWindup::back_calculation)
    out.ddx_dexcess[0] = -1.0 / actuator_.anti_windup_time_s;
  out.ddx_dtheta[1] = m_theta / Tf_;
  out.ddx_dx[1][1] = -1.0 / Tf_;
}

void PidController::bumpless(const ControllerInput& in, double V_now, std::span<double> x) const {
  x[1] = measured(in);             // no derivative term at the switch
  x[0] = V_now - Kp_ * error(in);  // the integral takes the rest
}

void PidController::roots(const ControllerInput& in, std::span<const double> /*x*/,
                          double /*excess_V*/, std::span<double> g) const {
  // While the integral holds, it resumes when e turns back.
  g[0] = held_ != 0.0 ? error(in) : 1.0;
}

void PidController::on_roots(std::span<const int> crossed, const ControllerInput& /*in*/,
                             std::span<const double> /*x*/, double /*excess_V*/) {
  if (crossed[0] != 0 && held_ != 0.0) held_ = 0.0;  // e has turned back
}

void PidController::settle(const ControllerInput& in, std::span<const double> /*x*/,
                           double excess_V) {
  // A new saturation starts the hold; the hold outlasts the saturation itself (released by e
  // turning back, not by the command coming inside the limit), or the integral and the limit
  // would chatter along the limit, switching the hold on and off at one instant.
  const double e = error(in);
  if (const double d = clamp_direction(e, excess_V); d != 0.0) {
    held_ = d;
  } else if (held_ != 0.0 && !(Ki_ * e * held_ > 0.0)) {
    held_ = 0.0;
  }
}

}  // namespace smarm
