// A parallel PID on e = θ_d − θ (docs/model.md §4.2):
//   u = K_p e + I + D,   dI/dt = K_i e [− (u − V)/T_t],   D = K_d (m − m_f)/T_f,
//   dm_f/dt = (m − m_f)/T_f,   m = −θ (derivative on measurement: a step gives no kick) or e.
// Anti-windup: back-calculation (the bracket, T_t from the actuator), clamping (I holds
// from when the command goes beyond a limit with e pushing it further, until e turns back),
// or none.
#pragma once

#include "core/control/controller.hpp"

namespace smarm {

class PidController final : public Controller {
 public:
  enum class AntiWindup { none = 0, back_calculation = 1, clamping = 2 };

  PidController(const ControllerSettings& c, const ActuatorSettings& a);

  int state_size() const override { return 2; }  // integral_V, filter_rad
  void initial_state(std::span<double> x) const override;
  double command_V(const ControllerInput& in, std::span<const double> x) const override;
  void derivatives(const ControllerInput& in, std::span<const double> x, double excess_V,
                   std::span<double> dx) const override;
  bool has_partials() const override { return true; }
  void partials(const ControllerInput& in, std::span<const double> x, double excess_V,
                ControllerPartials& out) const override;
  void bumpless(const ControllerInput& in, double V_now, std::span<double> x) const override;
  int num_roots() const override { return 1; }
  void roots(const ControllerInput& in, std::span<const double> x, double excess_V,
             std::span<double> g) const override;
  void on_roots(std::span<const int> crossed, const ControllerInput& in, std::span<const double> x,
                double excess_V) override;
  void settle(const ControllerInput& in, std::span<const double> x, double excess_V) override;
  void set_parameters(const ControllerSettings& c, const ActuatorSettings& a) override;

 private:
  double error(const ControllerInput& in) const { return in.theta_ref_rad - in.theta_rad; }
  double measured(const ControllerInput& in) const;  ///< m: what the derivative acts on
  /// +1 or −1: the limit beyond which integrating e would push the command; 0: none.
  double clamp_direction(double e, double excess_V) const;

  double Kp_ = 0.0;
  double Ki_ = 0.0;
  double Kd_ = 0.0;
  double Tf_ = 0.05;
  bool on_measurement_ = true;
  AntiWindup anti_windup_ = AntiWindup::back_calculation;
  ActuatorSettings actuator_;
  double held_ = 0.0;  ///< Clamping: the integral holds, against this limit (+1 high, −1 low).
};

}  // namespace smarm
