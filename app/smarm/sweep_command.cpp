#include "app/smarm/sweep_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include <CLI/CLI.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/option_values.hpp"
#include "app/smarm/output_file.hpp"
#include "app/smarm/progress.hpp"
#include "app/smarm/signals.hpp"
#include "core/base/file_io.hpp"
#include "core/io/figure_plugin.hpp"
#include "core/study/quantile_table.hpp"
#include "core/study/sweep.hpp"
#include "core/study/sweep_map.hpp"
#include "core/study/sweep_plan.hpp"
#include "core/study/sweep_shard.hpp"

namespace smarm::cli {

CLI::App* add_sweep_command(CLI::App& app, SweepOptions& opt) {
  CLI::App* cmd =
      app.add_subcommand("sweep", "Run a grid of scenarios in parallel, one CSV row per run");
  add_scenario_source(*cmd, opt.scenario, "Start from a built-in preset");
  cmd->add_option("--grid", opt.grids,
                  "KEY=FROM:TO:N: N evenly spaced values from FROM to TO inclusive; "
                  "several --grid form a product")
      ->type_name("KEY=FROM:TO:N");
  cmd->add_option("--sample", opt.sampled,
                  "KEY=LAW: a key drawn for each of --samples runs (per grid point): "
                  "normal:MEAN:SD, uniform:LO:HI, lognormal:MEDIAN:SIGMA, or LAW:10% about the "
                  "scenario's value")
      ->type_name("KEY=LAW:…");
  cmd->add_option("--samples", opt.samples, "Monte Carlo draws per grid point")->type_name("N");
  cmd->add_option("--seed", opt.seed,
                  "Seed of the draws (default 1); a run's draws depend on the seed, its "
                  "sample number and the key only")
      ->type_name("S");
  cmd->add_option("--shard", opt.shard,
                  "Run the K-th of N contiguous slices of the sweep (auto/N: K is the Slurm "
                  "job array task's id); smarm merge joins the shards' CSVs")
      ->type_name("K/N|auto/N");
  add_scenario_changes(*cmd, opt.scenario, "Override a scenario key for every run", "");
  cmd->add_option("--jobs", opt.jobs, "Threads (default 0: all cores; at most 256)")
      ->type_name("N");
  cmd->add_option("--csv", opt.csv, "Write the rows here (default -: standard output)")
      ->type_name("OUT.csv");
  add_metrics_from(*cmd, opt.scenario,
                   "Metrics over t >= S only (default: the scenario's metrics_from_s, 0)");
  add_verify_options(*cmd, opt.verify);
  cmd->add_option("--map", opt.map,
                  "Draw a two-axis grid as a heat map of METRIC (png, svg or pdf by the "
                  "extension), the cells --verify finds sensitive hatched")
      ->expected(2)
      ->type_name("METRIC OUT.png");
  return cmd;
}

int sweep_command(const SweepOptions& opt) {
  const ScenarioDocument d = load_document(opt.scenario);
  const Scenario base = parse_document(d, opt.scenario);
  if (opt.grids.empty() && opt.sampled.empty()) {
    throw BadInput("give at least one --grid KEY=FROM:TO:N or --sample KEY=LAW:…");
  }
  const int jobs = parse_jobs(opt.jobs);
  SweepPlan plan = plan_sweep(base, opt.grids, opt.sampled);
  if (!plan.sampled.empty()) {
    if (opt.samples.empty()) throw BadInput("--sample needs --samples N (how many draws)");
    plan.samples = parse_count("--samples", opt.samples, 1, 1000000, "1 … 10^6 draws");
    plan.seed = parse_count("--seed", opt.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                            "a whole number");
  } else if (!opt.samples.empty()) {
    throw BadInput("--samples " + opt.samples + ": nothing to sample (give --sample KEY=LAW:…)");
  }
  check_sweep_size(plan);
  std::optional<std::pair<std::size_t, std::size_t>> shard;
  if (opt.shard) shard = parse_shard(*opt.shard);
  const std::optional<VerifySettings> verify = verify_settings(opt.verify);
  // A map's file and the plug-in that draws it are checked before anything runs.
  std::optional<OutputFile> map_file;
  HeatMapRenderer draw_map = nullptr;
  std::optional<FigureFormat> map_format;
  if (!opt.map.empty()) {
    const std::string& metric = opt.map[0];
    if (shard) throw BadInput("--map with --shard: a shard holds part of the grid (map the merge)");
    try {
      check_sweep_map(plan, metric);
    } catch (const std::invalid_argument& e) {
      throw BadInput(e.what());
    }
    map_format = figure_format_for(opt.map[1]);
    if (!map_format) throw BadInput("--map " + opt.map[1] + ": expected a .png, .svg or .pdf file");
    try {
      draw_map = load_heat_map_renderer();
    } catch (const FileError& e) {
      throw BadInput(std::string("--map: ") + e.what());
    }
    map_file = open_output("--map", opt.map[1]);
  }
  const std::string& from = opt.scenario.metrics_from;
  if (!from.empty() && !(parse_seconds("--metrics-from", from) >= 0.0)) {
    throw BadInput("--metrics-from: must not be negative");
  }
  // A sweep over the duration checks --metrics-from against each run's.
  const double metrics_from_s = metrics_from(opt.scenario, base, !plan.varies("duration_s"));
  OutputFile csv = opt.csv ? open_output("--csv", *opt.csv) : open_output("", "-");
  Sweep sw(d.doc, d.source, d.base_dir, plan, metrics_from_s);
  sw.set_verify(verify);
  std::optional<ShardHead> head;
  if (shard) head = shard_head(sw, shard->first, shard->second);
  const std::size_t first = head ? head->begin : 0;
  const std::size_t last = head ? head->end : sw.size();
  const int threads =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), last - first));
  if (shard && first == last) {
    std::fprintf(stderr, "sweep: shard %zu/%zu has none of the %zu runs (more shards than runs)\n",
                 shard->first, shard->second, sw.size());
  } else if (shard) {
    std::fprintf(stderr, "sweep: shard %zu/%zu, runs %zu … %zu of %zu on %d thread%s\n",
                 shard->first, shard->second, first, last - 1, sw.size(), threads,
                 threads == 1 ? "" : "s");
  } else {
    const std::string each =
        verify ? ", each with " + std::to_string(verify->perturbations) + " perturbations" : "";
    std::fprintf(stderr, "sweep: %zu runs%s on %d thread%s\n", sw.size(), each.c_str(), threads,
                 threads == 1 ? "" : "s");
  }
  SweepProgress progress;
  const auto clock_start = std::chrono::steady_clock::now();
  stop_on_interrupt();
  const auto& rows = sw.run(
      jobs, stop_flag(),
      [&](std::size_t done, std::size_t total, std::size_t failed) {
        progress(done, total, failed);
      },
      first, last);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  die_on_interrupt();
  const SweepTally runs = tally(rows);
  if (head) {
    write_shard_csv(csv.file->stream(), shard_file(sw, rows, *head));
  } else {
    write_sweep_csv(csv.file->stream(), sw, rows);
  }
  if (map_file && !stop_flag().load()) {
    FigureRequest request;
    request.format = *map_format;
    request.width_px = 1400;
    request.height_px = 1100;
    map_file->file->write(draw_map(sweep_heat_map(sw, rows, base, opt.map[0]), request));
    commit(*map_file);
  }
  commit(csv);
  const bool to_file = !csv.file->is_standard_output();
  if (!plan.sampled.empty()) {
    // A Monte Carlo study: the spread of each metric over the runs (to standard output when
    // the rows went to a file, else beside the progress).
    std::fputs(quantile_table(metric_spread(rows)).c_str(), to_file ? stdout : stderr);
  }
  if (stop_flag().load()) {
    if (progress.tty()) std::fprintf(stderr, "\n");
    std::fprintf(stderr, "sweep: interrupted; kept the %zu of %zu runs that finished\n",
                 runs.finished, last - first);
    return kExitInterrupted;
  }
  const std::string sensitive =
      verify ? ", " + std::to_string(runs.sensitive) + " sensitive" : std::string();
  if (map_file) std::fprintf(stderr, "sweep: wrote the map %s\n", map_file->path.c_str());
  std::fprintf(stderr, "sweep: %zu runs, %zu failed%s, %.1f s (%.0f runs/s)%s%s\n", runs.finished,
               runs.failed, sensitive.c_str(), wall_s,
               wall_s > 0.0 ? static_cast<double>(runs.finished) / wall_s : 0.0,
               to_file ? ", wrote " : "", to_file ? csv.path.c_str() : "");
  return 0;
}

}  // namespace smarm::cli
