#include "core/controller.hpp"

#include <limits>

namespace smarm {

double Controller::beta_hat(std::span<const double> /*x*/) const {
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace smarm
