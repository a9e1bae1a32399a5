// smarm: the headless command-line tool. Runs scenarios, prints metrics, writes CSV logs.
#include <unistd.h>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/io/csv.hpp"
#include "core/io/figure_plugin.hpp"
#include "core/scenario/presets.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/scenario_document.hpp"
#include "core/sim/metrics.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/ode_system.hpp"
#include "core/study/compare.hpp"
#include "core/study/paper.hpp"
#include "core/study/quantile_table.hpp"
#include "core/study/run_summary.hpp"
#include "core/study/sweep.hpp"
#include "smarm_version.hpp"

namespace {

using nlohmann::json;

constexpr int kExitBadInput = 2;
constexpr int kExitSolverFailed = 3;
constexpr int kExitInterrupted = 130;
// More threads than this only share the same cores; thousands would exhaust the process.
constexpr int kMaxJobs = 256;

/// Bad input, or an output that cannot be written: one line on stderr, exit status 2. Thrown,
/// never std::exit(), so every open output file removes its temporary on the way out.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Ctrl-C, kill, a closed terminal or pipe: remove the temporaries, then die of the signal.
extern "C" void remove_temporaries_and_die(int sig) {
  smarm::remove_temporaries_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void clean_up_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE})
    std::signal(sig, remove_temporaries_and_die);
}

// A number option, read strictly: "0.1+0.2", "nan" or "10s" are refused by name.
double parse_seconds(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw BadInput(option + " " + text + ": expected a number of seconds");
  }
  return v;
}

/// --metrics-from, or without it the scenario's metrics_from_s; within the run (when
/// `duration_s` is known: a sweep over the duration checks each run instead).
double metrics_from(const std::string& option, const smarm::Scenario& s,
                    bool check_duration = true) {
  if (option.empty()) {
    if (check_duration && s.metrics_from_s > s.duration_s) {
      throw BadInput("metrics_from_s: " + smarm::num(s.metrics_from_s) +
                     " s is beyond the run (0 … " + smarm::num(s.duration_s) +
                     " s); give --metrics-from");
    }
    return s.metrics_from_s;
  }
  const double v = parse_seconds("--metrics-from", option);
  if (!(v >= 0.0) || (check_duration && v > s.duration_s)) {
    throw BadInput("--metrics-from " + option + ": must be within the run (0 … " +
                   smarm::num(s.duration_s) + " s)");
  }
  return v;
}

struct FigureRequest {
  std::string png;
  std::string svg;
  std::string pdf;
  std::string size = "1200x1500";
  std::string layout;  ///< Empty: the scenario's figure_layout.
  bool any() const { return !png.empty() || !svg.empty() || !pdf.empty(); }
};

// One output of a command, opened before any work so that a path that cannot be written
// fails at once, and written whole at the end.
struct Output {
  std::string option;  ///< "--csv", "--png", …: what an error names.
  std::string path;
  std::unique_ptr<smarm::AtomicFile> file;
};

// `option` may be empty (the default standard output of a sweep).
Output open_output(const std::string& option, const std::string& path) {
  try {
    return {option, path, std::make_unique<smarm::AtomicFile>(path)};
  } catch (const smarm::FileError& e) {
    throw BadInput(option.empty() ? e.what() : option + " " + e.what());
  }
}

void commit(Output& o) {
  try {
    o.file->commit();
  } catch (const smarm::FileError& e) {
    throw BadInput(o.option.empty() ? e.what() : o.option + " " + e.what());
  }
}

struct OpenFigures {
  std::vector<std::pair<Output, smarm::FigureRequest>> outputs;
};

// Checks the figure options and opens their files, before any work.
OpenFigures open_figures(const FigureRequest& f, smarm::FigureLayout default_layout) {
  OpenFigures open;
  if (!f.any()) return open;
  smarm::FigureLayout layout = default_layout;
  if (!f.layout.empty()) {
    const auto l = smarm::figure_layout_from_string(f.layout);
    if (!l) throw BadInput("--layout " + f.layout + ": expected stacked, xy or both");
    layout = *l;
  }
  const auto size = smarm::parse_figure_size(f.size);
  if (!size) {
    throw BadInput("--size " + f.size +
                   ": expected WIDTHxHEIGHT in pixels, e.g. 1600x1200 (100 … 20000)");
  }
  const std::tuple<const std::string*, const char*, const char*, smarm::FigureFormat> wanted[] = {
      {&f.png, "--png", ".png", smarm::FigureFormat::png},
      {&f.svg, "--svg", ".svg", smarm::FigureFormat::svg},
      {&f.pdf, "--pdf", ".pdf", smarm::FigureFormat::pdf}};
  for (const auto& [path, option, ext, format] : wanted) {
    if (path->empty()) continue;
    if (smarm::figure_format_for(*path) != format) {
      throw BadInput(std::string(option) + " " + *path + ": the file name must end in " + ext);
    }
    smarm::FigureRequest request;
    request.format = format;
    request.width_px = size->first;
    request.height_px = size->second;
    request.layout = layout;
    open.outputs.emplace_back(open_output(option, *path), request);
  }
  // The plotting plug-in, loaded now so that a missing one fails before the run.
  try {
    smarm::load_figure_renderer();
  } catch (const smarm::FileError& e) {
    throw BadInput(std::string("--png/--svg/--pdf: ") + e.what());
  }
  return open;
}

