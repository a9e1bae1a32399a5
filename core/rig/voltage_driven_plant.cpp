#include "core/rig/voltage_driven_plant.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/control/controller_registry.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {
namespace {

ControllerSettings constant_program(double volts) {
  ControllerSettings c = default_controller_settings("open_loop");
  c.voltage = SignalSpec{};
  c.voltage.type = SignalType::constant;
  c.voltage.offset = volts;
  return c;
}

Scenario open_loop(Scenario s) {
  s.controller = constant_program(0.0);
  s.reference.reset();
  s.compare.clear();
  s.compare_colours.clear();
  // The run has no end of its own (the caller says how far it goes: the longest duration a
  // scenario may have), and no output grid of its own (the caller takes its own samples).
  s.duration_s = 1e6;
  s.output_rate_hz = 1.0;
  return s;
}

}  // namespace

VoltageDrivenPlant::VoltageDrivenPlant(const Scenario& scenario)
    : sim_(std::make_unique<Simulator>(open_loop(scenario))) {}

VoltageDrivenPlant::~VoltageDrivenPlant() = default;
VoltageDrivenPlant::VoltageDrivenPlant(VoltageDrivenPlant&&) noexcept = default;
VoltageDrivenPlant& VoltageDrivenPlant::operator=(VoltageDrivenPlant&&) noexcept = default;

Sample VoltageDrivenPlant::advance_to(double t_s) {
  std::vector<Sample> dropped;  // the output grid's samples: the caller asks for its own times
  if (t_s > sim_->time_s()) sim_->advance_to(t_s, dropped);
  return sim_->current_sample();
}

void VoltageDrivenPlant::set_voltage(double volts) {
  const ActuatorSettings& a = sim_->scenario().actuator;
  const double v = std::isfinite(volts) ? std::clamp(volts, a.v_min_V, a.v_max_V) : 0.0;
  if (v == volts_) return;  // no restart of the solver for the same voltage
  sim_->set_controller(constant_program(v));
  volts_ = v;
}

double VoltageDrivenPlant::time_s() const { return sim_->time_s(); }

}  // namespace smarm
