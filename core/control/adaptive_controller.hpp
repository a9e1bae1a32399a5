// The paper's adaptive controller (§3, eq. 14–21; docs/model.md §4):
//   e = θ_d − θ,  r = ė + α e,  u = β̂ + K r,  dβ̂/dt = Γ⁻¹ r.
// Options: anti-windup by back-calculation, dβ̂/dt = Γ⁻¹ r − (u − V)/T_t; and a projection
// that holds β̂ inside the actuator's [V_min, V_max] while r pushes it out.
#pragma once

#include "core/control/controller.hpp"

namespace smarm {

class AdaptiveController final : public Controller {
 public:
  AdaptiveController(const ControllerSettings& c, const ActuatorSettings& a);

  int state_size() const override { return 1; }
  void initial_state(std::span<double> x) const override { x[0] = 0.0; }
  double command_V(const ControllerInput& in, std::span<const double> x) const override;
  void derivatives(const ControllerInput& in, std::span<const double> x, double excess_V,
                   std::span<double> dx) const override;
  bool has_partials() const override { return true; }
  void partials(const ControllerInput& in, std::span<const double> x, double excess_V,
                ControllerPartials& out) const override;
  void bumpless(const ControllerInput& in, double V_now, std::span<double> x) const override;
  int num_roots() const override { return 3; }
  void roots(const ControllerInput& in, std::span<const double> x, double excess_V,
             std::span<double> g) const override;
  void on_roots(std::span<const int> crossed, const ControllerInput& in, std::span<const double> x,
                double excess_V) override;
  void settle(const ControllerInput& in, std::span<const double> x, double excess_V) override;
  void set_parameters(const ControllerSettings& c, const ActuatorSettings& a) override;

  /// Filtered tracking error r = ė + α e, rad/s (eq. 15).
  double filtered_error(const ControllerInput& in) const;

 private:
  enum class Held { no, high, low };  ///< The projection holds β̂ at a limit.
  double K_ = 10.0;
  double alpha_ = 2.0;
  double Gamma_ = 0.2;
  bool anti_windup_ = false;
  bool projection_ = false;
  ActuatorSettings actuator_;
  Held held_ = Held::no;
};

}  // namespace smarm
