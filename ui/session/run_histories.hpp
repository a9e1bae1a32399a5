// The runs the window shows, as histories: the scenario's own and, in Compare mode, one per
// compared controller, moved out of the simulation's sample buffers at every frame (the
// producer fills a buffer, the GUI moves it out on a timer, as PlotJuggler does it).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/sim/run_history.hpp"
#include "core/study/compare.hpp"
#include "ui/session/simulation_thread.hpp"

namespace smarm::ui {

/// Each history knows which of its buffer's runs it holds, so a new run replaces the old one
/// without losing a sample of it however the threads interleave. A replayed log takes the
/// own run's place while it is shown, and the run comes back after.
class RunHistories {
 public:
  /// The histories of `sim`'s buffers (which must outlive them).
  explicit RunHistories(SimulationThread& sim);

  /// Moves what the buffers hold into the histories (nothing while a log is shown). Returns
  /// whether the own history has just begun thinning its oldest samples (RunHistory).
  bool drain();
  /// The simulation restarted: forgets what belongs to runs before the buffers' current ones
  /// (samples of the new run drained already stay).
  void restarted();

  /// Shows a log's samples in the own run's place; the run is put aside (the first time).
  /// `fitted`: the model fitted to that log (File ▸ Fit to a log…), drawn beside it while it
  /// is shown; null for a log alone.
  void show_log(std::span<const Sample> samples,
                std::shared_ptr<const RunHistory> fitted = nullptr);
  /// The run put aside comes back (nothing when no log is shown).
  void show_run();
  bool showing_log() const { return aside_.has_value(); }
  /// The model fitted to the log shown; null when none (or no log is shown).
  const std::shared_ptr<const RunHistory>& fitted() const { return fitted_; }

  /// A rig in the loop (docs/rig.md): its measurements take the own run's place (the run is
  /// put aside the first time, as for a log), the model twin is drawn beside them as
  /// fitted() and their difference as difference(), all empty until append_rig() brings
  /// samples. show_run() ends it.
  void show_rig();
  /// Appends samples the rig and the model made in lock step: measured[i] and model[i] are
  /// of one time (only pairs are appended; an unpaired tail waits for its partner).
  void append_rig(std::span<const Sample> measured, std::span<const Sample> model);
  bool showing_rig() const { return rig_model_ != nullptr; }
  /// measured − model at each time of a rig's run (every quantity; NaN where the rig does not
  /// measure it); null when no rig is shown.
  const std::shared_ptr<const RunHistory>& difference() const { return difference_shown_; }

  /// The own run, or the log shown. Always the same object (the plots hold it).
  const RunHistory& own() const { return own_; }
  /// The run of compared controller i + 2 (i < SimulationThread::kCompanions).
  const RunHistory& companion(std::size_t i) const { return *companions_.at(i); }
  std::shared_ptr<const RunHistory> shared_companion(std::size_t i) const {
    return companions_.at(i);
  }
  /// The highest wire temperature of the own history, °C (the 3D view's colour bar).
  double peak_temperature_C() const { return peak_T_C_; }

  /// How many compared runs are shown beside the own one with the settings `s`: none unless
  /// `s` compares controllers and no log is shown.
  std::size_t compared(const Scenario& s) const;
  /// The time from which every run shown has its whole samples, s (−∞ when none is thinned).
  double whole_from_s(const Scenario& s) const;
  /// The runs shown, for an export: the own run (labelled "" when alone), then the compared
  /// ones; only their samples in `range`, and with `whole_only` none of the thinned part.
  std::vector<ComparedRun> runs(const Scenario& s, std::optional<std::pair<double, double>> range,
                                bool whole_only) const;

 private:
  void recompute_peak();

  SimulationThread& sim_;
  RunHistory own_;
  std::uint64_t own_run_ = 0;        ///< The buffer's run that own_ holds.
  std::optional<RunHistory> aside_;  ///< The run a log's replay put aside.
  std::shared_ptr<const RunHistory> fitted_;
  std::shared_ptr<RunHistory> rig_model_;   ///< The rig's model twin (fitted_ while shown).
  std::shared_ptr<RunHistory> difference_;  ///< measured − model of a rig's run.
  std::shared_ptr<const RunHistory> difference_shown_;
  std::vector<Sample> unpaired_measured_, unpaired_model_;
  std::array<std::shared_ptr<RunHistory>, SimulationThread::kCompanions> companions_;
  std::array<std::uint64_t, SimulationThread::kCompanions> companion_runs_{};
  double peak_T_C_ = 0.0;
};

}  // namespace smarm::ui
