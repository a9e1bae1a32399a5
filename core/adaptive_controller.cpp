#include "core/adaptive_controller.hpp"

namespace smarm {

double AdaptiveController::filtered_error(const ControllerInput& in) const {
  const double e = in.theta_ref_rad - in.theta_rad;  // eq. (14)
  const double e_rate = in.theta_ref_rate_rad_s - in.omega_rad_s;
  return e_rate + parameters().alpha * e;  // eq. (15)
}

double AdaptiveController::command_V(const ControllerInput& in, std::span<const double> x) const {
  return x[0] + parameters().K * filtered_error(in);  // eq. (20)
}

void AdaptiveController::derivatives(const ControllerInput& in, std::span<const double> /*x*/,
                                     double excess_V, std::span<double> dx) const {
  const ControllerParameters& p = parameters();
  dx[0] = filtered_error(in) / p.Gamma;  // eq. (21)
  if (p.anti_windup) dx[0] -= excess_V / p.anti_windup_time_s;
}

}  // namespace smarm
