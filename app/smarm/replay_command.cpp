#include "app/smarm/replay_command.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include <CLI/CLI.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/figure_outputs.hpp"
#include "core/io/csv.hpp"

namespace smarm::cli {

CLI::App* add_replay_command(CLI::App& app, ReplayOptions& opt) {
  CLI::App* cmd = app.add_subcommand("replay", "Render the figure of a saved CSV log");
  cmd->add_option("log", opt.log, "CSV log (smarm's, or any with t_s and theta_deg)")->required();
  add_figure_options(*cmd, opt.figures, FigureKind::run);
  return cmd;
}

int replay_command(const ReplayOptions& opt) {
  if (!opt.figures.any()) throw BadInput("replay: give --png, --svg or --pdf (what to render)");
  Scenario scenario;
  const std::filesystem::path sidecar = scenario_sidecar_path(opt.log);
  std::error_code ec;
  if (std::filesystem::exists(sidecar, ec)) {
    scenario = load_scenario_file(sidecar);
  } else {
    scenario.name = std::filesystem::path(opt.log).stem().string();
    scenario.description = "replay of " + opt.log;
  }
  OpenFigures figures = open_figures(opt.figures, scenario.figure_layout, FigureKind::run);
  CsvLog log;
  try {
    log = read_csv_log_file(opt.log);
  } catch (const std::exception& e) {
    throw BadInput(e.what());
  }
  write_figures(figures, log.samples, scenario);
  for (const auto& f : figure_paths(figures)) std::printf("wrote %s\n", f.c_str());
  return 0;
}

}  // namespace smarm::cli