// Renders the figures into their open files and commits them together at the end, so a
// failure leaves no figure of this run behind.
void write_figures(OpenFigures& open, const std::vector<smarm::Sample>& samples,
                   const smarm::Scenario& scenario) {
  if (open.outputs.empty()) return;
  std::vector<smarm::FigureRequest> requests;
  for (const auto& [out, request] : open.outputs) requests.push_back(request);
  std::vector<std::string> files;
  try {
    files = smarm::load_figure_renderer()(samples, scenario, requests);
  } catch (const std::exception& e) {
    throw BadInput(open.outputs.front().first.option + " " + open.outputs.front().first.path +
                   ": " + e.what());
  }
  for (std::size_t i = 0; i < files.size(); ++i) open.outputs[i].first.file->write(files[i]);
  for (auto& [out, request] : open.outputs) commit(out);
}

std::vector<std::string> figure_paths(const OpenFigures& open) {
  std::vector<std::string> paths;
  for (const auto& [out, request] : open.outputs) paths.push_back(out.path);
  return paths;
}

struct RunOptions {
  FigureRequest figures;
  std::string file;
  std::string preset;
  std::vector<std::string> overrides;
  std::string duration;
  std::optional<std::string> csv;
  bool json_summary = false;
  std::string metrics_from;  ///< Empty: the scenario's metrics_from_s.
};

smarm::Scenario build_scenario(const RunOptions& opt) {
  smarm::ScenarioDocument d = smarm::load_scenario_document(opt.file, opt.preset, opt.overrides);
  if (!opt.duration.empty()) d.doc["duration_s"] = parse_seconds("--duration", opt.duration);
  try {
    return smarm::parse_scenario_document(d, opt.overrides);
  } catch (const smarm::ScenarioError& e) {
    if (!opt.duration.empty() && e.key() == "duration_s") {
      throw smarm::ScenarioError("--duration " + opt.duration, "", e.reason());
    }
    throw;
  }
}

// Shows how far a long run has got: on a terminal a line that updates, otherwise a line
// every 10 %. Quiet for runs that end within two seconds.
class Progress {
 public:
  explicit Progress(double total_s)
      : total_s_(total_s), start_(std::chrono::steady_clock::now()), tty_(isatty(2) != 0) {}
  ~Progress() {
    if (shown_ && tty_) std::fprintf(stderr, "\n");
  }
  void at(double t_s) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (wall < 2.0) return;
    const int percent = static_cast<int>(100.0 * t_s / total_s_);
    if (tty_) {
      std::fprintf(stderr, "\rsmarm: t = %s of %s s (%d %%), %.0f s so far",
                   smarm::num(t_s).c_str(), smarm::num(total_s_).c_str(), percent, wall);
    } else if (percent >= last_percent_ + 10) {
      std::fprintf(stderr, "smarm: t = %s of %s s (%d %%)\n", smarm::num(t_s).c_str(),
                   smarm::num(total_s_).c_str(), percent);
      last_percent_ = percent;
    } else {
      return;
    }
    shown_ = true;
    std::fflush(stderr);
  }

 private:
  double total_s_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  bool shown_ = false;
  int last_percent_ = 0;
};

