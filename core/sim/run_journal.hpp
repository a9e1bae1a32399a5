// What decided a live run, enough to run it again to the same bits: the settings it started
// from and each live change with the simulated time it applied at (docs/sessions.md). The
// workbench's simulation worker applies every live change through apply_change() and a saved
// session is replayed through it too, so the two cannot apply a change differently; and since
// advance_to() is the same however a run is cut into calls, a change replayed at its time
// meets the very state it met live.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"
#include "core/sim/simulator.hpp"

namespace smarm {

/// What a live change changed: the plant's parameters, the run's controller (gains, or
/// another law switched bumplessly), the actuator's limits, the reference, all four at once
/// (an undo or redo), or one compared controller of Compare mode.
enum class LiveChangeKind { plant, controller, actuator, reference, settings, compared_controller };

/// The name a session file gives a kind ("plant", "compared_controller"); and back (nothing
/// for a name that is none).
std::string_view live_change_name(LiveChangeKind kind);
std::optional<LiveChangeKind> live_change_kind(std::string_view name);

/// One live change, at the simulated time it applied (s), with the settings the run had right
/// after it: the kind says which of them changed.
struct LiveChange {
  LiveChangeKind kind = LiveChangeKind::settings;
  double t_s = 0.0;
  /// The settings after the change; in Compare mode with the compare list (the run's own
  /// controller first, then the compared ones).
  Scenario after;
  /// compared_controller: which compared run (0 is the compare list's second controller).
  std::size_t compared = 0;
  bool operator==(const LiveChange&) const = default;
};

/// A live run from its start: the settings it started from (with the compare list in
/// Compare mode) and its live changes, in the order and at the times they applied.
struct RunJournal {
  Scenario start;
  std::vector<LiveChange> changes;
  bool operator==(const RunJournal&) const = default;
};

/// The most live changes a journal holds (a run with more cannot be saved as a session:
/// Reset starts a new journal). A slider dragged for a minute makes about a thousand.
inline constexpr std::size_t kMaxLiveChanges = 100000;

/// Applies `change` at the simulator's current time to the run's own simulator and to its
/// compared ones (`companions[i]` runs the compare list's controller i + 2): the plant, the
/// reference and the actuator are shared by all; a controller change is the own run's; a
/// change of settings sets the actuator and the controllers that differ, then the plant and
/// the reference (which restart every run). Throws ScenarioError for a value a simulator
/// refuses (the simulators before it keep the change), SolverError when a restart fails.
void apply_change(Simulator& own, std::span<const std::unique_ptr<Simulator>> companions,
                  const LiveChange& change);

/// The scenario a journal's own run starts from: `start` without its compare list.
Scenario own_scenario(const RunJournal& journal);

/// Runs the journal's own run again on `sim` (new, on own_scenario(journal)) from t = 0 to
/// t_s, each change applied when the run reaches its time, appending the samples to `out`;
/// Compare mode's other runs are left out. Throws ScenarioError, SolverError as the live run
/// did.
void replay_journal(Simulator& sim, const RunJournal& journal, double t_s,
                    std::vector<Sample>& out);

}  // namespace smarm
