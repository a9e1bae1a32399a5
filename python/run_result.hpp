// smarm.Result: a run's samples, kept as the core made them (std::vector<Sample>), and what
// `smarm run --json` reports of it. Its `samples` are NumPy arrays viewing that buffer, one a
// CSV column, each keeping the result alive: nothing is copied, however long the run.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "core/scenario/scenario.hpp"
#include "core/sim/sample.hpp"

namespace smarm::python {

struct RunResult {
  Scenario scenario;
  std::vector<Sample> samples;
  /// The controller-state columns, as the CSV names them (core/io/csv.hpp).
  std::vector<std::string_view> state_columns;
  /// summary_json() of the run (core/study/run_summary.hpp), as `smarm run --json` prints it.
  nlohmann::json summary;
  /// Written through the core's CsvWriter, whole or not at all (AtomicFile); FileError.
  void to_csv(const std::string& path) const;
};

/// Runs the scenario to its end, the GIL released and Ctrl-C heard (python/interruptible.hpp),
/// its metrics over t ≥ metrics_from_s.
RunResult run_scenario(const Scenario& scenario, double metrics_from_s);

/// {column: array} of a result held by `owner` (a smarm.Result): the sample fields' columns
/// then the controller's states, read-only views of its samples; a state column of samples
/// made under several laws (a live change of type) is a copy, NaN where its law did not run.
pybind11::dict sample_arrays(pybind11::object owner);

/// The run's metrics ({name: value}, None where undefined) and the solver's counters, from a
/// summary_json().
pybind11::dict metrics_of(const nlohmann::json& summary);

/// Registers smarm.Result and smarm.run().
void bind_run(pybind11::module_& m);

}  // namespace smarm::python
