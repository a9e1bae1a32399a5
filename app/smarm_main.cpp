// smarm: the headless command-line tool. Runs scenarios, prints metrics, writes CSV logs.
#include <unistd.h>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/csv.hpp"
#include "core/metrics.hpp"
#include "core/ode_system.hpp"
#include "core/presets.hpp"
#include "core/scenario.hpp"
#include "core/simulator.hpp"
#include "core/sweep.hpp"
#include "core/text.hpp"

#ifdef SMARM_WITH_FIGURES
#include <QApplication>

#include "ui/figure.hpp"
#endif

namespace {

using nlohmann::json;

constexpr int kExitBadInput = 2;
constexpr int kExitSolverFailed = 3;

struct FigureRequest {
  std::string png;
  std::string svg;
  std::string pdf;
  std::string size = "1200x1500";
  bool any() const { return !png.empty() || !svg.empty() || !pdf.empty(); }
  std::vector<std::string> paths() const {
    std::vector<std::string> p;
    for (const auto* s : {&png, &svg, &pdf}) {
      if (!s->empty()) p.push_back(*s);
    }
    return p;
  }
};

struct RunOptions {
  FigureRequest figures;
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

// Temporary files a run is writing, removed if the run is interrupted (Ctrl-C, kill), so
// nothing half-written is left. Plain arrays: the handler may only make async-safe calls.
char g_temp_files[4][4096];
std::atomic<int> g_temp_count{0};

extern "C" void remove_temp_files_and_exit(int sig) {
  for (int i = 0; i < g_temp_count.load(); ++i) unlink(g_temp_files[i]);
  _exit(128 + sig);
}

void guard_temp_file(const std::filesystem::path& p) {
  const int i = g_temp_count.load();
  if (i >= 4 || p.string().size() >= sizeof g_temp_files[0]) return;
  std::snprintf(g_temp_files[i], sizeof g_temp_files[i], "%s", p.c_str());
  g_temp_count.store(i + 1);
  std::signal(SIGINT, remove_temp_files_and_exit);
  std::signal(SIGTERM, remove_temp_files_and_exit);
}

// The override (from --set) that a scenario error is about, if any: one on the same key,
// else one on a key beside it (v_min_V set too high is reported on v_max_V).
const std::string* override_for(const std::vector<std::string>& overrides, const std::string& key) {
  for (const auto& o : overrides) {
    const std::string path = o.substr(0, o.find('='));
    if (key == path || key.starts_with(path + ".") || path.starts_with(key + ".")) return &o;
  }
  const std::string parent =
      key.substr(0, key.rfind('.') == std::string::npos ? 0 : key.rfind('.'));
  if (parent.empty()) return nullptr;
  for (const auto& o : overrides) {
    const std::string path = o.substr(0, o.find('='));
    if (path.rfind('.') != std::string::npos && path.substr(0, path.rfind('.')) == parent)
      return &o;
  }
  return nullptr;
}

struct ScenarioDocument {
  json doc;
  std::string source;
  std::filesystem::path base_dir;
};

// The scenario JSON from a file or a preset, with --set overrides applied.
ScenarioDocument load_document(const std::string& file, const std::string& preset,
                               const std::vector<std::string>& overrides) {
  ScenarioDocument d;
  std::string text;
  if (!file.empty() && !preset.empty())
    bad_input("give a scenario FILE or --preset NAME, not both");
  if (!preset.empty()) {
    bool found = false;
    for (const auto& p : smarm::presets()) {
      if (p.name == preset) {
        text = p.json;
        found = true;
      }
    }
    if (!found) smarm::load_preset(preset);  // throws the "unknown preset" error
    d.source = "preset " + preset;
  } else if (!file.empty()) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
      throw smarm::ScenarioError(file, "", "is a folder, not a scenario file");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) throw smarm::ScenarioError(file, "", "cannot open the file for reading");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    d.source = file;
    d.base_dir = std::filesystem::path(file).parent_path();
  } else {
    bad_input("give a scenario FILE or --preset NAME (see 'smarm presets')");
  }
  d.doc = smarm::parse_json_text(text, d.source);
  if (!d.doc.is_object())
    throw smarm::ScenarioError(d.source, "", "a scenario must be a JSON object");
  for (const auto& o : overrides) smarm::apply_override(d.doc, o);
  return d;
}

