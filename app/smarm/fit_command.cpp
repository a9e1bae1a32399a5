#include "app/smarm/fit_command.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/figure_outputs.hpp"
#include "app/smarm/option_values.hpp"
#include "app/smarm/output_file.hpp"
#include "app/smarm/signals.hpp"
#include "core/base/text.hpp"
#include "core/fit/fit_report.hpp"
#include "core/fit/fit_solver.hpp"
#include "core/io/csv.hpp"

namespace smarm::cli {
namespace {

// --fit-to theta_deg:0.2,temperature_C: each column, with its noise when given.
std::vector<FitOutput> parse_fit_to(const std::string& text) {
  std::vector<FitOutput> outputs;
  std::size_t at = 0;
  while (!text.empty() && at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    const std::size_t colon = item.find(':');
    FitOutput o;
    o.column = item.substr(0, colon);
    if (colon != std::string::npos) {
      try {
        std::size_t used = 0;
        o.sigma = std::stod(item.substr(colon + 1), &used);
        if (used != item.size() - colon - 1) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw BadInput("--fit-to " + excerpt(item) + ": the noise after ':' is not a number");
      }
      if (!(o.sigma > 0.0) || !std::isfinite(o.sigma)) {
        throw BadInput("--fit-to " + excerpt(item) + ": the noise must be positive");
      }
    }
    outputs.push_back(o);
    at = comma + 1;
  }
  return outputs;
}

Scenario starting_scenario(const ScenarioOptions& o) {
  if (!o.file.empty() || !o.preset.empty()) return build_scenario(o);
  // Neither: the paper's values (Table 1), with --set applied.
  ScenarioDocument d{scenario_to_json(Scenario{}), "the default scenario", {}};
  for (const auto& a : o.overrides) apply_override(d.doc, a);
  return parse_scenario_document(d, o.overrides);
}

void write_fit_csv(std::ostream& out, const FitData& d, const FitResult& r) {
  out << "t_s,voltage_V";
  for (const auto& o : d.outputs)
    out << ',' << o.column << ',' << o.column << "_fit," << o.column << "_residual";
  out << '\n';
  for (std::size_t i = d.first; i < d.t_s.size(); ++i) {
    write_csv_time(out, d.t_s[i] + d.t0_s);
    write_csv_cell(out, d.voltage_V[i]);
    for (std::size_t k = 0; k < d.outputs.size(); ++k) {
      write_csv_cell(out, d.measured[k][i]);
      write_csv_cell(out, r.fitted[k][i]);
      write_csv_cell(out, d.measured[k][i] - r.fitted[k][i]);
    }
    out << '\n';
  }
}

// The figure's three runs: the log, the fit at the log's times, and their difference.
std::vector<ComparedRun> figure_runs(const CsvLog& log, const FitProblem& problem,
                                     const FitResult& r) {
  const FitData& d = problem.data();
  ComparedRun measured;
  measured.label = "measured";
  measured.name = "measured";
  measured.colour = 0;
  ComparedRun fitted;
  fitted.label = "fitted";
  fitted.name = "fitted";
  fitted.colour = 1;
  ComparedRun residual;
  residual.label = "residual";
  residual.name = "residual (measured − fitted)";
  residual.colour = 2;
  const std::vector<Sample> at_fit = problem.samples(r.values());
  for (std::size_t i = d.first; i < d.t_s.size(); ++i) {
    measured.samples.push_back(log.samples[i]);
    fitted.samples.push_back(at_fit[i]);
    Sample e;
    for (const SampleField& f : kSampleFields) e.*f.member = std::nan("");
    e.t_s = at_fit[i].t_s;
    for (std::size_t k = 0; k < d.outputs.size(); ++k) {
      const SampleField* f = sample_field(d.outputs[k].column);
      e.*f->member = d.measured[k][i] - r.fitted[k][i];
    }
    residual.samples.push_back(e);
  }
  return {measured, fitted, residual};
}

}  // namespace

CLI::App* add_fit_command(CLI::App& app, FitOptions& opt) {
  CLI::App* cmd = app.add_subcommand("fit", "Fit plant parameters to a measured CSV log");
  cmd->add_option("log", opt.log, "Measured CSV log: t_s, voltage_V and theta_deg or more")
      ->required();
  add_scenario_source(*cmd, opt.scenario,
                      "Start from a built-in preset (default: the paper's values)");
  cmd->add_option("--param", opt.params,
                  "A plant parameter to fit, by its --set key, with its range (default: ±20 K "
                  "for a temperature, ×0.5 … ×1.5 otherwise): plant.h0_W_per_m2K=10:40")
      ->type_name("KEY[=LO:HI]")
      ->required();
  cmd->add_option("--fit-to", opt.fit_to,
                  "Outputs compared, each with its noise in its unit (default: estimated from "
                  "the residual); default: every output the log has")
      ->type_name("COLUMN[:SIGMA],...");
  cmd->add_option("--from", opt.from_s, "Compare from this log time on, s")->type_name("S");
  cmd->add_option("--to", opt.to_s, "Compare and run up to this log time, s")->type_name("S");
  add_scenario_changes(*cmd, opt.scenario, "Override a scenario key before fitting", "");
  cmd->add_option("--out", opt.out, "Write the fitted scenario (smarm run reproduces the fit)")
      ->type_name("FITTED.json");
  cmd->add_option("--csv", opt.csv, "Write measured, fitted and residual per sample")
      ->type_name("FIT.csv");
  cmd->add_flag("--json", opt.json, "Print the result as one JSON object");
  cmd->add_option("--jobs", opt.jobs, "Threads (default 0: all cores; at most 256)")
      ->type_name("N");
  cmd->add_option("--seed", opt.seed, "Seed of the multi-start's points (default 1)")
      ->type_name("S");
  add_figure_options(*cmd, opt.figures, FigureKind::comparison);
  return cmd;
}

int fit_command(const FitOptions& opt) {
  const int jobs = parse_jobs(opt.jobs);
  FitSettings settings;
  settings.jobs = jobs;
  settings.seed = parse_count("--seed", opt.seed, 0, std::numeric_limits<std::uint64_t>::max(),
                              "a whole number");
  settings.stop = &stop_flag();
  const Scenario base = starting_scenario(opt.scenario);
  OpenFigures figures = open_figures(opt.figures, FigureLayout::stacked, FigureKind::comparison);
  std::optional<OutputFile> out, csv;
  if (opt.out) out = open_output("--out", *opt.out);
  if (opt.csv) csv = open_output("--csv", *opt.csv);

  CsvLog log;
  std::optional<FitProblem> problem;
  try {
    log = read_csv_log_file(opt.log);
    std::vector<FitParameter> params;
    for (const auto& p : opt.params) params.push_back(parse_fit_parameter(p, base));
    FitData data = fit_data(log, parse_fit_to(opt.fit_to), opt.log,
                            opt.from_s.value_or(-std::numeric_limits<double>::infinity()),
                            opt.to_s.value_or(std::numeric_limits<double>::infinity()));
    problem.emplace(base, std::move(data), std::move(params));
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw BadInput(e.what());
  }
  FitResult result;
  try {
    result = fit(*problem, settings);
  } catch (const FitError& e) {
    throw BadInput(e.what());
  }

  if (out) {
    Scenario fitted = problem->scenario_at(result.values());
    fitted.description = "fitted to " + opt.log + " by smarm fit";
    out->file->stream() << scenario_to_json(fitted).dump(2) << '\n';
    commit(*out);
  }
  if (csv) {
    write_fit_csv(csv->file->stream(), problem->data(), result);
    commit(*csv);
  }
  if (!figures.outputs.empty()) {
    Scenario shown = problem->scenario_at(result.values());
    shown.name = "fit of " + opt.log;
    shown.description = "measured, fitted and their difference";
    for (auto& [file, request] : figures.outputs) {
      if (request.caption.empty()) {
        request.caption =
            "The log (measured), the model at the fitted values (fitted) and "
            "measured − fitted (residual), each output on its own axes.";
      }
    }
    write_figures(figures, figure_runs(log, *problem, result), shown);
  }
  if (opt.json) {
    nlohmann::json j = fit_report_json(*problem, result, opt.log);
    if (opt.out) j["out"] = *opt.out;
    std::puts(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::fputs(fit_report_text(*problem, result, opt.log).c_str(), stdout);
    if (opt.out) std::printf("wrote %s\n", opt.out->c_str());
    if (opt.csv) std::printf("wrote %s\n", opt.csv->c_str());
    for (const auto& f : figure_paths(figures)) std::printf("wrote %s\n", f.c_str());
  }
  return 0;
}

}  // namespace smarm::cli
