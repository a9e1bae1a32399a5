// The paper's adaptive controller (§3, eq. 14–21; docs/model.md §4):
//   e = θ_d − θ,  r = ė + α e,  u = β̂ + K r,  dβ̂/dt = Γ⁻¹ r.
// With anti-windup on, β̂ is also pulled back by the saturation excess (back-calculation):
//   dβ̂/dt = Γ⁻¹ r − (u − V) / T_t,  T_t = anti_windup_time_s.
#pragma once

#include "core/controller.hpp"

namespace smarm {

class AdaptiveController final : public Controller {
 public:
  explicit AdaptiveController(const ControllerParameters& p) : Controller(p) {}

  std::string_view name() const override { return "adaptive"; }
  int state_size() const override { return 1; }
  void initial_state(std::span<double> x) const override { x[0] = 0.0; }
  double command_V(const ControllerInput& in, std::span<const double> x) const override;
  void derivatives(const ControllerInput& in, std::span<const double> x, double excess_V,
                   std::span<double> dx) const override;
  double beta_hat(std::span<const double> x) const override { return x[0]; }

  /// Filtered tracking error r = ė + α e, rad/s (eq. 15).
  double filtered_error(const ControllerInput& in) const;
};

}  // namespace smarm