// Parses a document, blaming the --set override an error is about, if any.
smarm::Scenario parse_document(const ScenarioDocument& d,
                               const std::vector<std::string>& overrides) {
  try {
    return smarm::scenario_from_json(d.doc, d.source, d.base_dir);
  } catch (const smarm::ScenarioError& e) {
    if (const std::string* o = override_for(overrides, e.key())) {
      throw smarm::ScenarioError("--set " + *o, e.key(), e.reason());
    }
    throw;
  }
}

smarm::Scenario build_scenario(const RunOptions& opt) {
  ScenarioDocument d = load_document(opt.file, opt.preset, opt.overrides);
  if (!std::isnan(opt.duration_s)) d.doc["duration_s"] = opt.duration_s;
  try {
    return parse_document(d, opt.overrides);
  } catch (const smarm::ScenarioError& e) {
    if (!std::isnan(opt.duration_s) && e.key() == "duration_s") {
      throw smarm::ScenarioError("--duration " + smarm::num(opt.duration_s), "", e.reason());
    }
    throw;
  }
}

#ifdef SMARM_WITH_FIGURES
// Figures need Qt; it runs on the offscreen platform, so no display is needed.
void write_figures(const FigureRequest& f, const std::vector<smarm::Sample>& samples,
                   const smarm::Scenario& scenario) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  // Qt's own chatter (runtime folders, paint-engine notes) would break the one-line errors.
  qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString&) {});
  static int argc = 1;
  static char name[] = "smarm";
  static char* argv[] = {name, nullptr};
  static QApplication* app = new QApplication(argc, argv);
  (void)app;
  const auto size = smarm::ui::parse_size(QString::fromStdString(f.size));
  smarm::ui::FigureOptions o;
  o.width_px = size->first;
  o.height_px = size->second;
  for (const std::string& path : f.paths()) {
    // Whole or not at all: render beside the target, then rename over it.
    const std::filesystem::path target(path);
    std::filesystem::path temp = target;
    temp.replace_filename("." + target.filename().string() + ".tmp" + target.extension().string());
    guard_temp_file(temp);
    try {
      smarm::ui::write_figure(samples, scenario, QString::fromStdString(temp.string()), o);
      std::filesystem::rename(temp, target);
    } catch (const std::exception& e) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      bad_input(path + ": " + e.what());
    }
  }
}
#endif

// Checks figure options before any work: formats, size, writable folders.
void check_figures(const FigureRequest& f) {
  if (!f.any()) return;
#ifndef SMARM_WITH_FIGURES
  bad_input("--png/--svg/--pdf: this smarm was built without the workbench (SMARM_BUILD_GUI=OFF)");
#else
  if (!smarm::ui::parse_size(QString::fromStdString(f.size))) {
    bad_input("--size " + f.size +
              ": expected WIDTHxHEIGHT in pixels, e.g. 1600x1200 (100 … 20000)");
  }
  const std::pair<const std::string*, const char*> wanted[] = {
      {&f.png, ".png"}, {&f.svg, ".svg"}, {&f.pdf, ".pdf"}};
  for (const auto& [path, ext] : wanted) {
    if (path->empty()) continue;
    const std::filesystem::path p(*path);
    if (p.extension() != ext) bad_input(*path + ": the file name must end in " + std::string(ext));
    const std::filesystem::path dir = p.parent_path().empty() ? "." : p.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) bad_input(*path + ": no folder " + dir.string());
    if (access(dir.c_str(), W_OK) != 0) bad_input(*path + ": cannot write in " + dir.string());
  }
#endif
}

// The --csv file, opened before any work so that an unwritable path fails at once.
std::unique_ptr<smarm::AtomicFile> open_output(const std::string& path) {
  if (path.empty()) return nullptr;
  try {
    auto file = std::make_unique<smarm::AtomicFile>(path);
    if (file->temp_path() != file->target()) guard_temp_file(file->temp_path());
    return file;
  } catch (const std::exception& e) {
    bad_input(std::string("--csv ") + e.what());
  }
}

