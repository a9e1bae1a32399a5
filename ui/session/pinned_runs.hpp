// Compare ▸ Pin: runs kept as faded overlays (at most three), each with a label of its own.
#pragma once

#include <QString>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/sim/run_history.hpp"

namespace smarm::ui {

class PinnedRuns {
 public:
  static constexpr std::size_t kMax = 3;

  /// Keeps a copy of the run (the oldest goes beyond kMax) and returns its label, e.g.
  /// "run 2: K 5, α 1, Γ 2".
  QString pin(const RunHistory& run, const Scenario& settings);
  /// A session's pinned runs, oldest first, with their labels; the next label's number
  /// follows `pins_made` (at most kMax are kept, the latest).
  void restore(std::vector<std::pair<QString, RunHistory>> runs, long pins_made);
  void clear() {
    runs_.clear();
    labels_.clear();
  }
  bool empty() const { return runs_.empty(); }
  std::size_t size() const { return runs_.size(); }
  std::shared_ptr<const RunHistory> latest() const {
    return runs_.empty() ? nullptr : runs_.back();
  }
  /// The runs kept, oldest first, and their labels.
  const std::vector<std::shared_ptr<const RunHistory>>& runs() const { return runs_; }
  const std::vector<QString>& labels() const { return labels_; }
  /// Pins made so far (the latest label's number).
  long pins_made() const { return pinned_; }
  /// θ of the latest pinned run at t (NaN when there is none).
  double latest_theta_at(double t_s) const;

 private:
  std::vector<std::shared_ptr<const RunHistory>> runs_;
  std::vector<QString> labels_;
  long pinned_ = 0;
};

}  // namespace smarm::ui
