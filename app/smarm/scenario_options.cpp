#include "app/smarm/scenario_options.hpp"

#include <CLI/CLI.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/option_values.hpp"
#include "core/base/text.hpp"

namespace smarm::cli {

void add_scenario_source(CLI::App& cmd, ScenarioOptions& o, const std::string& preset_help) {
  cmd.add_option("file", o.file, "Scenario JSON file");
  cmd.add_option("--preset", o.preset, preset_help);
}

void add_scenario_changes(CLI::App& cmd, ScenarioOptions& o, const std::string& set_help,
                          const std::string& duration_help) {
  cmd.add_option("--set", o.overrides, set_help)->type_name("KEY=VALUE");
  if (!duration_help.empty()) {
    cmd.add_option("--duration", o.duration, duration_help)->type_name("S");
  }
}

void add_metrics_from(CLI::App& cmd, ScenarioOptions& o, const std::string& help) {
  cmd.add_option("--metrics-from", o.metrics_from, help)->type_name("S");
}

ScenarioDocument load_document(const ScenarioOptions& o) {
  ScenarioDocument d = load_scenario_document(o.file, o.preset, o.overrides);
  if (!o.duration.empty()) d.doc["duration_s"] = parse_seconds("--duration", o.duration);
  return d;
}

Scenario parse_document(const ScenarioDocument& d, const ScenarioOptions& o) {
  try {
    return parse_scenario_document(d, o.overrides);
  } catch (const ScenarioError& e) {
    if (!o.duration.empty() && e.key() == "duration_s") {
      throw ScenarioError("--duration " + o.duration, "", e.reason());
    }
    throw;
  }
}

Scenario build_scenario(const ScenarioOptions& o) { return parse_document(load_document(o), o); }

double metrics_from(const ScenarioOptions& o, const Scenario& s, bool check_duration) {
  if (o.metrics_from.empty()) {
    if (check_duration && s.metrics_from_s > s.duration_s) {
      throw BadInput("metrics_from_s: " + num(s.metrics_from_s) + " s is beyond the run (0 … " +
                     num(s.duration_s) + " s); give --metrics-from");
    }
    return s.metrics_from_s;
  }
  const double v = parse_seconds("--metrics-from", o.metrics_from);
  if (!(v >= 0.0) || (check_duration && v > s.duration_s)) {
    throw BadInput("--metrics-from " + o.metrics_from + ": must be within the run (0 … " +
                   num(s.duration_s) + " s)");
  }
  return v;
}

}  // namespace smarm::cli
