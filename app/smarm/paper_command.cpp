#include "app/smarm/paper_command.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/output_file.hpp"
#include "core/io/figure_plugin.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"
#include "core/study/paper.hpp"
#include "core/study/paper_captions.hpp"
#include "core/study/paper_verify.hpp"
#include "smarm_version.hpp"

namespace smarm::cli {
namespace {

// --format png,svg: each format's extension and kind, in the order given.
std::vector<std::pair<std::string, FigureFormat>> parse_formats(const std::string& list) {
  std::vector<std::pair<std::string, FigureFormat>> formats;
  for (std::size_t begin = 0; begin <= list.size();) {
    const auto comma = list.find(',', begin);
    const std::string f = list.substr(begin, comma == std::string::npos ? comma : comma - begin);
    const auto format = figure_format_for("x." + f);
    if (!format) throw BadInput("--format " + list + ": '" + f + "' is not png, svg or pdf");
    formats.emplace_back(f, *format);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return formats;
}

}  // namespace

CLI::App* add_paper_command(CLI::App& app, PaperOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "paper", "Run the paper's experiments and write its figures (Figs 4-6) and summary.json");
  cmd->add_option("dir", opt.dir, "Folder for the figures (created if missing)")->required();
  cmd->add_option("--format", opt.formats, "png, svg, pdf or a list: png,svg (default png)")
      ->type_name("LIST");
  cmd->add_option("--size", opt.size, "Figure size in pixels (default 1200x800)")->type_name("WxH");
  cmd->add_flag("--no-caption", opt.no_caption,
                "Leave out the captions under the plots, for slides that say it themselves (the "
                "plots take their room; summary.json keeps the numbers)");
  add_verify_options(*cmd, opt.verify);
  return cmd;
}

int paper_command(const PaperOptions& opt) {
  namespace fs = std::filesystem;
  const auto size = parse_figure_size(opt.size);
  if (!size) {
    throw BadInput("--size " + opt.size + ": expected WIDTHxHEIGHT in pixels (100 … 20000)");
  }
  const auto formats = parse_formats(opt.formats);
  const std::optional<VerifySettings> verify = verify_settings(opt.verify);
  std::error_code ec;
  if (fs::exists(opt.dir, ec) && !fs::is_directory(opt.dir, ec)) {
    throw BadInput(opt.dir + ": is not a folder");
  }
  fs::create_directories(opt.dir, ec);
  if (ec) throw BadInput(opt.dir + ": cannot create the folder (" + ec.message() + ")");
  try {
    load_figure_renderer();
  } catch (const FileError& e) {
    throw BadInput(std::string("smarm paper: ") + e.what());
  }
  // Every file opened before the runs: a figure's files, format by format, figure by figure.
  std::vector<OutputFile> files;
  for (const std::string_view name : kPaperFigureNames) {
    for (const auto& [ext, format] : formats) {
      files.push_back(
          open_output("", (fs::path(opt.dir) / (std::string(name) + "." + ext)).string()));
    }
  }
  OutputFile summary_file = open_output("", (fs::path(opt.dir) / "summary.json").string());

  const Scenario hys = load_preset("paper-hysteresis");
  const Scenario trk = load_preset("paper-tracking");
  const auto hys_samples = Simulator(hys).run_to_end();
  const auto trk_samples = Simulator(trk).run_to_end();
  const HysteresisFigures h = measure_hysteresis(hys_samples, hys);
  const TrackingFigures t = measure_tracking(trk_samples, trk);
  const VoltageFigures v = measure_voltage(trk_samples, trk);

  // summary.json: each figure's entry holds the numbers of that figure, as its caption quotes.
  nlohmann::json summary = paper_summary(h, t, v);
  // Verified before the version is added: every number of the figures, measured again.
  std::optional<Verdict> verdict;
  if (verify) {
    verdict = verify_paper(hys, trk, summary, *verify, verify->perturbations);
    nlohmann::json spreads = verdict_json(*verdict);
    summary["verify"] = spreads;
  }
  summary["smarm_version"] = kVersionString;
  std::size_t k = 0;
  for (const PaperFigure& figure : paper_figures(h, t, v)) {
    const bool tracking = figure.run == PaperRun::tracking;
    std::vector<FigureRequest> requests;
    for (const auto& [ext, format] : formats) {
      FigureRequest r = figure.request;
      r.format = format;
      r.width_px = size->first;
      r.height_px = size->second;
      if (opt.no_caption) {
        r.caption.clear();
        r.no_caption = true;
      }
      requests.push_back(r);
    }
    const auto encoded = load_figure_renderer()(tracking ? trk_samples : hys_samples,
                                                tracking ? trk : hys, requests);
    for (const std::string& bytes : encoded) files[k++].file->write(bytes);
  }
  summary_file.file->stream() << summary.dump(2) << '\n';
  for (auto& f : files) commit(f);
  commit(summary_file);
  for (const auto& f : files) std::printf("wrote %s\n", f.path.c_str());
  std::printf("wrote %s\n", summary_file.path.c_str());
  if (verdict) {
    for (const FigureSpread& f : verdict->figures) {
      if (f.spread() > 0.0) {
        std::printf("  %-42s %s %s\n", f.name.c_str(), value_with_spread(f).c_str(),
                    f.unit.c_str());
      }
    }
    std::printf("verdict: %s\n", verdict_text(*verdict).c_str());
  }
  return 0;
}

}  // namespace smarm::cli
