// smarm: the headless command-line tool. Runs scenarios, prints metrics, writes CSV logs.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/csv.hpp"
#include "core/metrics.hpp"
#include "core/ode_system.hpp"
#include "core/presets.hpp"
#include "core/scenario.hpp"
#include "core/simulator.hpp"
#include "core/text.hpp"

namespace {

using nlohmann::json;

constexpr int kExitBadInput = 2;
constexpr int kExitSolverFailed = 3;

struct RunOptions {
  std::string file;
  std::string preset;
  std::vector<std::string> overrides;
  double duration_s = std::nan("");
  std::string csv;
  bool json_summary = false;
  double metrics_from_s = 0.0;
};

[[noreturn]] void bad_input(const std::string& message) {
  std::cerr << "smarm: error: " << message << '\n';
  std::exit(kExitBadInput);
}

// The override (from --set) that a scenario error is about, if any.
const std::string* override_for(const std::vector<std::string>& overrides, const std::string& key) {
  for (const auto& o : overrides) {
    const std::string path = o.substr(0, o.find('='));
    if (key == path || key.starts_with(path + ".") || path.starts_with(key + ".")) return &o;
  }
  return nullptr;
}

smarm::Scenario build_scenario(const RunOptions& opt) {
  std::string text;
  std::string source;
  std::filesystem::path base_dir;
  if (!opt.file.empty() && !opt.preset.empty())
    bad_input("give a scenario FILE or --preset NAME, not both");
  if (!opt.preset.empty()) {
    bool found = false;
    for (const auto& p : smarm::presets()) {
      if (p.name == opt.preset) {
        text = p.json;
        found = true;
      }
    }
    if (!found) smarm::load_preset(opt.preset);  // throws the "unknown preset" error
    source = "preset " + opt.preset;
  } else if (!opt.file.empty()) {
    std::ifstream in(opt.file, std::ios::binary);
    if (!in) throw smarm::ScenarioError(opt.file, "", "cannot open the file for reading");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    source = opt.file;
    base_dir = std::filesystem::path(opt.file).parent_path();
  } else {
    bad_input("give a scenario FILE or --preset NAME (see 'smarm presets')");
  }
  json doc = smarm::parse_json_text(text, source);
  if (!doc.is_object()) throw smarm::ScenarioError(source, "", "a scenario must be a JSON object");
  for (const auto& o : opt.overrides) smarm::apply_override(doc, o);
  if (!std::isnan(opt.duration_s)) doc["duration_s"] = opt.duration_s;
  try {
    return smarm::scenario_from_json(doc, source, base_dir);
  } catch (const smarm::ScenarioError& e) {
    if (const std::string* o = override_for(opt.overrides, e.key())) {
      throw smarm::ScenarioError("--set " + *o, e.key(), e.reason());
    }
    throw;
  }
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

int run(const RunOptions& opt) {
  const smarm::Scenario scenario = build_scenario(opt);
  if (!(opt.metrics_from_s >= 0.0) || opt.metrics_from_s > scenario.duration_s) {
    bad_input("--metrics-from " + smarm::num(opt.metrics_from_s) +
              ": must be within the run (0 … " + smarm::num(scenario.duration_s) + " s)");
  }
  std::unique_ptr<smarm::AtomicFile> csv;
  if (!opt.csv.empty()) {
    try {
      csv = std::make_unique<smarm::AtomicFile>(opt.csv);
    } catch (const std::exception& e) {
      bad_input(std::string("--csv ") + e.what());
    }
  }

  const auto start = std::chrono::steady_clock::now();
  smarm::Simulator sim(scenario);
  std::vector<smarm::Sample> samples;
  try {
    samples = sim.run_to_end();
  } catch (const smarm::SolverError& e) {
    std::cerr << "smarm: solver failed at t = " << smarm::num(e.t_s()) << " s: " << e.what()
              << '\n';
    return kExitSolverFailed;
  }
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  if (csv) {
    smarm::write_csv(csv->stream(), samples);
    try {
      csv->commit();
    } catch (const std::exception& e) {
      bad_input(std::string("--csv ") + e.what());
    }
  }

  const smarm::RunMetrics m = smarm::compute_metrics(samples, opt.metrics_from_s);
  const smarm::SolverStats stats = sim.stats();
  if (opt.json_summary) {
    json out = {{"scenario", scenario.name},
                {"duration_s", scenario.duration_s},
                {"metrics_from_s", m.from_s},
                {"rms_error_deg", number_or_null(m.rms_error_deg)},
                {"max_error_deg", number_or_null(m.max_error_deg)},
                {"peak_temperature_C", m.peak_temperature_C},
                {"energy_J", m.energy_J},
                {"saturated_fraction", m.saturated_fraction},
                {"solver_steps", stats.steps},
                {"solver_events", stats.events},
                {"wall_time_ms", wall_ms},
                {"samples", samples.size()}};
    if (csv) out["csv"] = opt.csv;
    std::cout << out.dump() << '\n';
  } else {
    auto line = [](const char* name, const std::string& value, const char* unit) {
      std::printf("  %-20s %12s %s\n", name, value.c_str(), unit);
    };
    std::printf(
        "%s: %s controller, %s s, %zu samples (metrics over t >= %s s)\n", scenario.name.c_str(),
        std::string(smarm::to_string(scenario.controller.type)).c_str(),
        smarm::num(scenario.duration_s).c_str(), samples.size(), smarm::num(m.from_s).c_str());
    line("rms_error_deg", smarm::num(m.rms_error_deg), "deg");
    line("max_error_deg", smarm::num(m.max_error_deg), "deg");
    line("peak_temperature_C", smarm::num(m.peak_temperature_C), "°C");
    line("energy_J", smarm::num(m.energy_J), "J");
    line("saturated_fraction", smarm::num(m.saturated_fraction), "");
    line("solver_steps", std::to_string(stats.steps), "");
    line("wall_time_ms", smarm::num(wall_ms), "ms");
    if (csv) std::printf("  wrote %s\n", opt.csv.c_str());
  }
  return 0;
}

int list_presets() {
  for (const auto& p : smarm::presets()) {
    const smarm::Scenario s = smarm::load_preset(p.name);
    std::printf("%-18s %s\n", std::string(p.name).c_str(), s.description.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"smarm: simulate the SMA-actuated arm and its adaptive controller, headless"};
  app.set_version_flag("--version", std::string("smarm ") + SMARM_VERSION);
  app.require_subcommand(1);
  app.footer(R"(Examples:
  smarm run --preset paper-tracking
  smarm run --preset paper-tracking --metrics-from 120 --json
  smarm run --preset step --set controller.K=5 --set controller.alpha=1 --set controller.Gamma=2
  smarm run --preset paper-tracking --set reference.period_s=20 --csv fast.csv
  smarm run my-scenario.json --duration 30 --csv out.csv
  smarm presets

Exit status: 0 success, 2 bad input (the message names the file, key and reason),
3 solver failure (the message gives the simulated time).)");

  RunOptions opt;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scenario and print its metrics");
  run_cmd->add_option("file", opt.file, "Scenario JSON file");
  run_cmd->add_option("--preset", opt.preset, "Run a built-in preset (see 'smarm presets')");
  run_cmd
      ->add_option("--set", opt.overrides,
                   "Override a scenario key, dotted path: controller.K=5, "
                   "reference.period_s=20, plant.latent_heat=true")
      ->type_name("KEY=VALUE");
  run_cmd->add_option("--duration", opt.duration_s, "Simulated duration, s (overrides duration_s)")
      ->type_name("S");
  run_cmd->add_option("--csv", opt.csv, "Write every sample to this CSV file")
      ->type_name("OUT.csv");
  run_cmd->add_flag("--json", opt.json_summary, "Print the summary as one JSON object");
  run_cmd
      ->add_option("--metrics-from", opt.metrics_from_s,
                   "Compute metrics over t >= S only (default 0)")
      ->type_name("S");
  CLI::App* presets_cmd = app.add_subcommand("presets", "List the built-in presets");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "smarm: error: " << e.what() << " (see smarm --help)\n";
    return kExitBadInput;
  }

  try {
    if (*presets_cmd) return list_presets();
    if (*run_cmd) return run(opt);
  } catch (const smarm::ScenarioError& e) {
    std::cerr << "smarm: error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const smarm::SolverError& e) {
    std::cerr << "smarm: solver failed at t = " << smarm::num(e.t_s()) << " s: " << e.what()
              << '\n';
    return kExitSolverFailed;
  } catch (const std::exception& e) {
    std::cerr << "smarm: error: " << e.what() << '\n';
    return kExitBadInput;
  }
  return 0;
}
