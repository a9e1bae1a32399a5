#include "python/py_simulator.hpp"

#include <cmath>
#include <optional>

#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "core/base/text.hpp"
#include "core/io/csv.hpp"
#include "core/io/session_file.hpp"
#include "python/interruptible.hpp"
#include "python/json_objects.hpp"
#include "python/run_result.hpp"

namespace py = pybind11;

namespace smarm::python {
namespace {

// The kind of live change that takes `before` to `after`, as the window's controls make them
// (one section each; several at once: settings, as an undo); nothing when they are the same.
// ScenarioError when anything else differs: a running simulation keeps its solver, output
// rate, duration and comparison (the window restarts for those).
std::optional<LiveChangeKind> change_kind(const Scenario& before, const Scenario& after,
                                          const std::string& assignment) {
  Scenario rest = after;
  rest.plant = before.plant;
  rest.controller = before.controller;
  rest.actuator = before.actuator;
  rest.reference = before.reference;
  if (!(rest == before)) {
    throw ScenarioError("set " + excerpt(assignment), "",
                        "only plant, controller, actuator and reference keys change a running "
                        "simulation (start a new Simulator for the others)");
  }
  std::vector<LiveChangeKind> kinds;
  if (!(after.plant == before.plant)) kinds.push_back(LiveChangeKind::plant);
  if (!(after.controller == before.controller)) kinds.push_back(LiveChangeKind::controller);
  if (!(after.actuator == before.actuator)) kinds.push_back(LiveChangeKind::actuator);
  if (!(after.reference == before.reference)) kinds.push_back(LiveChangeKind::reference);
  if (kinds.empty()) return std::nullopt;
  return kinds.size() == 1 ? kinds.front() : LiveChangeKind::settings;
}

// A result object over a copy of the samples (the simulator's own grow as it runs, so a
// view of them would not outlive the next advance_to()).
RunResult snapshot(const Scenario& scenario, const std::vector<Sample>& samples) {
  RunResult r;
  r.scenario = scenario;
  r.samples = samples;
  r.state_columns = controller_state_columns(std::span<const Sample>(samples));
  return r;
}

}  // namespace

class PySimulator::InUse {
 public:
  explicit InUse(std::atomic<bool>& busy) : busy_(busy) {
    if (busy_.exchange(true)) {
      throw std::runtime_error("this Simulator is running in another thread (one call at a time)");
    }
  }
  ~InUse() { busy_.store(false); }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  std::atomic<bool>& busy_;
};

PySimulator::PySimulator(const PyScenario& scenario)
    : sim_(std::make_unique<Simulator>(scenario.scenario())) {
  journal_.start = scenario.scenario();
}

void PySimulator::advance_to(double t_s) {
  const InUse in_use(busy_);
  if (!std::isfinite(t_s) || t_s < sim_->time_s()) {
    throw ScenarioError("advance_to(" + num(t_s) + ")", "",
                        "must be a time from now (" + num(sim_->time_s()) + " s) on");
  }
  std::atomic<bool> stop{false};
  sim_->set_stop_flag(&stop);
  try {
    run_interruptible([&] { sim_->advance_to(t_s, samples_); }, stop);
  } catch (...) {
    sim_->set_stop_flag(nullptr);
    throw;
  }
  sim_->set_stop_flag(nullptr);
}

void PySimulator::set(const std::string& key, py::handle value) {
  const InUse in_use(busy_);
  const std::string assignment = key + "=" + override_text(value);
  ScenarioDocument d{scenario_to_json(sim_->scenario()), "the running simulation", {}};
  apply_override(d.doc, assignment);
  const Scenario candidate = parse_scenario_document(d, {assignment});
  const std::optional<LiveChangeKind> kind = change_kind(sim_->scenario(), candidate, assignment);
  if (!kind) return;
  // As the workbench's SimulationWorker::apply(): a refused value changes nothing; a restart
  // that fails has still changed the settings, and is journalled before the error is raised.
  LiveChange change{*kind, 0.0, candidate, 0};
  std::exception_ptr failure;
  try {
    apply_change(*sim_, {}, change);
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception&) {
    failure = std::current_exception();
  }
  change.t_s = sim_->time_s();
  change.after = sim_->scenario();
  if (journal_.changes.size() < kMaxLiveChanges) journal_.changes.push_back(std::move(change));
  if (failure) std::rethrow_exception(failure);
}

double PySimulator::time_s() {
  const InUse in_use(busy_);
  return sim_->time_s();
}

RunResult PySimulator::result() {
  const InUse in_use(busy_);
  return snapshot(sim_->scenario(), samples_);
}

void PySimulator::save_session(const std::string& path) {
  const InUse in_use(busy_);
  Session s;
  s.journal = journal_;
  s.time_s = sim_->time_s();
  save_session_file(path, s);
}

void bind_simulator(py::module_& m) {
  py::class_<PySimulator>(m, "Simulator",
                          "A run stepped from Python: advance_to(t), live changes with set() "
                          "as the workbench makes them, the samples so far.")
      .def(py::init<const PyScenario&>(), py::arg("scenario"),
           "Sets the scenario's run up at t = 0 (ValueError if it is not runnable).")
      .def("advance_to", &PySimulator::advance_to, py::arg("t_s"),
           "Integrates to t_s (s, not before time_s), appending the samples at the output "
           "rate. Releases the GIL; Ctrl-C stops it at a consistent state (KeyboardInterrupt).")
      .def("set", &PySimulator::set, py::arg("key"), py::arg("value"),
           "A live change from the current time, keyed as `--set`: set(\"controller.K\", 5). "
           "Plant, controller, actuator and reference keys; ValueError (nothing changed) "
           "otherwise.")
      .def_property_readonly(
          "time_s", [](PySimulator& s) { return s.time_s(); }, "The simulated time now, s.")
      .def_property_readonly(
          "samples", [](PySimulator& s) { return sample_arrays(py::cast(s.result())); },
          "{column: numpy.ndarray} of the samples so far (a copy: the run goes on), named "
          "and in units as the CSV's columns.")
      .def("result", &PySimulator::result,
           "The samples so far as a smarm.Result (to_csv(), samples); its metrics are empty.")
      .def_property_readonly(
          "scenario",
          [](const PySimulator& s) { return to_python(scenario_to_json(s.scenario())); },
          "The settings now (after the live changes), as a scenario dict.")
      .def_property_readonly(
          "journal",
          [](const PySimulator& s) {
            py::list out;
            for (const LiveChange& c : s.journal().changes) {
              py::dict e;
              e["t_s"] = c.t_s;
              e["kind"] = std::string(live_change_name(c.kind));
              e["after"] = to_python(scenario_to_json(c.after));
              out.append(e);
            }
            return out;
          },
          "The live changes, in order: {t_s (s), kind (plant, controller, actuator, "
          "reference, settings), after (the settings from then on)}, as the workbench "
          "journals them.")
      .def("save_session", &PySimulator::save_session, py::arg("path"),
           "Writes the run as a workbench session file (docs/sessions.md): opening it "
           "re-simulates the journal to time_s.");

  m.def(
      "replay_session",
      [](const std::string& path) {
        const Session s = load_session_file(path);
        RunResult r;
        r.scenario = own_scenario(s.journal);
        std::atomic<bool> stop{false};
        run_interruptible(
            [&] {
              Simulator sim(r.scenario);
              sim.set_stop_flag(&stop);
              replay_journal(sim, s.journal, s.time_s, r.samples);
            },
            stop);
        r.state_columns = controller_state_columns(std::span<const Sample>(r.samples));
        return r;
      },
      py::arg("path"),
      "Re-simulates a session file's run to its time, each live change at its time, as the "
      "workbench does when it opens the session; a smarm.Result without metrics.");
}

}  // namespace smarm::python
