// The whole state of an FMU instance, as fmi2GetFMUstate takes it and fmi2SetFMUstate puts it
// back (docs/fmu.md, "State"). CVODE's memory cannot be copied, so the state is what decided
// the run instead: the scenario it started from, every change made between steps with the
// time it applied at, and the time reached. Restoring runs the simulator again from t = 0
// through those changes; since advance_to() gives the same bits however a run is cut into
// calls and a change meets the state it met the first time (docs/sessions.md), the restored
// instance is the original bit for bit.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace smarm {

/// Where an instance is in FMI 2.0's sequence of calls for co-simulation (§4.2.4).
enum class FmuMode { instantiated, initialization, step_complete, terminated, error };

/// The name the standard's state machine gives a mode ("Instantiated", "stepComplete").
std::string_view fmu_mode_name(FmuMode mode);

/// One value set between two steps: the variable's value reference and its new value.
struct FmuChange {
  unsigned vr = 0;
  double value = 0.0;
  bool operator==(const FmuChange&) const = default;
};

/// The changes applied at one communication point, at the simulator's time t_s.
struct FmuJournalEntry {
  double t_s = 0.0;
  std::vector<FmuChange> changes;
  bool operator==(const FmuJournalEntry&) const = default;
};

struct FmuSnapshot {
  FmuMode mode = FmuMode::instantiated;
  Scenario start;           ///< The model scenario at t = 0, with the values set before it ran.
  double start_time_s = 0;  ///< The experiment's start: FMU time = start + simulated time.
  double t_s = 0;           ///< Simulated time reached.
  std::vector<FmuJournalEntry> journal;
  std::vector<FmuChange> pending;  ///< Set since the last step, applied at the next.
  bool reference_set = false;  ///< The reference input has been set (it replaces the scenario's).
  bool operator==(const FmuSnapshot&) const = default;
};

/// The snapshot as bytes (JSON, numbers written to read back as the same doubles), for
/// fmi2SerializeFMUstate; and back, throwing std::runtime_error (ScenarioError for its
/// scenario) on bytes that are not one. `base_dir` resolves a table signal's file.
std::string serialize(const FmuSnapshot& s);
FmuSnapshot deserialize_snapshot(std::string_view bytes, const std::filesystem::path& base_dir);

}  // namespace smarm
