// Sliding-mode control on the surface s = ė + λ e (docs/model.md §4.3):
//   u = u_eq + k sat(s/φ),
// with a boundary layer φ against chattering (sat is linear inside |s| ≤ φ, ±1 outside; φ → 0
// is the discontinuous law) and u_eq a holding voltage. Its one state is the bumpless
// transfer offset b (u gains + b, db/dt = −b/T_b): 0 from rest, so the law is the plain one;
// after a switch into it, b takes up the difference to the voltage applied then and fades.
#pragma once

#include "core/control/controller.hpp"

namespace smarm {

class SlidingModeController final : public Controller {
 public:
  SlidingModeController(const ControllerSettings& c, const ActuatorSettings& a);

  int state_size() const override { return 1; }
  void initial_state(std::span<double> x) const override { x[0] = 0.0; }
  double command_V(const ControllerInput& in, std::span<const double> x) const override;
  void derivatives(const ControllerInput& in, std::span<const double> x, double excess_V,
                   std::span<double> dx) const override;
  bool has_partials() const override { return true; }
  void partials(const ControllerInput& in, std::span<const double> x, double excess_V,
                ControllerPartials& out) const override;
  /// b = V_now − (u_eq + k sat(s/φ)): the first command is the voltage applied now.
  void bumpless(const ControllerInput& in, double V_now, std::span<double> x) const override;
  int num_roots() const override { return 2; }
  /// The corners of sat(s/φ): s = ±φ.
  void roots(const ControllerInput& in, std::span<const double> x, double excess_V,
             std::span<double> g) const override;
  void set_parameters(const ControllerSettings& c, const ActuatorSettings& a) override;

  /// s = ė + λ e, rad/s.
  double surface(const ControllerInput& in) const;

 private:
  double lambda_ = 1.0;
  double k_ = 5.0;
  double phi_ = 0.1;
  double u_eq_ = 2.5;
  double transfer_s_ = 2.0;
};

}  // namespace smarm
