#include "core/sim/run_journal.hpp"

#include <array>
#include <utility>

namespace smarm {
namespace {

constexpr std::array<std::pair<LiveChangeKind, std::string_view>, 6> kNames{{
    {LiveChangeKind::plant, "plant"},
    {LiveChangeKind::controller, "controller"},
    {LiveChangeKind::actuator, "actuator"},
    {LiveChangeKind::reference, "reference"},
    {LiveChangeKind::settings, "settings"},
    {LiveChangeKind::compared_controller, "compared_controller"},
}};

}  // namespace

std::string_view live_change_name(LiveChangeKind kind) {
  for (const auto& [k, name] : kNames)
    if (k == kind) return name;
  return "settings";
}

std::optional<LiveChangeKind> live_change_kind(std::string_view name) {
  for (const auto& [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

void apply_change(Simulator& own, std::span<const std::unique_ptr<Simulator>> companions,
                  const LiveChange& change) {
  const Scenario& a = change.after;
  switch (change.kind) {
    case LiveChangeKind::plant:
      own.set_plant_parameters(a.plant);
      for (const auto& c : companions) c->set_plant_parameters(a.plant);
      return;
    case LiveChangeKind::reference:
      own.set_reference(a.reference);
      for (const auto& c : companions) c->set_reference(a.reference);
      return;
    case LiveChangeKind::actuator:
      own.set_actuator(a.actuator);
      for (const auto& c : companions) c->set_actuator(a.actuator);
      return;
    case LiveChangeKind::controller:
      own.set_controller(a.controller);
      return;
    case LiveChangeKind::compared_controller:
      if (change.compared < companions.size() && change.compared + 1 < a.compare.size()) {
        companions[change.compared]->set_controller(a.compare[change.compared + 1]);
      }
      return;
    case LiveChangeKind::settings:
      break;
  }
  // Gains alone keep a controller's state; another type is switched bumplessly. Only what
  // differs is set: setting a controller to itself would restart the solver, and the replay
  // must restart where the live run did.
  if (!(own.scenario().actuator == a.actuator)) own.set_actuator(a.actuator);
  if (!(own.scenario().controller == a.controller)) own.set_controller(a.controller);
  own.set_plant_parameters(a.plant);
  own.set_reference(a.reference);
  for (std::size_t i = 0; i < companions.size(); ++i) {
    Simulator& c = *companions[i];
    if (!(c.scenario().actuator == a.actuator)) c.set_actuator(a.actuator);
    if (i + 1 < a.compare.size() && !(c.scenario().controller == a.compare[i + 1])) {
      c.set_controller(a.compare[i + 1]);
    }
    c.set_plant_parameters(a.plant);
    c.set_reference(a.reference);
  }
}

Scenario own_scenario(const RunJournal& journal) {
  Scenario s = journal.start;
  s.compare.clear();
  return s;
}

void replay_journal(Simulator& sim, const RunJournal& journal, double t_s,
                    std::vector<Sample>& out) {
  for (const LiveChange& c : journal.changes) {
    if (c.t_s > t_s) break;
    sim.advance_to(c.t_s, out);
    apply_change(sim, {}, c);
  }
  sim.advance_to(t_s, out);
}

}  // namespace smarm
