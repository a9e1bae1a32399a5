#include "core/control/controller.hpp"

#include <stdexcept>
#include <string>

namespace smarm {

void Controller::bumpless(const ControllerInput& /*in*/, double /*V_now*/,
                          std::span<double> x) const {
  initial_state(x);
}

double ControllerSettings::operator[](std::string_view key) const {
  const auto it = params.find(key);
  if (it == params.end()) {
    throw std::out_of_range("controller " + type + " has no parameter " + std::string(key));
  }
  return it->second;
}

}  // namespace smarm
