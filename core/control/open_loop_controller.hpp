// Open-loop voltage program: V(t) from a signal, whatever the arm does. Used for the
// open-loop hysteresis experiment (paper Fig. 4).
#pragma once

#include "core/control/controller.hpp"
#include "core/control/signal.hpp"

namespace smarm {

class OpenLoopController final : public Controller {
 public:
  OpenLoopController(const ControllerSettings& c, const ActuatorSettings& /*a*/)
      : program_(c.voltage) {}

  int state_size() const override { return 0; }
  void initial_state(std::span<double> /*x*/) const override {}
  double command_V(const ControllerInput& in, std::span<const double> /*x*/) const override {
    return program_.value(in.t_s);
  }
  void derivatives(const ControllerInput&, std::span<const double>, double,
                   std::span<double>) const override {}
  /// The command is the program's alone: no derivative with respect to the state.
  bool has_partials() const override { return true; }
  std::optional<double> next_breakpoint(double t_s) const override {
    return program_.next_breakpoint(t_s);
  }
  void set_parameters(const ControllerSettings& c, const ActuatorSettings& /*a*/) override {
    program_ = Signal(c.voltage);
  }

 private:
  Signal program_;
};

}  // namespace smarm
