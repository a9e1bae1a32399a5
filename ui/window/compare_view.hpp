// Compare mode as the window shows it (docs/model.md §4.5): the compared runs on the plots,
// each in its colour; their metrics in the Compare tab, at most half a second old, or with
// Verify their figures made again with each one's spread (docs/model.md §10, a
// ComparisonVerifier); and the compared arms in the 3D view.
#pragma once

#include <QElapsedTimer>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "ui/session/comparison_verifier.hpp"

namespace smarm::ui {

class CompareDock;
class PlotPanel;
class RunHistories;
struct ArmState;

class CompareView {
 public:
  /// Shows what `settings` (the window's, kept up to date) compare, from `runs`, on `plots`
  /// and in `dock` (all must outlive it).
  CompareView(const Scenario& settings, const RunHistories& runs, PlotPanel& plots,
              CompareDock& dock);
  ~CompareView();

  /// The plots draw the runs of the compare list, each named and in its colour, or a log
  /// shown with the model fitted to it (RunHistories::fitted()), the log in black and the
  /// model in blue, or a rig's measurements, its model twin and their difference (pink)
  /// (nothing more to do when those are the ones drawn). Returns true when
  /// Compare mode has just begun: its tab is worth showing.
  bool update_plots();
  /// The metrics of every run now, from the Compare tab's time on, over whole samples only.
  void update_metrics();
  /// The metrics again when they are half a second old, and with Verify a verification of
  /// the settings now once they have not changed for kVerifySettle_ms (at every frame).
  void refresh_metrics();
  /// How long the settings must stay the same before they are verified (a dragged slider
  /// starts no verification at each step), ms.
  static constexpr int kVerifySettle_ms = 300;
  /// Marks the run of `arm` as the first of the comparison, and adds the compared arms where
  /// their runs were at the same time t_s (or at their last sample, when behind); with a rig,
  /// `arm` is the measured one and the model twin's is added.
  void add_arms(ArmState& arm, double t_s) const;

 private:
  const Scenario& settings_;
  const RunHistories& runs_;
  PlotPanel& plots_;
  CompareDock& dock_;
  /// A run of the compare list as the plots draw it.
  struct Drawn {
    std::string label;  ///< As files name it: "pid_2".
    std::string name;   ///< As the legends and the readouts do: "PID 2".
    int colour = 0;     ///< Its slot of the comparison palette.
    bool operator==(const Drawn&) const = default;
  };
  std::vector<Drawn> plotted_;  ///< Empty: not comparing.
  QElapsedTimer metrics_clock_;
  /// Verify: starts, cancels or restarts the verification the settings now want.
  void update_verification();
  std::unique_ptr<ComparisonVerifier> verifier_;
  std::optional<VerifyRequest> asked_;   ///< The verification started last.
  std::optional<VerifyRequest> wanted_;  ///< What the settings want, since settle_clock_.
  QElapsedTimer settle_clock_;
};

}  // namespace smarm::ui