int run(const RunOptions& opt) {
  const smarm::Scenario scenario = build_scenario(opt);
  const double metrics_from_s = metrics_from(opt.metrics_from, scenario);
  // Every output is opened before the run: a path that cannot be written fails now.
  OpenFigures figures = open_figures(opt.figures, scenario.figure_layout);
  std::optional<Output> csv;
  if (opt.csv) csv = open_output("--csv", *opt.csv);
  // With the samples on standard output, the summary goes to standard error.
  const bool csv_on_stdout = csv && csv->file->is_standard_output();
  FILE* summary_out = csv_on_stdout ? stderr : stdout;

  const auto start = std::chrono::steady_clock::now();
  smarm::Simulator sim(scenario);
  // The samples stream through the metrics and into the CSV as they are made: memory stays
  // constant in the run's length. Only a figure, which draws them all, keeps them.
  smarm::MetricsAccumulator metrics(metrics_from_s);
  std::optional<smarm::CsvWriter> writer;
  if (csv) {
    writer.emplace(csv->file->stream(), smarm::controller_state_columns(scenario.controller.type));
  }
  std::vector<smarm::Sample> samples;
  const bool keep = !figures.outputs.empty();
  {
    Progress progress(scenario.duration_s);
    sim.stream_to_end(
        [&](const smarm::Sample& s) {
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
  smarm::RunSummary summary = smarm::summarize(scenario, metrics, sim.stats(), wall_ms);
  if (csv && !csv_on_stdout) summary.csv = *opt.csv;
  summary.figures = figure_paths(figures);
  const std::string text =
      opt.json_summary
          ? smarm::summary_json(summary).dump(-1, ' ', false, json::error_handler_t::replace) + "\n"
          : smarm::summary_text(summary);
  std::fputs(text.c_str(), summary_out);
  return 0;
}

std::atomic<bool> g_stop{false};

extern "C" void on_interrupt(int) { g_stop.store(true); }

struct CompareOptions {
  RunOptions run;
  std::vector<std::string> controllers;  ///< TYPE[:KEY=VALUE,…]
};

int compare(const CompareOptions& opt) {
  const smarm::Scenario base = build_scenario(opt.run);
  const double metrics_from_s = metrics_from(opt.run.metrics_from, base);
  std::vector<smarm::ControllerSettings> controllers;
  for (const auto& spec : opt.controllers) {
    controllers.push_back(smarm::parse_controller_spec(spec, base));
  }
  if (controllers.empty()) controllers = base.compare;
  smarm::check_comparison(base, controllers);
  // Every output is opened before the runs: a path that cannot be written fails now.
  OpenFigures figures = open_figures(opt.run.figures, smarm::FigureLayout::stacked);
  if (!figures.outputs.empty()) {
    try {
      smarm::load_comparison_renderer();
    } catch (const smarm::FileError& e) {
      throw BadInput(std::string("--png/--svg/--pdf: ") + e.what());
    }
  }
  std::optional<Output> csv;
  if (opt.run.csv) csv = open_output("--csv", *opt.run.csv);
  const bool csv_on_stdout = csv && csv->file->is_standard_output();
  FILE* summary_out = csv_on_stdout ? stderr : stdout;

  const auto runs = smarm::run_comparison(base, controllers, metrics_from_s, &g_stop);
  if (g_stop.load()) throw smarm::Interrupted(0.0);
  if (!figures.outputs.empty()) {
    std::vector<std::vector<smarm::Sample>> samples;
    std::vector<std::string> labels;
    for (const auto& r : runs) {
      samples.push_back(r.samples);
      labels.push_back(r.label);
    }
    std::vector<smarm::FigureRequest> requests;
    for (const auto& [out, request] : figures.outputs) requests.push_back(request);
    std::vector<std::string> files;
    try {
      files = smarm::load_comparison_renderer()(samples, labels, base, requests);
    } catch (const std::exception& e) {
      throw BadInput(figures.outputs.front().first.option + " " +
                     figures.outputs.front().first.path + ": " + e.what());
    }
    for (std::size_t i = 0; i < files.size(); ++i) figures.outputs[i].first.file->write(files[i]);
    for (auto& [out, request] : figures.outputs) commit(out);
  }
  if (csv) {
    smarm::write_comparison_csv(csv->file->stream(), runs);
    commit(*csv);
  }
  std::string text;
  if (opt.run.json_summary) {
    json j = smarm::comparison_json(base, runs, metrics_from_s);
    if (csv && !csv_on_stdout) j["csv"] = *opt.run.csv;
    j["figures"] = figure_paths(figures);
    text = j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  } else {
    text = smarm::comparison_table(base, runs, metrics_from_s);
    if (csv && !csv_on_stdout) text += "  wrote " + *opt.run.csv + "\n";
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

struct ReplayOptions {
  std::string log;
  FigureRequest figures;
};

int replay(const ReplayOptions& opt) {
  if (!opt.figures.any()) throw BadInput("replay: give --png, --svg or --pdf (what to render)");
  // The scenario saved beside the log (OUT.scenario.json), for limits, names and the layout.
  smarm::Scenario scenario;
  const std::filesystem::path sidecar = smarm::scenario_sidecar_path(opt.log);
  std::error_code ec;
  if (std::filesystem::exists(sidecar, ec)) {
    scenario = smarm::load_scenario_file(sidecar);
  } else {
    scenario.name = std::filesystem::path(opt.log).stem().string();
    scenario.description = "replay of " + opt.log;
  }
  OpenFigures figures = open_figures(opt.figures, scenario.figure_layout);
  smarm::CsvLog log;
  try {
    log = smarm::read_csv_log_file(opt.log);
  } catch (const std::exception& e) {
    throw BadInput(e.what());
  }
  write_figures(figures, log.samples, scenario);
  for (const auto& f : figure_paths(figures)) std::printf("wrote %s\n", f.c_str());
  return 0;
}

struct SweepOptions {
  std::string file;
  std::string preset;
  std::vector<std::string> grids;
  std::vector<std::string> sampled;  ///< --sample KEY=LAW:…
  std::string samples;               ///< --samples N
  std::string seed = "1";
  std::string shard;  ///< K/N or auto; empty: the whole sweep
  std::vector<std::string> overrides;
  std::string jobs = "0";
  std::optional<std::string> csv;
  std::string metrics_from;  ///< Empty: the scenario's metrics_from_s.
};

int parse_jobs(const std::string& text) {
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v < 0) {
    throw BadInput("--jobs " + text + ": expected 0 (all cores) or a number of threads");
  }
  if (v == 0) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (v > kMaxJobs) {
    std::fprintf(stderr, "sweep: --jobs %s is more threads than can help; using %d\n", text.c_str(),
                 kMaxJobs);
    return kMaxJobs;
  }
  return static_cast<int>(v);
}

// A whole number in [lo, hi] for an option, or BadInput naming it.
std::size_t parse_count(const char* option, const std::string& text, std::size_t lo, std::size_t hi,
                        const char* expected) {
  unsigned long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v < lo || v > hi) {
    throw BadInput(std::string(option) + " " + text + ": expected " + expected);
  }
  return static_cast<std::size_t>(v);
}

// --shard K/N, or auto from a Slurm job array's environment.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  if (text == "auto") {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    if (!id || !count) {
      throw BadInput(
          "--shard auto: SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are not set (not in a "
          "Slurm job array; give --shard K/N)");
    }
    const std::size_t n =
        parse_count("--shard auto: SLURM_ARRAY_TASK_COUNT", count, 1, 1000000, "a number of tasks");
    const std::size_t first =
        min ? parse_count("--shard auto: SLURM_ARRAY_TASK_MIN", min, 0, 10000000, "a task id") : 0;
    const std::size_t k = parse_count("--shard auto: SLURM_ARRAY_TASK_ID", id, first, first + n - 1,
                                      "a task id within the array");
    return {k - first + 1, n};  // the array's tasks in order, whatever its first id
  }
  const auto slash = text.find('/');
  if (slash == std::string::npos) {
    throw BadInput("--shard " + text + ": expected K/N (the K-th of N shards, 1 ≤ K ≤ N) or auto");
  }
  try {
    const std::size_t n = parse_count("", text.substr(slash + 1), 1, 1000000, "");
    const std::size_t k = parse_count("", text.substr(0, slash), 1, n, "");
    return {k, n};
  } catch (const BadInput&) {
    throw BadInput("--shard " + text + ": expected K/N, the K-th of N shards (1 ≤ K ≤ N ≤ 10^6)");
  }
}

