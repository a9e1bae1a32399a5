// Batch sweeps: the full product of grids over scenario keys, run in parallel, one row of
// metrics per run. A run that fails keeps its row with the error; a stop request ends the
// sweep after the runs in progress reach their next check, keeping the finished rows.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics.hpp"

namespace smarm {

/// One --grid KEY=FROM:TO:N: N evenly spaced values from FROM to TO inclusive.
struct GridAxis {
  std::string key;  ///< Dotted scenario path, e.g. "controller.K".
  std::vector<double> values;
};

/// Parses "KEY=FROM:TO:N"; ScenarioError("--grid …", key, reason) when malformed.
GridAxis parse_grid(std::string_view spec);

struct SweepRow {
  std::vector<double> grid_values;    ///< One per axis, in axis order.
  bool finished = false;              ///< Ran to the end (or failed); false if stopped first.
  std::optional<RunMetrics> metrics;  ///< With the solver's figures and the wall time.
  double wall_time_ms = 0.0;          ///< Also for a run that failed.
  std::string error;  ///< Non-empty when the run failed (bad value or solver failure).
};

class Sweep {
 public:
  /// `base` is the scenario document (with --set already applied); `source` names it in
  /// errors; `base_dir` resolves relative table files.
  Sweep(nlohmann::json base, std::string source, std::filesystem::path base_dir,
        std::vector<GridAxis> axes, double metrics_from_s);

  std::size_t size() const { return rows_.size(); }
  const std::vector<GridAxis>& axes() const { return axes_; }

  /// Runs every grid point on `jobs` threads. `progress(done, total, failed)` is called
  /// from worker threads, serialised. Returns the rows in grid order.
  const std::vector<SweepRow>& run(
      int jobs, const std::atomic<bool>& stop,
      const std::function<void(std::size_t, std::size_t, std::size_t)>& progress = {});

 private:
  void run_one(std::size_t index, const std::atomic<bool>& stop);

  nlohmann::json base_;
  std::string source_;
  std::filesystem::path base_dir_;
  std::vector<GridAxis> axes_;
  double metrics_from_s_;
  std::vector<SweepRow> rows_;
};

/// Writes a header (grid keys, the metrics of kMetrics, "error") and the finished rows.
void write_sweep_csv(std::ostream& out, const Sweep& sweep, const std::vector<SweepRow>& rows);

}  // namespace smarm
