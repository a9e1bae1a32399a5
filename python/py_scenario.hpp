// smarm.Scenario: a scenario as the command line assembles it (core/scenario/
// scenario_document.hpp): the JSON of a preset, a file or a text, with `scenario[KEY] = VALUE`
// applied as `--set KEY=VALUE` is, so that the keys, the checks and the messages are the CLI's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/scenario/scenario.hpp"
#include "core/scenario/scenario_document.hpp"

namespace smarm::python {

class PyScenario {
 public:
  /// Parses and validates the document; ScenarioError naming its source.
  PyScenario(ScenarioDocument document, std::vector<std::string> overrides = {});

  static PyScenario preset(const std::string& name);
  static PyScenario load(const std::string& path);
  static PyScenario from_json(const std::string& text, const std::string& source);

  /// Every key, explicitly (core's scenario_to_json), as indented JSON text.
  std::string to_json() const;
  /// `--set KEY=VALUE`: applied to a copy of the document, which replaces this one only when
  /// the whole scenario is still valid; ScenarioError("--set KEY=VALUE", …) otherwise.
  void set(const std::string& key, pybind11::handle value);
  /// The value at a dotted key of the full scenario (defaults included); KeyError if none.
  pybind11::object get(const std::string& key) const;

  const Scenario& scenario() const { return scenario_; }
  const ScenarioDocument& document() const { return document_; }
  const std::vector<std::string>& overrides() const { return overrides_; }

  /// The scenario with duration_s replaced, where `duration_s` is given, its error (on the
  /// duration) naming `duration=…` as the CLI's names `--duration …`.
  Scenario with_duration(std::optional<double> duration_s) const;

 private:
  ScenarioDocument document_;
  std::vector<std::string> overrides_;
  Scenario scenario_;
};

/// Where a run's metrics start: `metrics_from_s`, or the scenario's metrics_from_s; checked
/// to be within the run as `smarm run --metrics-from` checks it (ScenarioError otherwise).
double metrics_start(const Scenario& s, std::optional<double> metrics_from_s);

/// Registers smarm.Scenario and smarm.presets().
void bind_scenario(pybind11::module_& m);

}  // namespace smarm::python
