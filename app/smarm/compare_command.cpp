#include "app/smarm/compare_command.hpp"

#include <cstdio>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/figure_outputs.hpp"
#include "app/smarm/output_file.hpp"
#include "app/smarm/signals.hpp"
#include "core/study/compare.hpp"

namespace smarm::cli {

CLI::App* add_compare_command(CLI::App& app, CompareOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run 2 to 4 controllers on the same plant and reference; print their metrics");
  add_scenario_source(*cmd, opt.scenario,
                      "Start from a built-in preset (compare-step, compare-tracking, …)");
  cmd->add_option("--controller", opt.controllers,
                  "A controller to compare: TYPE or TYPE:KEY=VALUE,… (e.g. pid:Kp=2,Ki=0.5); "
                  "repeat for each; default: the scenario's compare list")
      ->type_name("SPEC");
  add_scenario_changes(*cmd, opt.scenario, "Override a scenario key", "Simulated duration, s");
  cmd->add_option("--csv", opt.csv,
                  "Write the samples, a column group per controller (- for standard output)")
      ->type_name("OUT.csv");
  cmd->add_flag("--json", opt.json, "Print the table as JSON");
  add_metrics_from(*cmd, opt.scenario);
  add_figure_options(*cmd, opt.figures, FigureKind::comparison);
  add_verify_options(*cmd, opt.verify);
  return cmd;
}

int compare_command(const CompareOptions& opt) {
  const Scenario base = build_scenario(opt.scenario);
  const double metrics_from_s = metrics_from(opt.scenario, base);
  const std::optional<VerifySettings> verify = verify_settings(opt.verify);
  std::vector<ControllerSettings> controllers;
  for (const auto& spec : opt.controllers) controllers.push_back(parse_controller_spec(spec, base));
  // The scenario's own list keeps its colours, so the figure colours each run as the window.
  std::vector<int> colours;
  if (controllers.empty()) {
    controllers = base.compare;
    colours = compare_colours_of(base);
  }
  check_comparison(base, controllers);
  // Every output is opened before the runs: a path that cannot be written fails now.
  OpenFigures figures = open_figures(opt.figures, FigureLayout::stacked, FigureKind::comparison);
  std::optional<OutputFile> csv;
  if (opt.csv) csv = open_output("--csv", *opt.csv);
  FILE* summary_out = on_standard_output(csv) ? stderr : stdout;

  auto runs = run_comparison(base, controllers, metrics_from_s, &stop_flag());
  if (stop_flag().load()) throw Interrupted(0.0);
  if (verify) {
    const int threads = static_cast<int>(runs.size()) * verify->perturbations;
    verify_comparison(base, runs, metrics_from_s, *verify, threads, &stop_flag());
  }
  for (std::size_t i = 0; i < colours.size(); ++i) runs[i].colour = colours[i];
  write_figures(figures, runs, base);
  if (csv) {
    write_comparison_csv(csv->file->stream(), runs);
    commit(*csv);
  }
  std::string text;
  if (opt.json) {
    nlohmann::json j = comparison_json(base, runs, metrics_from_s);
    if (csv && !on_standard_output(csv)) j["csv"] = *opt.csv;
    j["figures"] = figure_paths(figures);
    text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  } else {
    text = comparison_table(base, runs, metrics_from_s);
    if (csv && !on_standard_output(csv)) text += "  wrote " + *opt.csv + "\n";
    for (const auto& f : figure_paths(figures)) text += "  wrote " + f + "\n";
  }
  std::fputs(text.c_str(), summary_out);
  for (const auto& r : runs) {
    if (!r.error.empty()) {
      std::fprintf(stderr, "smarm: %s failed: %s\n", r.label.c_str(), r.error.c_str());
      return kExitSolverFailed;
    }
  }
  return 0;
}

}  // namespace smarm::cli
