#include "python/py_studies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "core/base/file_io.hpp"
#include "core/fit/fit_report.hpp"
#include "core/fit/fit_solver.hpp"
#include "core/io/csv.hpp"
#include "core/study/compare.hpp"
#include "core/study/quantile_table.hpp"
#include "core/study/sweep.hpp"
#include "core/study/sweep_plan.hpp"
#include "python/interruptible.hpp"
#include "python/json_objects.hpp"
#include "python/py_scenario.hpp"
#include "python/run_result.hpp"

namespace py = pybind11;

namespace smarm::python {
namespace {

// The most threads a study takes, as `--jobs` caps them (app/smarm/option_values.cpp).
constexpr int kMaxJobs = 256;

int threads_of(int jobs, const char* what) {
  if (jobs < 0) {
    throw ScenarioError(std::string(what) + "=" + std::to_string(jobs), "",
                        "expected 0 (all cores) or a number of threads");
  }
  if (jobs == 0) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::min(jobs, kMaxJobs);
}

std::string repr_text(py::handle v) { return py::repr(v).cast<std::string>(); }

// grid={"controller.K": (1, 10, 5)} or {"controller.K": "1:10:5"} → "controller.K=1:10:5".
std::vector<std::string> grid_specs(const py::dict& grid) {
  std::vector<std::string> specs;
  for (const auto& [key, value] : grid) {
    const std::string k = py::str(key).cast<std::string>();
    if (py::isinstance<py::str>(value)) {
      specs.push_back(k + "=" + value.cast<std::string>());
      continue;
    }
    const auto t = value.cast<py::sequence>();
    if (py::len(t) != 3) {
      throw ScenarioError("grid[" + k + "]", "", "expected (FROM, TO, N) or \"FROM:TO:N\"");
    }
    specs.push_back(k + "=" + repr_text(py::float_(t[0])) + ":" + repr_text(py::float_(t[1])) +
                    ":" + repr_text(t[2]));
  }
  return specs;
}

// sample={"plant.h0_W_per_m2K": "normal:10%"} or ("normal", 20, 2) → "KEY=normal:20.0:2.0".
std::vector<std::string> sample_specs(const py::dict& sample) {
  std::vector<std::string> specs;
  for (const auto& [key, value] : sample) {
    const std::string k = py::str(key).cast<std::string>();
    if (py::isinstance<py::str>(value)) {
      specs.push_back(k + "=" + value.cast<std::string>());
      continue;
    }
    const auto t = value.cast<py::sequence>();
    std::string spec = k + "=" + py::str(t[0]).cast<std::string>();
    for (std::size_t i = 1; i < py::len(t); ++i) {
      spec.push_back(':');
      spec.append(repr_text(py::float_(t[i])));
    }
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace

/// A sweep's rows, with the sweep that made them (for its CSV).
struct SweepResult {
  std::unique_ptr<Sweep> sweep;
  std::vector<SweepRow> rows;

  std::string csv() const {
    std::ostringstream out;
    write_sweep_csv(out, *sweep, rows);
    return out.str();
  }
};

namespace {

// {column: array}: the keys' values, then each reproducible metric (NaN for a failed run or
// an undefined metric), then `error` (a list of str, "" where the run did not fail); the
// finished rows only, in run order, as the CSV has them.
py::dict columns_of(const SweepResult& r) {
  std::vector<const SweepRow*> rows;
  for (const SweepRow& row : r.rows) {
    if (row.finished) rows.push_back(&row);
  }
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::dict out;
  const std::vector<std::string> keys = r.sweep->keys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    py::array_t<double> a(n);
    auto cells = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i)
      cells(i) = rows[static_cast<std::size_t>(i)]->grid_values[k];
    out[py::str(keys[k])] = a;
  }
  for (const MetricInfo& m : kMetrics) {
    if (!m.reproducible) continue;
    py::array_t<double> a(n);
    auto cells = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const SweepRow& row = *rows[static_cast<std::size_t>(i)];
      cells(i) = row.metrics ? (*row.metrics).*m.member : std::numeric_limits<double>::quiet_NaN();
    }
    out[py::str(std::string(m.name))] = a;
  }
  py::list errors;
  for (const SweepRow* row : rows) errors.append(row->error);
  out["error"] = errors;
  return out;
}

}  // namespace

void bind_studies(py::module_& m) {
  py::class_<SweepResult>(m, "SweepResult",
                          "A sweep's rows: one per run, keys then metrics, as `smarm sweep`'s "
                          "CSV has them.")
      .def_property_readonly("columns", &columns_of,
                             "{column: numpy.ndarray}: each key's value per run, then each "
                             "metric (units in the names; NaN where undefined or the run "
                             "failed), and `error` (a list of str, \"\" for a run that ran).")
      .def_property_readonly(
          "keys", [](const SweepResult& r) { return r.sweep->keys(); },
          "The gridded keys, then the sampled ones.")
      .def_property_readonly(
          "shape",
          [](const SweepResult& r) {
            std::vector<std::size_t> s;
            for (const GridAxis& a : r.sweep->axes()) s.push_back(a.values.size());
            if (r.sweep->plan().samples > 0) s.push_back(r.sweep->plan().samples);
            return py::tuple(py::cast(s));
          },
          "The number of values of each grid axis (then of the samples): reshape a column "
          "of a whole sweep to it (the last axis varies fastest).")
      .def_property_readonly(
          "spread",
          [](const SweepResult& r) {
            py::dict out;
            for (const MetricSpread& s : metric_spread(r.rows)) {
              py::dict e;
              e["runs"] = s.runs;
              e["mean"] = s.mean;
              e["p05"] = s.p05;
              e["p50"] = s.p50;
              e["p95"] = s.p95;
              out[py::str(std::string(s.metric->name))] = e;
            }
            return out;
          },
          "Per metric over the runs: runs with a value, mean and the 5, 50 and 95 % "
          "quantiles (the table `smarm sweep --samples` prints).")
      .def("csv", &SweepResult::csv, "The CSV text `smarm sweep` writes for these rows.")
      .def(
          "to_csv",
          [](const SweepResult& r, const std::string& path) {
            AtomicFile f(path);
            write_sweep_csv(f.stream(), *r.sweep, r.rows);
            f.commit();
          },
          py::arg("path"), "Writes exactly what `smarm sweep --csv PATH` writes.")
      .def("__len__", [](const SweepResult& r) { return r.rows.size(); });

  m.def(
      "sweep",
      [](const PyScenario& s, const py::dict& grid, const py::dict& sample,
         std::optional<long long> samples, unsigned long long seed, int jobs,
         std::optional<double> metrics_from) {
        // As `smarm sweep` plans it (app/smarm/sweep_command.cpp).
        const Scenario& base = s.scenario();
        if (grid.empty() && sample.empty()) {
          throw ScenarioError("sweep", "", "give a grid={KEY: (FROM, TO, N)} or sample={KEY: LAW}");
        }
        SweepPlan plan = plan_sweep(base, grid_specs(grid), sample_specs(sample));
        if (!plan.sampled.empty()) {
          if (!samples) throw ScenarioError("sample", "", "needs samples=N (how many draws)");
          if (*samples < 1 || *samples > 1000000) {
            throw ScenarioError("samples=" + std::to_string(*samples), "", "1 … 10^6 draws");
          }
          plan.samples = static_cast<std::size_t>(*samples);
          plan.seed = seed;
        } else if (samples) {
          throw ScenarioError("samples=" + std::to_string(*samples), "",
                              "nothing to sample (give sample={KEY: LAW})");
        }
        check_sweep_size(plan);
        const int threads = threads_of(jobs, "jobs");
        double from_s = base.metrics_from_s;
        if (metrics_from) {
          if (!(*metrics_from >= 0.0)) {
            throw ScenarioError("metrics_from", "", "must not be negative");
          }
          from_s = *metrics_from;
        } else if (!plan.varies("duration_s")) {
          from_s = metrics_start(base, std::nullopt);
        }
        SweepResult r;
        r.sweep = std::make_unique<Sweep>(s.document().doc, s.document().source,
                                          s.document().base_dir, plan, from_s);
        std::atomic<bool> stop{false};
        run_interruptible([&] { r.rows = r.sweep->run(threads, stop); }, stop);
        return r;
      },
      py::arg("scenario"), py::arg("grid") = py::dict(), py::arg("sample") = py::dict(),
      py::arg("samples") = py::none(), py::arg("seed") = 1, py::arg("jobs") = 0,
      py::arg("metrics_from") = py::none(),
      "Runs a grid (and/or Monte Carlo draws) of the scenario as `smarm sweep` does: "
      "grid={\"controller.K\": (FROM, TO, N)} (N values, FROM and TO included; several keys "
      "form a product, the last fastest), sample={\"plant.h0_W_per_m2K\": \"normal:10%\"} "
      "with samples=N draws per grid point under `seed`, on `jobs` threads (0: all cores). "
      "A failed run keeps its row with its error. Releases the GIL; Ctrl-C stops it "
      "(KeyboardInterrupt).");

  m.def(
      "compare",
      [](const PyScenario& s, const std::vector<std::string>& controllers,
         std::optional<double> metrics_from) {
        const Scenario& base = s.scenario();
        const double from_s = metrics_start(base, metrics_from);
        std::vector<ControllerSettings> list;
        for (const auto& spec : controllers) list.push_back(parse_controller_spec(spec, base));
        if (list.empty()) list = base.compare;
        check_comparison(base, list);
        std::vector<ComparedRun> runs;
        std::atomic<bool> stop{false};
        run_interruptible([&] { runs = run_comparison(base, list, from_s, &stop); }, stop);
        py::dict out;
        for (ComparedRun& run : runs) {
          RunResult r;
          r.scenario = compared_scenario(base, run.controller);
          r.state_columns = controller_state_columns(std::span<const Sample>(run.samples));
          r.samples = std::move(run.samples);
          nlohmann::json summary;
          if (run.metrics) {
            for (const MetricInfo& m : kMetrics) {
              const double v = (*run.metrics).*m.member;
              summary[std::string(m.name)] = std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
            }
          }
          summary["error"] = run.error;
          r.summary = std::move(summary);
          out[py::str(run.label)] = r;
        }
        return out;
      },
      py::arg("scenario"), py::arg("controllers") = std::vector<std::string>{},
      py::arg("metrics_from") = py::none(),
      "Runs 2 to 4 controllers on the same plant and reference, as `smarm compare` does: "
      "each \"TYPE\" or \"TYPE:KEY=VALUE,…\" (default: the scenario's compare list). Returns "
      "{label: smarm.Result} (labels \"pid\", \"pid_2\" … as the CLI's); a run that failed "
      "has its samples so far and its metrics' \"error\".");

  m.def(
      "fit",
      [](const std::string& log_path, const std::vector<std::string>& params,
         std::optional<PyScenario> scenario, const std::vector<std::string>& fit_to,
         std::optional<double> from_s, std::optional<double> to_s, int jobs,
         unsigned long long seed) {
        const Scenario base =
            scenario ? scenario->scenario()
                     : parse_scenario_document(
                           {scenario_to_json(Scenario{}), "the default scenario", {}}, {});
        std::vector<FitOutput> outputs;
        for (const auto& item : fit_to) {
          FitOutput o;
          const std::size_t colon = item.find(':');
          o.column = item.substr(0, colon);
          if (colon != std::string::npos) o.sigma = std::stod(item.substr(colon + 1));
          outputs.push_back(o);
        }
        const CsvLog log = read_csv_log_file(log_path);
        std::vector<FitParameter> fitted;
        for (const auto& p : params) fitted.push_back(parse_fit_parameter(p, base));
        FitProblem problem(base,
                           fit_data(log, outputs, log_path,
                                    from_s.value_or(-std::numeric_limits<double>::infinity()),
                                    to_s.value_or(std::numeric_limits<double>::infinity())),
                           std::move(fitted));
        FitSettings settings;
        settings.jobs = threads_of(jobs, "jobs");
        settings.seed = seed;
        std::atomic<bool> stop{false};
        settings.stop = &stop;
        FitResult result;
        run_interruptible([&] { result = fit(problem, settings); }, stop);
        py::dict out = to_python(fit_report_json(problem, result, log_path));
        out["scenario"] = PyScenario(ScenarioDocument{
            scenario_to_json(problem.scenario_at(result.values())), "the fit of " + log_path, {}});
        return out;
      },
      py::arg("log"), py::arg("params"), py::arg("scenario") = py::none(),
      py::arg("fit_to") = std::vector<std::string>{}, py::arg("from_s") = py::none(),
      py::arg("to_s") = py::none(), py::arg("jobs") = 0, py::arg("seed") = 1,
      "Fits plant parameters to a measured CSV log as `smarm fit` does (docs/"
      "identification.md): params as --param (\"plant.h0_W_per_m2K\" or "
      "\"plant.h0_W_per_m2K=10:40\", in the key's unit), fit_to as --fit-to's items "
      "(\"temperature_C\" or \"theta_deg:0.2\", the noise in the column's unit; default: every "
      "output the log has), the log's window from_s … to_s (s). Returns `smarm fit --json`'s "
      "object with \"scenario\": the fitted smarm.Scenario.");
}

}  // namespace smarm::python
