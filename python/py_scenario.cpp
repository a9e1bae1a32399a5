#include "python/py_scenario.hpp"

#include <cmath>

#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "core/base/text.hpp"
#include "core/scenario/presets.hpp"
#include "python/json_objects.hpp"

namespace py = pybind11;

namespace smarm::python {
namespace {

std::string shortest(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

}  // namespace

PyScenario::PyScenario(ScenarioDocument document, std::vector<std::string> overrides)
    : document_(std::move(document)),
      overrides_(std::move(overrides)),
      scenario_(parse_scenario_document(document_, overrides_)) {}

PyScenario PyScenario::preset(const std::string& name) {
  return PyScenario(load_scenario_document("", name, {}));
}

PyScenario PyScenario::load(const std::string& path) {
  return PyScenario(load_scenario_document(path, "", {}));
}

PyScenario PyScenario::from_json(const std::string& text, const std::string& source) {
  ScenarioDocument d;
  d.source = source;
  d.doc = parse_json_text(text, source);
  if (!d.doc.is_object()) throw ScenarioError(source, "", "a scenario must be a JSON object");
  return PyScenario(std::move(d));
}

std::string PyScenario::to_json() const { return scenario_to_json(scenario_).dump(2) + "\n"; }

void PyScenario::set(const std::string& key, py::handle value) {
  const std::string assignment = key + "=" + override_text(value);
  ScenarioDocument d = document_;
  apply_override(d.doc, assignment);
  std::vector<std::string> overrides = overrides_;
  overrides.push_back(assignment);
  // The newest first: an error is blamed on this assignment, not an earlier one of the key.
  const std::vector<std::string> newest_first(overrides.rbegin(), overrides.rend());
  Scenario parsed = parse_scenario_document(d, newest_first);
  document_ = std::move(d);
  overrides_ = std::move(overrides);
  scenario_ = std::move(parsed);
}

py::object PyScenario::get(const std::string& key) const {
  const nlohmann::json full = scenario_to_json(scenario_);
  const nlohmann::json* node = find_key(full, key);
  if (!node) throw py::key_error(excerpt(key) + ": no such scenario key");
  return to_python(*node);
}

Scenario PyScenario::with_duration(std::optional<double> duration_s) const {
  if (!duration_s) return scenario_;
  ScenarioDocument d = document_;
  d.doc["duration_s"] = *duration_s;
  try {
    return parse_scenario_document(d, overrides_);
  } catch (const ScenarioError& e) {
    if (e.key() == "duration_s")
      throw ScenarioError("duration=" + shortest(*duration_s), "", e.reason());
    throw;
  }
}

double metrics_start(const Scenario& s, std::optional<double> metrics_from_s) {
  if (!metrics_from_s) {
    if (s.metrics_from_s > s.duration_s) {
      throw ScenarioError("metrics_from_s", "",
                          num(s.metrics_from_s) + " s is beyond the run (0 … " + num(s.duration_s) +
                              " s); give metrics_from");
    }
    return s.metrics_from_s;
  }
  const double v = *metrics_from_s;
  if (!(v >= 0.0) || v > s.duration_s) {
    throw ScenarioError("metrics_from=" + shortest(v), "",
                        "must be within the run (0 … " + num(s.duration_s) + " s)");
  }
  return v;
}

void bind_scenario(py::module_& m) {
  m.def(
      "presets",
      [] {
        std::vector<std::string> names;
        for (const Preset& p : presets()) names.emplace_back(p.name);
        return names;
      },
      "The names of the built-in presets, as `smarm presets` lists them.");

  py::class_<PyScenario>(m, "Scenario",
                         "Everything that defines a run (docs/model.md, \"Scenario files\"). "
                         "Keys are the dotted paths of `smarm run --set`; values are in the "
                         "units their names end with (_s seconds, _V volts, _C °C, _deg "
                         "degrees …).")
      .def_static("preset", &PyScenario::preset, py::arg("name"),
                  "A built-in preset by name (see presets()); ValueError if there is none.")
      .def_static("load", &PyScenario::load, py::arg("path"),
                  "A scenario JSON file; relative table files are found beside it.")
      .def_static("from_json", &PyScenario::from_json, py::arg("text"),
                  py::arg("source") = "<json>",
                  "A scenario from JSON text; `source` names it in error messages.")
      .def("to_json", &PyScenario::to_json,
           "Every key, explicitly, as JSON text (what a scenario file holds; "
           "`smarm run FILE` runs it).")
      .def("__setitem__", &PyScenario::set, py::arg("key"), py::arg("value"),
           "As `--set KEY=VALUE`: scenario[\"controller.K\"] = 5. ValueError with the CLI's "
           "message when the key or value is not valid; the scenario is then unchanged.")
      .def("__getitem__", &PyScenario::get, py::arg("key"),
           "The value at a dotted key, defaults included: scenario[\"controller.K\"].")
      .def(
          "copy", [](const PyScenario& s) { return s; }, "An independent copy.")
      .def("__copy__", [](const PyScenario& s) { return s; })
      .def(
          "__deepcopy__", [](const PyScenario& s, py::dict) { return s; }, py::arg("memo"))
      .def_property_readonly(
          "name", [](const PyScenario& s) { return s.scenario().name; }, "The scenario's name.")
      .def_property_readonly(
          "duration_s", [](const PyScenario& s) { return s.scenario().duration_s; },
          "Simulated duration, s.")
      .def_property_readonly(
          "controller", [](const PyScenario& s) { return s.scenario().controller.type; },
          "The controller's type (adaptive, pid, sliding_mode, open_loop …).")
      .def_property_readonly(
          "overrides", [](const PyScenario& s) { return s.overrides(); },
          "The KEY=VALUE changes made so far, in order, as `--set` would give them.")
      .def("__repr__", [](const PyScenario& s) {
        return "<smarm.Scenario " + s.scenario().name + " (" + s.document().source + "), " +
               s.scenario().controller.type + ", " + num(s.scenario().duration_s) + " s>";
      });
}

}  // namespace smarm::python
