#include "python/run_result.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <limits>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/base/file_io.hpp"
#include "core/control/controller_registry.hpp"
#include "core/io/csv.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/run_summary.hpp"
#include "python/interruptible.hpp"
#include "python/json_objects.hpp"
#include "python/py_scenario.hpp"

namespace py = pybind11;

namespace smarm::python {
namespace {

constexpr auto kStride = static_cast<py::ssize_t>(sizeof(Sample));

// A read-only column of `samples` at the double `first` points to, every sizeof(Sample) bytes.
py::array column_view(const std::vector<Sample>& samples, const double* first, py::object owner) {
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(samples.size())}, {kStride}, first,
              owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The state `column` holds in a sample of law `kind`: its index in the kind's states, or −1.
int state_slot(int kind, std::string_view column) {
  if (kind < 0) return -1;
  const auto& names = controller_kinds()[static_cast<std::size_t>(kind)].states;
  const auto it = std::find(names.begin(), names.end(), column);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

void RunResult::to_csv(const std::string& path) const {
  AtomicFile file(path);
  CsvWriter writer(file.stream(), state_columns);
  for (const Sample& s : samples) writer.write(s);
  file.commit();
}

RunResult run_scenario(const Scenario& scenario, double metrics_from_s) {
  RunResult r;
  r.scenario = scenario;
  r.state_columns = controller_state_columns(scenario.controller.type);
  std::atomic<bool> stop{false};
  run_interruptible(
      [&] {
        // As `smarm run` makes it (app/smarm/run_command.cpp): the samples stream through
        // the metrics as they are made.
        const auto start = std::chrono::steady_clock::now();
        Simulator sim(scenario);
        sim.set_stop_flag(&stop);
        MetricsAccumulator metrics(metrics_from_s);
        sim.stream_to_end([&](const Sample& s) {
          metrics.add(s);
          r.samples.push_back(s);
        });
        const double wall_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        RunSummary summary = summarize(scenario, metrics, sim.stats(), wall_ms);
        summary.grazings = sim.grazings();
        r.summary = summary_json(summary);
      },
      stop);
  return r;
}

py::dict sample_arrays(py::object owner) {
  const RunResult& r = owner.cast<const RunResult&>();
  py::dict out;
  for (const SampleField& f : kSampleFields) {
    const double* first = r.samples.empty() ? nullptr : &(r.samples.front().*f.member);
    out[py::str(std::string(f.column))] = column_view(r.samples, first, owner);
  }
  for (const std::string_view column : r.state_columns) {
    const int kind = r.samples.empty() ? -1 : r.samples.front().controller_kind;
    const int slot = state_slot(kind, column);
    const bool one_law =
        slot >= 0 && std::all_of(r.samples.begin(), r.samples.end(),
                                 [&](const Sample& s) { return s.controller_kind == kind; });
    if (one_law || r.samples.empty()) {
      const double* first =
          r.samples.empty() ? nullptr
                            : &r.samples.front().controller_state[static_cast<std::size_t>(slot)];
      out[py::str(std::string(column))] = column_view(r.samples, first, owner);
      continue;
    }
    // Laws switched mid-run: each sample's state by its own law's slot, as the CSV writes it.
    py::array_t<double> copy(static_cast<py::ssize_t>(r.samples.size()));
    auto cells = copy.mutable_unchecked<1>();
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
      const int j = state_slot(r.samples[i].controller_kind, column);
      cells(static_cast<py::ssize_t>(i)) =
          j < 0 ? std::numeric_limits<double>::quiet_NaN()
                : r.samples[i].controller_state[static_cast<std::size_t>(j)];
    }
    out[py::str(std::string(column))] = copy;
  }
  return out;
}

py::dict metrics_of(const nlohmann::json& summary) {
  py::dict out;
  for (const MetricInfo& m : kMetrics) {
    const std::string name(m.name);
    if (summary.contains(name)) out[py::str(name)] = to_python(summary[name]);
  }
  return out;
}

void bind_run(py::module_& m) {
  py::class_<RunResult>(m, "Result",
                        "A run: its samples (NumPy arrays named as the CSV's columns, with "
                        "their units in their names), metrics and the solver's work.")
      .def_property_readonly("samples", &sample_arrays,
                             "{column: numpy.ndarray}: t_s (s), theta_deg (deg), voltage_V "
                             "(V), temperature_C (°C), …, then the controller's states. "
                             "Read-only views of the run's own buffer, which each keeps alive "
                             "(no copy).")
      .def_property_readonly(
          "metrics", [](const RunResult& r) { return metrics_of(r.summary); },
          "{metric: value} as `smarm run --json` reports them (units in the names; None "
          "where undefined).")
      .def_property_readonly(
          "solver",
          [](const RunResult& r) {
            return r.summary.contains("solver") ? to_python(r.summary["solver"]) : py::dict();
          },
          "CVODE's work over the run: steps, rhs_evals, …, events, restarts, warnings.")
      .def_property_readonly(
          "summary", [](const RunResult& r) { return to_python(r.summary); },
          "The whole of `smarm run --json`'s object.")
      .def_property_readonly(
          "columns",
          [](const RunResult& r) {
            std::vector<std::string> c;
            for (const SampleField& f : kSampleFields) c.emplace_back(f.column);
            for (const auto s : r.state_columns) c.emplace_back(s);
            return c;
          },
          "The CSV's columns, in order.")
      .def("to_csv", &RunResult::to_csv, py::arg("path"),
           "Writes exactly what `smarm run --csv PATH` writes (whole or not at all).")
      .def(
          "__len__", [](const RunResult& r) { return r.samples.size(); }, "The number of samples.");

  m.def(
      "run",
      [](const PyScenario& s, std::optional<double> duration, std::optional<double> metrics_from) {
        const Scenario scenario = s.with_duration(duration);
        return run_scenario(scenario, metrics_start(scenario, metrics_from));
      },
      py::arg("scenario"), py::arg("duration") = py::none(), py::arg("metrics_from") = py::none(),
      "Runs the scenario from t = 0 to its duration_s (or `duration`, s) as `smarm run` does, "
      "the metrics over t >= metrics_from (s; default the scenario's metrics_from_s). Releases "
      "the GIL; Ctrl-C stops it (KeyboardInterrupt).");
}

}  // namespace smarm::python
