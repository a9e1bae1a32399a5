// Batch sweeps: the runs of a plan (core/study/sweep_plan.hpp: the full product of grids over
// scenario keys, each point run once or for N Monte Carlo samples of other keys) run in
// parallel, one row of metrics per run. A run that fails keeps its row with the
// error; a stop request ends the sweep after the runs in progress reach their next check,
// keeping the finished rows. A sweep splits into shards (contiguous runs, drawn the same
// whatever the split) that merge back into the CSV the whole sweep writes
// (core/study/sweep_shard.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario/scenario.hpp"
#include "core/sim/metrics.hpp"
#include "core/study/sweep_plan.hpp"
#include "core/study/verify.hpp"

namespace smarm {

struct SweepRow {
  std::vector<double> grid_values;    ///< One per column: the grid's keys, then the sampled.
  bool finished = false;              ///< Ran to the end (or failed); false if stopped first.
  std::optional<RunMetrics> metrics;  ///< With the solver's figures and the wall time.
  double wall_time_ms = 0.0;          ///< Also for a run that failed.
  std::string error;               ///< Non-empty when the run failed (bad value or solver failure).
  std::optional<Verdict> verdict;  ///< With --verify, of a run that did not fail.
};

class Sweep {
 public:
  /// `base` is the scenario document (with --set already applied); `source` names it in
  /// errors; `base_dir` resolves relative table files.
  Sweep(nlohmann::json base, std::string source, std::filesystem::path base_dir,
        std::vector<GridAxis> axes, double metrics_from_s);
  Sweep(nlohmann::json base, std::string source, std::filesystem::path base_dir, SweepPlan plan,
        double metrics_from_s);

  std::size_t size() const { return rows_.size(); }
  const std::vector<GridAxis>& axes() const { return plan_.grid; }
  const SweepPlan& plan() const { return plan_; }
  /// The CSV's key columns: the grid's keys, then the sampled keys.
  std::vector<std::string> keys() const;
  /// Verifies every run (core/study/verify.hpp): its perturbations run after it, on the same
  /// thread, so a sweep's jobs stay busy. The CSV gains the spread columns and `robust`.
  void set_verify(std::optional<VerifySettings> v) { verify_ = v; }
  const std::optional<VerifySettings>& verify() const { return verify_; }

  /// sweep_identity() of the sweep (core/study/sweep_identity.hpp), which its shards carry.
  /// Throws ScenarioError when the base scenario is not valid.
  std::uint64_t identity() const;

  /// Runs the rows in [begin, end) (all by default) on `jobs` threads.
  /// `progress(done, total, failed)` is called from worker threads, serialised. Returns
  /// every row in order (those outside the range unfinished).
  const std::vector<SweepRow>& run(
      int jobs, const std::atomic<bool>& stop,
      const std::function<void(std::size_t, std::size_t, std::size_t)>& progress = {},
      std::size_t begin = 0, std::size_t end = static_cast<std::size_t>(-1));

 private:
  void run_one(std::size_t index, const std::atomic<bool>& stop);

  nlohmann::json base_;
  std::string source_;
  std::filesystem::path base_dir_;
  SweepPlan plan_;
  double metrics_from_s_;
  std::optional<VerifySettings> verify_;
  std::vector<SweepRow> rows_;
};

/// How the runs of a sweep ended.
struct SweepTally {
  std::size_t finished = 0;   ///< Ran to the end or failed (not stopped before the end).
  std::size_t failed = 0;     ///< Of those, the ones that failed.
  std::size_t sensitive = 0;  ///< Of the verified runs, the ones --verify found sensitive.
};
/// Counts the rows of each kind.
SweepTally tally(const std::vector<SweepRow>& rows);

/// The CSV's header line (no line break): the keys, the metrics of kMetrics but the wall
/// time, with --verify each verified metric's "NAME_spread" and "robust" (1 or 0), "error".
std::string sweep_csv_header(const Sweep& sweep);
/// A finished row's line (no line break): each key's value exactly (the shortest text that
/// reads back as the same double), the metrics to 10 significant digits ("nan" when
/// undefined, empty when the run failed), the error (quoted when it holds a comma or a quote).
std::string sweep_csv_row(const SweepRow& row);
/// The same for a sweep with --verify (the spreads to 10 significant digits, "nan" where
/// undefined in every run, "inf" where undefined in some; both empty for a failed run).
std::string sweep_csv_row(const SweepRow& row, bool verified);

/// Writes the header and the finished rows, in run order.
void write_sweep_csv(std::ostream& out, const Sweep& sweep, const std::vector<SweepRow>& rows);

}  // namespace smarm
