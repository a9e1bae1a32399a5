// smarm: the headless command-line tool. main() declares the commands, each in a file of its
// own (app/smarm/*_command.hpp), runs the one asked for and turns what it throws into one
// line on stderr and the exit status.
#include <cstdio>
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "app/smarm/compare_command.hpp"
#include "app/smarm/exit_status.hpp"
#include "app/smarm/fit_command.hpp"
#include "app/smarm/merge_command.hpp"
#include "app/smarm/paper_command.hpp"
#include "app/smarm/presets_command.hpp"
#include "app/smarm/replay_command.hpp"
#include "app/smarm/rig_command.hpp"
#include "app/smarm/rig_sim_command.hpp"
#include "app/smarm/run_command.hpp"
#include "app/smarm/signals.hpp"
#include "app/smarm/sweep_command.hpp"
#include "core/base/file_io.hpp"
#include "core/base/text.hpp"
#include "core/sim/simulator.hpp"
#include "core/solve/cvode_integrator.hpp"
#include "core/solve/ode_system.hpp"
#include "smarm_version.hpp"

namespace {

// Every command's --help ends with these (CLI11 gives a subcommand its parent's footer).
constexpr const char* kFooter = R"(Examples:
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
  smarm fit rig.csv --preset identify-cooling --param plant.h0_W_per_m2K --out fitted.json
  smarm rig-sim --pty --preset step --offset plant.h0_W_per_m2K=90   (prints /dev/pts/N)
  smarm rig --port /dev/pts/N --preset step --duration 20 --csv rig.csv
  smarm presets

Exit status: 0 success, 2 bad input or an output that cannot be written (the message names
the file, key and reason), 3 solver failure (the message gives the simulated time), 4 the
rig ended a `smarm rig` run early (fault, no data, hang-up, safety; the log is kept), 130
interrupted (Ctrl-C; a sweep writes the rows finished so far, a run leaves no file, a rig
run sends S and keeps its log).)";

}  // namespace

int main(int argc, char** argv) {
  using namespace smarm::cli;
  clean_up_on_signals();
  CLI::App app{"smarm: simulate the SMA-actuated arm and its adaptive controller, headless"};
  app.set_version_flag("--version", std::string("smarm ") + smarm::kVersionString + "\n" +
                                        smarm::numerics_description());
  app.require_subcommand(1);
  app.footer(kFooter);

  // In the order `smarm --help` lists them.
  RunOptions run;
  CLI::App* run_cmd = add_run_command(app, run);
  CLI::App* presets_cmd = add_presets_command(app);
  PaperOptions paper;
  CLI::App* paper_cmd = add_paper_command(app, paper);
  CompareOptions compare;
  CLI::App* compare_cmd = add_compare_command(app, compare);
  ReplayOptions replay;
  CLI::App* replay_cmd = add_replay_command(app, replay);
  SweepOptions sweep;
  CLI::App* sweep_cmd = add_sweep_command(app, sweep);
  MergeOptions merge;
  CLI::App* merge_cmd = add_merge_command(app, merge);
  FitOptions fit;
  CLI::App* fit_cmd = add_fit_command(app, fit);
  RigOptions rig;
  CLI::App* rig_cmd = add_rig_command(app, rig);
  RigSimOptions rig_sim;
  CLI::App* rig_sim_cmd = add_rig_sim_command(app, rig_sim);

  // Without a command CLI11 says only that a subcommand is required: the messages name them.
  std::string commands;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    commands += (commands.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::fprintf(stderr, "smarm: unknown command '%s' (commands: %s; smarm --help)\n",
                 smarm::excerpt(argv[1]).c_str(), commands.c_str());
    return kExitBadInput;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string see = app.get_subcommands().empty()
                                ? "commands: " + commands + "; smarm --help"
                                : "see smarm --help";
    std::cerr << "smarm: error: " << e.what() << " (" << see << ")\n";
    return kExitBadInput;
  }

  int status = 0;
  try {
    if (*run_cmd) status = run_command(run);
    if (*presets_cmd) status = presets_command();
    if (*paper_cmd) status = paper_command(paper);
    if (*compare_cmd) status = compare_command(compare);
    if (*replay_cmd) status = replay_command(replay);
    if (*sweep_cmd) status = sweep_command(sweep);
    if (*merge_cmd) status = merge_command(merge);
    if (*fit_cmd) status = fit_command(fit);
    if (*rig_cmd) status = rig_command(rig);
    if (*rig_sim_cmd) status = rig_sim_command(rig_sim);
    // Rows or a summary lost on a full disk or a closed pipe are a failure, not a success.
    smarm::check_standard_output();
  } catch (const smarm::SolverError& e) {
    std::fprintf(stderr, "smarm: solver failed at t = %s s: %s\n", smarm::num(e.t_s()).c_str(),
                 e.what());
    return kExitSolverFailed;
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
