#include "core/adaptive_controller.hpp"

namespace smarm {

double AdaptiveController::filtered_error(const ControllerInput& in) const {
  const double e = in.theta_ref_rad - in.theta_rad;               // eq. (14)
  const double e_rate = in.theta_ref_rate_rad_s - in.omega_rad_s;
  return e_rate + parameters().alpha * e;                         // eq. (15)
}

double AdaptiveController::command_V(const ControllerInput& in, std::span<const double> x) const {
  return x[0] + parameters().K * filtered_error(in);  // eq. (20)
}

void AdaptiveController::derivatives(const ControllerInput& in, std::span<const double> /*x*/,
                                     bool frozen, std::span<double> dx) const {
  dx[0] = frozen ? 0.0 : filtered_error(in) / parameters().Gamma;  // eq. (21)
}

double AdaptiveController::windup_drive(const ControllerInput& in,
                                        std::span<const double> /*x*/) const {
  return filtered_error(in);
}

}  // namespace smarm
