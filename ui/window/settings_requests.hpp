// The settings dock's edits as requests to the simulation's worker: an actuator, controller,
// reference or plant edit on the Controls and Plant parameters tabs, and a controller edited
// in the Compare tab's list. A plant edit is checked before it is sent; the worker checks
// the rest, and the window hears its answer (applied or rejected) from the worker.
#pragma once

#include <QObject>

#include "core/model/parameters.hpp"
#include "core/scenario/scenario.hpp"

class QString;

namespace smarm::ui {

class SettingsDock;
class SimulationThread;

class SettingsRequests : public QObject {
  Q_OBJECT

 public:
  /// Sends the edits of `dock`'s tabs to `sim`. `settings` is what the simulation runs, as it
  /// last reported (the window's, kept up to date): an edit of one plant field (the ambient
  /// temperature, latent heat, the branch rule) is sent as those plant parameters with it
  /// changed. All must outlive it.
  SettingsRequests(SettingsDock& dock, SimulationThread& sim, const Scenario& settings,
                   QObject* parent = nullptr);

  /// Sends plant parameters `p` to the worker, or refuses them (nothing sent) with their first
  /// error, "field: message", when validate() finds any.
  void send_plant(const PlantParameters& p);

 signals:
  /// An edit was not sent, with why.
  void refused(const QString& message);

 private:
  SimulationThread& sim_;
  const Scenario& settings_;
};

}  // namespace smarm::ui
