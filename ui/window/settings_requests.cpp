#include "ui/window/settings_requests.hpp"

#include <QString>

#include "ui/panels/compare_dock.hpp"
#include "ui/panels/control_dock.hpp"
#include "ui/session/simulation_thread.hpp"
#include "ui/widgets/parameter_editor.hpp"
#include "ui/window/settings_dock.hpp"

namespace smarm::ui {

SettingsRequests::SettingsRequests(SettingsDock& dock, SimulationThread& sim,
                                   const Scenario& settings, QObject* parent)
    : QObject(parent), sim_(sim), settings_(settings) {
  ControlDock* controls = dock.controls();
  connect(controls, &ControlDock::actuator_changed, this, [this](const ActuatorSettings& a) {
    sim_.post([a](SimulationWorker& w) { w.set_actuator(a); });
  });
  connect(controls, &ControlDock::controller_changed, this, [this](const ControllerSettings& c) {
    sim_.post([c](SimulationWorker& w) { w.set_controller(c); });
  });
  connect(controls, &ControlDock::reference_changed, this, [this](const SignalSpec& r) {
    sim_.post([r](SimulationWorker& w) { w.set_reference(r); });
  });
  connect(controls, &ControlDock::ambient_changed, this, [this](double T) {
    PlantParameters p = settings_.plant;
    p.T_amb_C = T;
    send_plant(p);
  });
  connect(controls, &ControlDock::latent_heat_changed, this, [this](bool on) {
    PlantParameters p = settings_.plant;
    p.latent_heat = on;
    send_plant(p);
  });
  connect(controls, &ControlDock::branch_rule_changed, this, [this](BranchRule rule) {
    PlantParameters p = settings_.plant;
    p.branch_rule = rule;
    send_plant(p);
  });
  connect(dock.parameters(), &ParameterEditor::parameters_changed, this,
          &SettingsRequests::send_plant);
  connect(
      dock.compare(), &CompareDock::controller_changed, this,
      [this](int index, const ControllerSettings& c) {
        if (index == 0) {
          sim_.post([c](SimulationWorker& w) { w.set_controller(c); });
        } else {
          sim_.post([index, c](SimulationWorker& w) { w.set_compared_controller(index - 1, c); });
        }
      });
}

void SettingsRequests::send_plant(const PlantParameters& p) {
  if (const auto errors = validate(p); !errors.empty()) {
    emit refused(QString::fromStdString(errors.front().field + ": " + errors.front().message));
    return;
  }
  sim_.post([p](SimulationWorker& w) { w.set_plant_parameters(p); });
}

}  // namespace smarm::ui