int sweep(const SweepOptions& opt) {
  const smarm::ScenarioDocument d =
      smarm::load_scenario_document(opt.file, opt.preset, opt.overrides);
  const smarm::Scenario base = smarm::parse_scenario_document(d, opt.overrides);
  if (opt.grids.empty() && opt.sampled.empty()) {
    throw BadInput("give at least one --grid KEY=FROM:TO:N or --sample KEY=LAW:…");
  }
  const int jobs = parse_jobs(opt.jobs);
  smarm::SweepPlan plan;
  std::vector<smarm::GridAxis>& axes = plan.grid;
  double total = 1.0;
  bool duration_gridded = false;
  for (const auto& g : opt.grids) {
    axes.push_back(smarm::parse_grid(g));
    duration_gridded = duration_gridded || axes.back().key == "duration_s";
    total *= static_cast<double>(axes.back().values.size());
  }
  smarm::check_grid_keys(base, axes, opt.grids);
  const nlohmann::json full = smarm::scenario_to_json(base);
  for (const auto& spec : opt.sampled) {
    plan.sampled.push_back(smarm::parse_sample(spec, full));
    const std::string& key = plan.sampled.back().key;
    for (const auto& a : axes) {
      if (a.key == key) throw BadInput("--sample " + spec + ": " + key + " is also gridded");
    }
    for (std::size_t k = 0; k + 1 < plan.sampled.size(); ++k) {
      if (plan.sampled[k].key == key)
        throw BadInput("--sample " + spec + ": " + key + " is sampled twice");
    }
    duration_gridded = duration_gridded || key == "duration_s";
  }
  if (!plan.sampled.empty()) {
    if (opt.samples.empty()) throw BadInput("--sample needs --samples N (how many draws)");
    plan.samples = parse_count("--samples", opt.samples, 1, 1000000, "1 … 10^6 draws");
    plan.seed = parse_count("--seed", opt.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                            "a whole number");
    total *= static_cast<double>(plan.samples);
  } else if (!opt.samples.empty()) {
    throw BadInput("--samples " + opt.samples + ": nothing to sample (give --sample KEY=LAW:…)");
  }
  if (total > 1e6) {
    throw BadInput("--grid/--samples: " + smarm::num(total) +
                   " runs; a sweep takes at most a million");
  }
  std::optional<std::pair<std::size_t, std::size_t>> shard;
  if (!opt.shard.empty()) shard = parse_shard(opt.shard);
  if (!opt.metrics_from.empty() && !(parse_seconds("--metrics-from", opt.metrics_from) >= 0.0)) {
    throw BadInput("--metrics-from: must not be negative");
  }
  const double metrics_from_s = metrics_from(opt.metrics_from, base, !duration_gridded);
  Output csv = opt.csv ? open_output("--csv", *opt.csv) : open_output("", "-");
  smarm::Sweep sw(d.doc, d.source, d.base_dir, plan, metrics_from_s);
  std::size_t first = 0;
  std::size_t last = sw.size();
  if (shard) std::tie(first, last) = smarm::shard_range(shard->first, shard->second, sw.size());
  const bool tty = isatty(fileno(stderr)) != 0;
  const int threads =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(jobs), last - first));
  if (shard) {
    std::fprintf(stderr, "sweep: shard %zu/%zu, runs %zu … %zu of %zu on %d thread%s\n",
                 shard->first, shard->second, first, last == 0 ? 0 : last - 1, sw.size(),
                 std::max(threads, 1), threads == 1 ? "" : "s");
  } else {
    std::fprintf(stderr, "sweep: %zu runs on %d thread%s\n", sw.size(), threads,
                 threads == 1 ? "" : "s");
  }
  const auto clock_start = std::chrono::steady_clock::now();
  std::signal(SIGINT, on_interrupt);
  std::size_t last_percent = 0;
  const auto& rows = sw.run(
      jobs, g_stop,
      [&](std::size_t done, std::size_t total, std::size_t failed) {
        if (tty) {
          const int width = 30;
          const int filled = static_cast<int>(width * done / total);
          std::fprintf(stderr, "\r[%.*s%.*s] %zu/%zu runs, %zu failed", filled,
                       "##############################", width - filled,
                       "------------------------------", done, total, failed);
          if (done == total) std::fprintf(stderr, "\n");
        } else {
          const std::size_t percent = done * 100 / total;
          if (percent >= last_percent + 10 || done == total) {
            last_percent = percent;
            std::fprintf(stderr, "sweep: %zu/%zu runs done, %zu failed\n", done, total, failed);
          }
        }
        std::fflush(stderr);
      },
      first, last);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  std::signal(SIGINT, remove_temporaries_and_die);
  std::size_t finished = 0;
  std::size_t failed = 0;
  for (const auto& r : rows) {
    finished += r.finished;
    failed += r.finished && !r.error.empty();
  }
  if (shard) {
    csv.file->stream() << smarm::shard_comment(shard->first, shard->second, first, last, sw.size())
                       << '\n';
  }
  smarm::write_sweep_csv(csv.file->stream(), sw, rows);
  commit(csv);
  const bool to_file = !csv.file->is_standard_output();
  if (!plan.sampled.empty()) {
    // A Monte Carlo study: the spread of each metric over the runs (to standard output when
    // the rows went to a file, else beside the progress).
    FILE* to = to_file ? stdout : stderr;
    std::fputs(smarm::quantile_table(smarm::metric_spread(rows)).c_str(), to);
  }
  if (g_stop.load()) {
    if (tty) std::fprintf(stderr, "\n");
    std::fprintf(stderr, "sweep: interrupted; kept the %zu of %zu runs that finished\n", finished,
                 rows.size());
    return kExitInterrupted;
  }
  std::fprintf(stderr, "sweep: %zu runs, %zu failed, %.1f s (%.0f runs/s)%s%s\n", finished, failed,
               wall_s, wall_s > 0.0 ? static_cast<double>(finished) / wall_s : 0.0,
               to_file ? ", wrote " : "", to_file ? csv.path.c_str() : "");
  return 0;
}