void commit_output(smarm::AtomicFile& file) {
  try {
    file.commit();
  } catch (const std::exception& e) {
    bad_input(std::string("--csv ") + e.what());
  }
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

int run(const RunOptions& opt) {
  const smarm::Scenario scenario = build_scenario(opt);
  if (!(opt.metrics_from_s >= 0.0) || opt.metrics_from_s > scenario.duration_s) {
    bad_input("--metrics-from " + smarm::num(opt.metrics_from_s) +
              ": must be within the run (0 … " + smarm::num(scenario.duration_s) + " s)");
  }
  check_figures(opt.figures);
  std::unique_ptr<smarm::AtomicFile> csv = open_output(opt.csv);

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

  // Figures first: if one cannot be written, no CSV is left either.
#ifdef SMARM_WITH_FIGURES
  if (opt.figures.any()) write_figures(opt.figures, samples, scenario);
#endif
  if (csv) {
    smarm::write_csv(csv->stream(), samples);
    commit_output(*csv);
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
    for (const auto& f : opt.figures.paths()) std::printf("  wrote %s\n", f.c_str());
  }
  return 0;
}

struct ReplayOptions {
  std::string log;
  FigureRequest figures;
};

int replay(const ReplayOptions& opt) {
  if (!opt.figures.any()) bad_input("replay: give --png, --svg or --pdf (what to render)");
  check_figures(opt.figures);
  smarm::CsvLog log;
  try {
    log = smarm::read_csv_log_file(opt.log);
  } catch (const std::exception& e) {
    bad_input(e.what());
  }
  // The scenario saved beside the log (OUT.scenario.json), for limits and names, if any.
  smarm::Scenario scenario;
  std::filesystem::path sidecar(opt.log);
  sidecar.replace_extension(".scenario.json");
  if (std::filesystem::exists(sidecar)) {
    scenario = smarm::load_scenario_file(sidecar);
  } else {
    scenario.name = std::filesystem::path(opt.log).stem().string();
    scenario.description = "replay of " + opt.log;
  }
#ifdef SMARM_WITH_FIGURES
  write_figures(opt.figures, log.samples, scenario);
#endif
  for (const auto& f : opt.figures.paths()) std::printf("wrote %s\n", f.c_str());
  return 0;
}

std::atomic<bool> g_stop{false};

extern "C" void on_interrupt(int) { g_stop.store(true); }

struct SweepOptions {
  std::string file;
  std::string preset;
  std::vector<std::string> grids;
  std::vector<std::string> overrides;
  int jobs = 0;
  std::string csv;
  double metrics_from_s = 0.0;
};

constexpr int kExitInterrupted = 130;

int sweep(const SweepOptions& opt) {
  const ScenarioDocument d = load_document(opt.file, opt.preset, opt.overrides);
  const smarm::Scenario base = parse_document(d, opt.overrides);  // valid on its own
  if (opt.grids.empty()) bad_input("give at least one --grid KEY=FROM:TO:N");
  if (opt.jobs < 0)
    bad_input("--jobs " + std::to_string(opt.jobs) + ": must be 0 (all cores) or more");
  // Every gridded key must be a number of the scenario: a typo is bad input, not N failed rows.
  const json full = smarm::scenario_to_json(base);
  std::vector<smarm::GridAxis> axes;
  double total = 1.0;
  bool duration_gridded = false;
  for (const auto& g : opt.grids) {
    axes.push_back(smarm::parse_grid(g));
    const std::string& key = axes.back().key;
    for (std::size_t k = 0; k + 1 < axes.size(); ++k) {
      if (axes[k].key == key) bad_input("--grid " + g + ": " + key + " is gridded twice");
    }
    const json* node = &full;
    for (std::size_t begin = 0; node;) {
      const auto dot = key.find('.', begin);
      const std::string part = key.substr(begin, dot == std::string::npos ? dot : dot - begin);
      node = node->is_object() && node->contains(part) ? &(*node)[part] : nullptr;
      if (dot == std::string::npos) break;
      begin = dot + 1;
    }
    if (!node || !node->is_number()) {
      bad_input("--grid " + g + ": " + key +
                " is not a numeric key of the scenario (see docs/model.md)");
    }
    duration_gridded = duration_gridded || key == "duration_s";
    total *= static_cast<double>(axes.back().values.size());
  }
  if (total > 1e6)
    bad_input("--grid: " + smarm::num(total) + " runs; a sweep takes at most a million");
  if (!(opt.metrics_from_s >= 0.0)) bad_input("--metrics-from: must not be negative");
  if (!duration_gridded && opt.metrics_from_s > base.duration_s) {
    bad_input("--metrics-from " + smarm::num(opt.metrics_from_s) +
              ": must be within the run (0 … " + smarm::num(base.duration_s) + " s)");
  }
  std::unique_ptr<smarm::AtomicFile> csv = open_output(opt.csv);
  smarm::Sweep sw(d.doc, d.source, d.base_dir, axes, opt.metrics_from_s);
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  const bool tty = isatty(fileno(stderr)) != 0;
  std::fprintf(stderr, "sweep: %zu runs on %d thread%s\n", sw.size(), jobs, jobs == 1 ? "" : "s");
  std::signal(SIGINT, on_interrupt);
  std::size_t last_percent = 0;
  const auto& rows =
      sw.run(jobs, g_stop, [&](std::size_t done, std::size_t total, std::size_t failed) {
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
      });
  std::signal(SIGINT, SIG_DFL);
  std::size_t finished = 0;
  std::size_t failed = 0;
  for (const auto& r : rows) {
    finished += r.finished;
    failed += r.finished && !r.error.empty();
  }
  if (csv) {
    smarm::write_sweep_csv(csv->stream(), sw, rows);
    commit_output(*csv);
  } else {
    smarm::write_sweep_csv(std::cout, sw, rows);
  }
  if (g_stop.load()) {
    if (tty) std::fprintf(stderr, "\n");
    std::fprintf(stderr, "sweep: interrupted; kept the %zu of %zu runs that finished\n", finished,
                 rows.size());
    return kExitInterrupted;
  }
  std::fprintf(stderr, "sweep: %zu runs, %zu failed%s%s\n", finished, failed, csv ? ", wrote " : "",
               csv ? opt.csv.c_str() : "");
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
  smarm sweep --preset paper-tracking --grid controller.K=2:20:4 --grid controller.Gamma=0.1:1:3 \
              --metrics-from 120 --csv gains.csv
  smarm run --preset paper-hysteresis --png loop.png --svg loop.svg --size 1600x1200
  smarm replay run.csv --pdf run.pdf
  smarm presets

Exit status: 0 success, 2 bad input (the message names the file, key and reason),
3 solver failure (the message gives the simulated time), 130 sweep interrupted (Ctrl-C;
the rows finished so far are written).)");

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
  auto add_figure_options = [](CLI::App* cmd, FigureRequest& f) {
    cmd->add_option("--png", f.png, "Render the stacked figure to a PNG file")
        ->type_name("OUT.png");
    cmd->add_option("--svg", f.svg, "... to an SVG file")->type_name("OUT.svg");
    cmd->add_option("--pdf", f.pdf, "... to a PDF file")->type_name("OUT.pdf");
    cmd->add_option("--size", f.size, "Figure size in pixels (default 1200x1500)")
        ->type_name("WxH");
  };
  add_figure_options(run_cmd, opt.figures);
  CLI::App* presets_cmd = app.add_subcommand("presets", "List the built-in presets");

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
  sweep_cmd->add_option("--set", sweep_opt.overrides, "Override a scenario key for every run")
      ->type_name("KEY=VALUE");
  sweep_cmd->add_option("--jobs", sweep_opt.jobs, "Threads (default: all cores)")->type_name("N");
  sweep_cmd->add_option("--csv", sweep_opt.csv, "Write the rows here (default: standard output)")
      ->type_name("OUT.csv");
  sweep_cmd->add_option("--metrics-from", sweep_opt.metrics_from_s, "Metrics over t >= S only")
      ->type_name("S");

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
    if (*sweep_cmd) return sweep(sweep_opt);
    if (*replay_cmd) return replay(replay_opt);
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
