#include "app/smarm/run_command.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/smarm/figure_outputs.hpp"
#include "app/smarm/output_file.hpp"
#include "app/smarm/progress.hpp"
#include "core/io/csv.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/run_summary.hpp"
#include "core/study/verify.hpp"

namespace smarm::cli {

CLI::App* add_run_command(CLI::App& app, RunOptions& opt) {
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario and print its metrics");
  add_scenario_source(*cmd, opt.scenario, "Run a built-in preset (see 'smarm presets')");
  add_scenario_changes(*cmd, opt.scenario,
                       "Override a scenario key, dotted path: controller.K=5, "
                       "reference.period_s=20, plant.latent_heat=true",
                       "Simulated duration, s (overrides duration_s)");
  cmd->add_option("--csv", opt.csv, "Write every sample to this CSV file (- for standard output)")
      ->type_name("OUT.csv");
  cmd->add_flag("--json", opt.json, "Print the summary as one JSON object");
  add_metrics_from(*cmd, opt.scenario);
  add_figure_options(*cmd, opt.figures, FigureKind::run);
  add_verify_options(*cmd, opt.verify);
  return cmd;
}

int run_command(const RunOptions& opt) {
  const Scenario scenario = build_scenario(opt.scenario);
  const double metrics_from_s = metrics_from(opt.scenario, scenario);
  const std::optional<VerifySettings> verify = verify_settings(opt.verify);
  // Every output is opened before the run: a path that cannot be written fails now.
  OpenFigures figures = open_figures(opt.figures, scenario.figure_layout, FigureKind::run);
  std::optional<OutputFile> csv;
  if (opt.csv) csv = open_output("--csv", *opt.csv);
  FILE* summary_out = on_standard_output(csv) ? stderr : stdout;

  // The perturbed runs go on beside the run itself, a thread each.
  // If the run fails, `abandon` stops them before the future waits for them.
  std::atomic<bool> abandon{false};
  std::future<std::vector<PerturbedRun>> perturbed;
  if (verify) {
    perturbed = std::async(std::launch::async, [&] {
      return run_perturbations(scenario, metrics_from_s, *verify, verify->perturbations, &abandon);
    });
  }
  struct Abandon {
    std::atomic<bool>& flag;
    ~Abandon() { flag = true; }
  } abandon_on_exit{abandon};
  const auto start = std::chrono::steady_clock::now();
  Simulator sim(scenario);
  // The samples stream through the metrics and into the CSV as they are made: memory stays
  // constant in the run's length. Only a figure, which draws them all, keeps them.
  MetricsAccumulator metrics(metrics_from_s);
  std::optional<CsvWriter> writer;
  if (csv) writer.emplace(csv->file->stream(), controller_state_columns(scenario.controller.type));
  std::vector<Sample> samples;
  const bool keep = !figures.outputs.empty();
  {
    RunProgress progress(scenario.duration_s);
    sim.stream_to_end(
        [&](const Sample& s) {
          metrics.add(s);
          if (writer) writer->write(s);
          if (keep) samples.push_back(s);
        },
        [&](double t) { progress.at(t); });
  }
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  // Figures first: if one cannot be written, no CSV is left either (it is still a
  // temporary until commit()).
  write_figures(figures, samples, scenario);
  if (csv) commit(*csv);
  RunSummary summary = summarize(scenario, metrics, sim.stats(), wall_ms);
  summary.grazings = sim.grazings();
  if (verify) summary.verdict = verdict_of(summary.metrics, perturbed.get(), scenario, *verify);
  if (csv && !on_standard_output(csv)) summary.csv = *opt.csv;
  summary.figures = figure_paths(figures);
  const std::string text =
      opt.json
          ? summary_json(summary).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
                "\n"
          : summary_text(summary);
  std::fputs(text.c_str(), summary_out);
  return 0;
}

}  // namespace smarm::cli
