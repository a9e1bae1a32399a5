// A workbench session in one file (docs/sessions.md): the run's journal (the settings it
// started from and every live change at its simulated time), the time it reached, its change
// markers, the pinned runs' samples, and how the window showed it. Opening one re-simulates
// the journal to that time, so the run continues exactly as if it had never stopped.
//
// The file is JSON, `{"format": "smarm-session", "version": 1, …}`, written whole or not at
// all (AtomicFile) and read strictly: an unknown key, a value out of range, another version
// or a cut-off file is refused with one line naming the file and the key.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/changes.hpp"
#include "core/scenario/scenario.hpp"
#include "core/sim/run_journal.hpp"
#include "core/sim/sample.hpp"

namespace smarm {

/// The version of the session files this program writes and the only one it reads.
inline constexpr int kSessionVersion = 1;
/// The largest session file read, bytes.
inline constexpr std::size_t kMaxSessionBytes = 256u << 20;
/// The most pinned runs a session keeps (the window's Compare ▸ Pin keeps three).
inline constexpr std::size_t kMaxSessionPinned = 3;
/// The most samples a pinned run keeps in a session file; a longer one is thinned to the
/// extremes of its blocks (keep_block_extremes, as the window's history thins).
inline constexpr std::size_t kMaxPinnedSamples = 100000;
/// The longest change marker or pinned run label, bytes.
inline constexpr std::size_t kMaxSessionLabelBytes = 1000;

/// How the window showed the run (each as its View menu, toolbar or tab sets it).
struct SessionView {
  std::string shown = "both";      ///< View ▸ Show: "both", "plots" or "scene".
  double text_scale = 1.0;         ///< View ▸ Text and line size, 1 … 2.5.
  double plot_window_s = 30.0;     ///< The plots' time window, s (5 … 3600).
  double speed = 1.0;              ///< Simulated seconds per real second (0.1 … 100).
  bool run_past_end = false;       ///< Simulation ▸ Run past the end.
  std::optional<double> cursor_s;  ///< The time looked back at (nothing: live), s.
  /// View ▸ Enlarge a plot: which (0 … 63; nothing: all the plots).
  std::optional<std::size_t> enlarged_plot;
  double metrics_from_s = 0.0;  ///< The Compare tab's "From t", s (≥ 0).
  bool operator==(const SessionView&) const = default;
};

/// A pinned run: its label ("run 2: K 5, α 1, Γ 2") and its samples.
struct PinnedRunRecord {
  std::string label;
  std::vector<Sample> samples;
};

struct Session {
  RunJournal journal;
  double time_s = 0.0;  ///< Where the run was, s (not before the last change).
  std::vector<ChangeMarker> markers;
  std::vector<PinnedRunRecord> pinned;  ///< Oldest first.
  long pins_made = 0;                   ///< Pins made so far: the next pin's label number follows.
  SessionView view;
  /// The scenario file the settings came from or went to ("" for none) and the settings
  /// saved there: the title's modified mark compares with them.
  std::string scenario_file;
  Scenario saved_scenario;
};

/// The text of a session file.
std::string session_to_text(const Session& s);
/// Reads what session_to_text() writes; throws ScenarioError(source, key, reason).
Session session_from_text(std::string_view text, const std::string& source);

/// Writes the file whole or not at all; throws FileError.
void save_session_file(const std::filesystem::path& path, const Session& s);
/// Reads a session file; throws FileError (not a regular file of at most kMaxSessionBytes)
/// or ScenarioError naming the file and the key.
Session load_session_file(const std::filesystem::path& path);

/// The samples a pinned run keeps in a session file: all of them up to kMaxPinnedSamples,
/// else their blocks' extremes (first, last, least and greatest of every quantity).
std::vector<Sample> bounded_pinned_samples(std::span<const Sample> samples);

}  // namespace smarm