struct MergeOptions {
  std::string out;
  std::vector<std::string> shards;
};

int merge(const MergeOptions& opt) {
  std::vector<std::filesystem::path> paths(opt.shards.begin(), opt.shards.end());
  Output out = open_output("merge", opt.out);
  try {
    smarm::merge_sweep_shards(paths, out.file->stream());
  } catch (const smarm::FileError& e) {
    throw BadInput(std::string("merge: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw BadInput(std::string("merge: ") + e.what());
  }
  commit(out);
  if (!out.file->is_standard_output()) {
    std::fprintf(stderr, "merge: %zu shards, wrote %s\n", paths.size(), opt.out.c_str());
  }
  return 0;
}

struct PaperOptions {
  std::string dir;
  std::string formats = "png";
  std::string size = "1200x800";
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// `smarm paper OUTDIR`: the paper's experiments, one file per figure of the paper, titled and
// captioned with what the paper shows and what this model gives, and summary.json.
int paper(const PaperOptions& opt) {
  namespace fs = std::filesystem;
  const auto size = smarm::parse_figure_size(opt.size);
  if (!size)
    throw BadInput("--size " + opt.size + ": expected WIDTHxHEIGHT in pixels (100 … 20000)");
  std::vector<std::pair<std::string, smarm::FigureFormat>> formats;
  for (std::size_t begin = 0; begin <= opt.formats.size();) {
    const auto comma = opt.formats.find(',', begin);
    const std::string f =
        opt.formats.substr(begin, comma == std::string::npos ? comma : comma - begin);
    const auto format = smarm::figure_format_for("x." + f);
    if (!format) throw BadInput("--format " + opt.formats + ": '" + f + "' is not png, svg or pdf");
    formats.emplace_back(f, *format);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  std::error_code ec;
  if (fs::exists(opt.dir, ec) && !fs::is_directory(opt.dir, ec)) {
    throw BadInput(opt.dir + ": is not a folder");
  }
  fs::create_directories(opt.dir, ec);
  if (ec) throw BadInput(opt.dir + ": cannot create the folder (" + ec.message() + ")");
  try {
    smarm::load_figure_renderer();
  } catch (const smarm::FileError& e) {
    throw BadInput(std::string("smarm paper: ") + e.what());
  }
  // Every file opened before the runs.
  const char* names[] = {"fig4-hysteresis", "fig5-tracking", "fig6-voltage"};
  std::vector<Output> files;
  for (const char* name : names) {
    for (const auto& [ext, format] : formats) {
      files.push_back(
          open_output("", (fs::path(opt.dir) / (std::string(name) + "." + ext)).string()));
    }
  }
  Output summary_file = open_output("", (fs::path(opt.dir) / "summary.json").string());

  const smarm::Scenario hys = smarm::load_preset("paper-hysteresis");
  const smarm::Scenario trk = smarm::load_preset("paper-tracking");
  const auto hys_samples = smarm::Simulator(hys).run_to_end();
  const auto trk_samples = smarm::Simulator(trk).run_to_end();
  const smarm::HysteresisFigures h = smarm::measure_hysteresis(hys_samples, hys);
  const smarm::TrackingFigures t = smarm::measure_tracking(trk_samples, trk);

  smarm::FigureRequest fig4;
  fig4.layout = smarm::FigureLayout::xy;
  fig4.title = "Fig. 4: open-loop hysteresis of the arm (preset paper-hysteresis)";
  fig4.caption =
      "Paper: the arm's open-loop input-output behaviour is a hysteresis loop. This model, V a "
      "triangle " +
      fixed(h.voltage_min_V, 1) + " -> " + fixed(h.voltage_max_V, 1) + " V, " +
      std::to_string(h.cycles) +
      " cycles (light to dark): theta passes 30 deg at T = " + fixed(h.rise_temperature_C, 0) +
      " °C heating and " + fixed(h.fall_temperature_C, 0) + " °C cooling; at " +
      fixed(h.at_voltage_V, 1) + " V the cooling branch is " + fixed(h.loop_width_deg, 1) +
      " deg above the heating one (third cycle). The rate form of "
      "eq. (9) leaves the first cycle " +
      fixed(h.first_cycle_offset_deg, 1) + " deg up; the last cycle closes to within " +
      fixed(h.last_cycle_closure_deg, 2) + " deg.";
  smarm::FigureRequest fig5;
  fig5.only_time_plot = 0;
  fig5.title =
      "Fig. 5: joint angle tracking (preset paper-tracking, K = 10, alpha = 2, Gamma = 0.2)";
  fig5.caption =
      "Paper: the adaptive controller compensates the unknown hysteresis and tracks the sine "
      "30 + 15 sin(2 pi t / 60 s) deg satisfactorily. This model: RMS error " +
      fixed(t.rms_error_deg, 2) + " deg, peak " + fixed(t.max_error_deg, 2) +
      " deg over t >= " + fixed(t.from_s, 0) +
      " s (reference implementation: about 1.0 and 3.3 deg). The start-up "
      "is violent: V sits at its limit for " +
      fixed(t.startup_saturated_s, 2) + " s and the wire reaches " +
      fixed(t.peak_temperature_C, 0) + " °C.";
  smarm::FigureRequest fig6;
  fig6.only_time_plot = 1;
  fig6.title = "Fig. 6: control input (preset paper-tracking)";
  fig6.caption =
      "Paper: the control voltage is restricted to 0-10 V to avoid overheating the wire, which "
      "adds a saturation nonlinearity. This model: V from " +
      fixed(t.voltage_min_V, 2) + " to " + fixed(t.voltage_max_V, 2) + " V, at a limit " +
      fixed(100.0 * t.saturated_fraction, 1) + " % of the run (red spans).";
  std::size_t k = 0;
  for (auto [request, samples, scenario] :
       {std::tuple{fig4, &hys_samples, &hys}, std::tuple{fig5, &trk_samples, &trk},
        std::tuple{fig6, &trk_samples, &trk}}) {
    std::vector<smarm::FigureRequest> requests;
    for (const auto& [ext, format] : formats) {
      smarm::FigureRequest r = request;
      r.format = format;
      r.width_px = size->first;
      r.height_px = size->second;
      requests.push_back(r);
    }
    const auto encoded = smarm::load_figure_renderer()(*samples, *scenario, requests);
    for (const std::string& bytes : encoded) files[k++].file->write(bytes);
  }
  json summary = {{"smarm_version", smarm::kVersionString},
                  {"fig4-hysteresis", smarm::to_json(h)},
                  {"fig5-tracking", smarm::to_json(t)},
                  {"fig6-voltage", smarm::to_json(t)}};
  summary_file.file->stream() << summary.dump(2) << '\n';
  for (auto& f : files) commit(f);
  commit(summary_file);
  for (const auto& f : files) std::printf("wrote %s\n", f.path.c_str());
  std::printf("wrote %s\n", summary_file.path.c_str());
  return 0;
}

int list_presets() {
  for (const auto& p : smarm::presets()) {
    const smarm::Scenario s = smarm::load_preset(p.name);
    std::printf("%-18s %s\n", std::string(p.name).c_str(), s.description.c_str());
  }
  return 0;
}

int report_solver_failure(const smarm::SolverError& e) {
  std::fprintf(stderr, "smarm: solver failed at t = %s s: %s\n", smarm::num(e.t_s()).c_str(),
               e.what());
  return kExitSolverFailed;
}

}  // namespace

int main(int argc, char** argv) {
  clean_up_on_signals();
  CLI::App app{"smarm: simulate the SMA-actuated arm and its adaptive controller, headless"};
  app.set_version_flag("--version", std::string("smarm ") + smarm::kVersionString);
  app.require_subcommand(1);
  app.footer(R"(Examples:
  smarm run --preset paper-tracking
  smarm run --preset paper-tracking --metrics-from 120 --json
  smarm run --preset step --set controller.K=5 --set controller.alpha=1 --set controller.Gamma=2
  smarm run --preset paper-tracking --set reference.period_s=20 --csv fast.csv
  smarm run my-scenario.json --duration 30 --csv out.csv
  smarm run --preset step --csv - | head       (samples on standard output, summary on stderr)
  smarm sweep --preset paper-tracking --grid controller.K=2:20:4 --grid controller.Gamma=0.1:1:3 \
              --metrics-from 120 --csv gains.csv
  smarm run --preset paper-hysteresis --png loop.png --svg loop.svg --size 1600x1200
  smarm replay run.csv --pdf run.pdf
  smarm paper figures/ --format png,pdf       (the paper's Figs 4-6 and summary.json)
  smarm compare --preset compare-step --png step.png
  smarm compare --preset paper-tracking --controller adaptive --controller pid:Kp=40,Ki=16 \
                --controller sliding_mode --metrics-from 120 --csv compare.csv
  smarm presets

Exit status: 0 success, 2 bad input or an output that cannot be written (the message names
the file, key and reason), 3 solver failure (the message gives the simulated time), 130
interrupted (Ctrl-C; a sweep writes the rows finished so far, a run leaves no file).)");

  RunOptions opt;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scenario and print its metrics");
  run_cmd->add_option("file", opt.file, "Scenario JSON file");
  run_cmd->add_option("--preset", opt.preset, "Run a built-in preset (see 'smarm presets')");
  run_cmd
      ->add_option("--set", opt.overrides,
                   "Override a scenario key, dotted path: controller.K=5, "
                   "reference.period_s=20, plant.latent_heat=true")
      ->type_name("KEY=VALUE");
  run_cmd->add_option("--duration", opt.duration, "Simulated duration, s (overrides duration_s)")
      ->type_name("S");
  run_cmd
      ->add_option("--csv", opt.csv, "Write every sample to this CSV file (- for standard output)")
      ->type_name("OUT.csv");
  run_cmd->add_flag("--json", opt.json_summary, "Print the summary as one JSON object");
  run_cmd
      ->add_option("--metrics-from", opt.metrics_from,
                   "Compute metrics over t >= S only (default: the scenario's metrics_from_s, 0)")
      ->type_name("S");
  auto add_figure_options = [](CLI::App* cmd, FigureRequest& f) {
    cmd->add_option("--png", f.png, "Render the stacked figure to a PNG file")
        ->type_name("OUT.png");
    cmd->add_option("--svg", f.svg, "... to an SVG file")->type_name("OUT.svg");
    cmd->add_option("--pdf", f.pdf, "... to a PDF file")->type_name("OUT.pdf");
    cmd->add_option("--size", f.size, "Figure size in pixels (default 1200x1500)")
        ->type_name("WxH");
    cmd->add_option("--layout", f.layout,
                    "stacked (the time plots), xy (the hysteresis loops of the whole run) or "
                    "both; default: the scenario's figure_layout")
        ->type_name("LAYOUT");
  };
  add_figure_options(run_cmd, opt.figures);
  CLI::App* presets_cmd = app.add_subcommand("presets", "List the built-in presets");

  PaperOptions paper_opt;
  CLI::App* paper_cmd = app.add_subcommand(
      "paper", "Run the paper's experiments and write its figures (Figs 4-6) and summary.json");
  paper_cmd->add_option("dir", paper_opt.dir, "Folder for the figures (created if missing)")
      ->required();
  paper_cmd
      ->add_option("--format", paper_opt.formats, "png, svg, pdf or a list: png,svg (default png)")
      ->type_name("LIST");
  paper_cmd->add_option("--size", paper_opt.size, "Figure size in pixels (default 1200x800)")
      ->type_name("WxH");

  CompareOptions compare_opt;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "Run 2 to 4 controllers on the same plant and reference; print their metrics");
  compare_cmd->add_option("file", compare_opt.run.file, "Scenario JSON file");
  compare_cmd->add_option("--preset", compare_opt.run.preset,
                          "Start from a built-in preset (compare-step, compare-tracking, …)");
  compare_cmd
      ->add_option("--controller", compare_opt.controllers,
                   "A controller to compare: TYPE or TYPE:KEY=VALUE,… (e.g. pid:Kp=2,Ki=0.5); "
                   "repeat for each; default: the scenario's compare list")
      ->type_name("SPEC");
  compare_cmd->add_option("--set", compare_opt.run.overrides, "Override a scenario key")
      ->type_name("KEY=VALUE");
  compare_cmd->add_option("--duration", compare_opt.run.duration, "Simulated duration, s")
      ->type_name("S");
  compare_cmd
      ->add_option("--csv", compare_opt.run.csv,
                   "Write the samples, a column group per controller (- for standard output)")
      ->type_name("OUT.csv");
  compare_cmd->add_flag("--json", compare_opt.run.json_summary, "Print the table as JSON");
  compare_cmd
      ->add_option("--metrics-from", compare_opt.run.metrics_from,
                   "Compute metrics over t >= S only (default: the scenario's metrics_from_s, 0)")
      ->type_name("S");
  compare_cmd
      ->add_option("--png", compare_opt.run.figures.png, "Render the overlaid figure to a PNG file")
      ->type_name("OUT.png");
  compare_cmd->add_option("--svg", compare_opt.run.figures.svg, "... to an SVG file")
      ->type_name("OUT.svg");
  compare_cmd->add_option("--pdf", compare_opt.run.figures.pdf, "... to a PDF file")
      ->type_name("OUT.pdf");
  compare_cmd
      ->add_option("--size", compare_opt.run.figures.size,
                   "Figure size in pixels (default 1200x1500)")
      ->type_name("WxH");

  ReplayOptions replay_opt;
  CLI::App* replay_cmd = app.add_subcommand("replay", "Render the figure of a saved CSV log");
  replay_cmd->add_option("log", replay_opt.log, "CSV log (smarm's, or any with t_s and theta_deg)")
      ->required();
  add_figure_options(replay_cmd, replay_opt.figures);

  SweepOptions sweep_opt;
  CLI::App* sweep_cmd =
      app.add_subcommand("sweep", "Run a grid of scenarios in parallel, one CSV row per run");
  sweep_cmd->add_option("file", sweep_opt.file, "Scenario JSON file");
  sweep_cmd->add_option("--preset", sweep_opt.preset, "Start from a built-in preset");
  sweep_cmd
      ->add_option("--grid", sweep_opt.grids,
                   "KEY=FROM:TO:N: N evenly spaced values from FROM to TO inclusive; "
                   "several --grid form a product")
      ->type_name("KEY=FROM:TO:N");
  sweep_cmd
      ->add_option("--sample", sweep_opt.sampled,
                   "KEY=LAW: a key drawn for each of --samples runs (per grid point): "
                   "normal:MEAN:SD, uniform:LO:HI, lognormal:MEDIAN:SIGMA, or LAW:10% about the "
                   "scenario's value")
      ->type_name("KEY=LAW:…");
  sweep_cmd->add_option("--samples", sweep_opt.samples, "Monte Carlo draws per grid point")
      ->type_name("N");
  sweep_cmd
      ->add_option("--seed", sweep_opt.seed,
                   "Seed of the draws (default 1); a run's draws depend on the seed and its "
                   "sample number only")
      ->type_name("S");
  sweep_cmd
      ->add_option("--shard", sweep_opt.shard,
                   "Run the K-th of N contiguous slices of the sweep (auto: from a Slurm job "
                   "array); smarm merge joins the shards' CSVs")
      ->type_name("K/N|auto");
  sweep_cmd->add_option("--set", sweep_opt.overrides, "Override a scenario key for every run")
      ->type_name("KEY=VALUE");
  sweep_cmd->add_option("--jobs", sweep_opt.jobs, "Threads (default 0: all cores; at most 256)")
      ->type_name("N");
  sweep_cmd->add_option("--csv", sweep_opt.csv, "Write the rows here (default -: standard output)")
      ->type_name("OUT.csv");
  sweep_cmd
      ->add_option("--metrics-from", sweep_opt.metrics_from,
                   "Metrics over t >= S only (default: the scenario's metrics_from_s, 0)")
      ->type_name("S");
  MergeOptions merge_opt;
  CLI::App* merge_cmd = app.add_subcommand(
      "merge", "Join the CSVs of a sweep's shards into the CSV the whole sweep writes");
  merge_cmd->add_option("out", merge_opt.out, "The merged CSV (- for standard output)")
      ->required()
      ->type_name("OUT.csv");
  merge_cmd->add_option("shards", merge_opt.shards, "The shards' CSVs, in any order")
      ->required()
      ->type_name("SHARD.csv...");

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

  int status = 0;
  try {
    if (*presets_cmd) status = list_presets();
    if (*paper_cmd) status = paper(paper_opt);
    if (*run_cmd) status = run(opt);
    if (*sweep_cmd) status = sweep(sweep_opt);
    if (*merge_cmd) status = merge(merge_opt);
    if (*replay_cmd) status = replay(replay_opt);
    if (*compare_cmd) status = compare(compare_opt);
    // Rows or a summary lost on a full disk or a closed pipe are a failure, not a success.
    smarm::check_standard_output();
  } catch (const smarm::SolverError& e) {
    return report_solver_failure(e);
  } catch (const smarm::Interrupted&) {
    return kExitInterrupted;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "smarm: error: out of memory (a shorter run or a lower output rate?)\n");
    return kExitBadInput;
  } catch (const std::exception& e) {
    // ScenarioError, FileError, BadInput: their messages name the file, key and reason.
    std::fprintf(stderr, "smarm: error: %s\n", e.what());
    return kExitBadInput;
  }
  return status;
}
