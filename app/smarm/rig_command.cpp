#include "app/smarm/rig_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/output_file.hpp"
#include "app/smarm/rig_number.hpp"
#include "app/smarm/signals.hpp"
#include "core/base/text.hpp"
#include "core/rig/rig_log.hpp"
#include "core/rig/rig_session.hpp"

namespace smarm::cli {
namespace {

/// Root mean squares of the run, for the summary.
struct RunErrors {
  double sum_track = 0.0, sum_diff = 0.0;
  long n_track = 0, n_diff = 0;
  void add(const RigRecord& r) {
    const double e = r.theta_ref_deg - r.theta_deg;
    if (std::isfinite(e)) sum_track += e * e, ++n_track;
    const double d = r.theta_deg - r.model.theta_deg;
    if (std::isfinite(d)) sum_diff += d * d, ++n_diff;
  }
  static double rms(double s, long n) { return n ? std::sqrt(s / static_cast<double>(n)) : NAN; }
};

}  // namespace

CLI::App* add_rig_command(CLI::App& app, RigOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "rig", "Run a scenario's controller on a rig over a serial port, the model beside it");
  cmd->add_option("--port", opt.port, "The rig's serial device (/dev/ttyACM0, a pty)")
      ->type_name("DEV")
      ->required();
  add_scenario_source(*cmd, opt.scenario, "The controller and reference of a built-in preset");
  add_scenario_changes(*cmd, opt.scenario, "Override a scenario key (as smarm run)",
                       "The run's length on the rig's clock, s (overrides duration_s)");
  cmd->add_option("--csv", opt.csv, "Write the log here (- for standard output)")
      ->type_name("OUT.csv")
      ->required();
  cmd->add_option("--watchdog-ms", opt.watchdog_ms,
                  "Send S after this long without data, ms (default 120)")
      ->type_name("MS");
  cmd->add_option("--omega-filter", opt.omega_filter_s,
                  "Time constant of the rate estimate, s (default 0.1)")
      ->type_name("S");
  cmd->add_option("--max-temperature", opt.max_temperature_C,
                  "Send S when the measured wire temperature passes this, °C (default 150)")
      ->type_name("C");
  cmd->add_flag("--json", opt.json, "Print the summary as one JSON object");
  return cmd;
}

int rig_command(const RigOptions& opt) {
  if (opt.scenario.file.empty() && opt.scenario.preset.empty()) {
    throw BadInput("rig: give a scenario file or --preset (its controller runs on the rig)");
  }
  RigSessionSettings settings;
  settings.scenario = build_scenario(opt.scenario);
  const double watchdog_ms = rig_number("--watchdog-ms", opt.watchdog_ms);
  if (!(watchdog_ms >= 20.0 && watchdog_ms <= 5000.0)) {
    throw BadInput("--watchdog-ms " + opt.watchdog_ms + ": must be in [20, 5000] ms");
  }
  settings.watchdog = std::chrono::milliseconds(std::lround(watchdog_ms));
  settings.omega_filter_s = rig_number("--omega-filter", opt.omega_filter_s);
  if (!(settings.omega_filter_s >= 0.0)) {
    throw BadInput("--omega-filter " + opt.omega_filter_s + ": must be >= 0 s");
  }
  settings.safety.max_temperature_C = rig_number("--max-temperature", opt.max_temperature_C);

  OutputFile csv = open_output("--csv", opt.csv);
  FILE* summary_out = csv.path == "-" ? stderr : stdout;
  std::optional<RigSession> session;
  try {
    session.emplace(SerialPort::open(opt.port), settings);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  RigLogWriter log(csv.file->stream(), opt.port, settings.scenario);
  RunErrors errors;
  RigSink sink;
  sink.record = [&](const RigRecord& r) {
    log.write(r);
    errors.add(r);
  };
  sink.event = [&](const RigEvent& e) {
    if (e.kind == RigEventKind::connected) log.hello(e.hello);
    if (e.kind != RigEventKind::garbled) std::fprintf(stderr, "rig: %s\n", e.message.c_str());
  };
  // Ctrl-C, kill and a closed terminal stop the rig with S and keep the log.
  stop_on_termination();
  const RigOutcome o = session->run(stop_flag(), sink);
  session.reset();
  log.finish(o);
  commit(csv);

  const double rms_track = RunErrors::rms(errors.sum_track, errors.n_track);
  const double rms_diff = RunErrors::rms(errors.sum_diff, errors.n_diff);
  if (opt.json) {
    nlohmann::json j;
    j["end"] = to_string(o.end.kind);
    j["message"] = o.end.message;
    j["t_end_s"] = o.end.t_s;
    j["samples"] = o.samples;
    j["garbled"] = o.garbled;
    j["dropped"] = o.dropped;
    j["stop_sent"] = o.stop_sent;
    j["rig_version"] = o.hello.version;
    j["rig_v_max_V"] = o.hello.v_max_V;
    const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; };
    j["rms_tracking_error_deg"] = number(rms_track);
    j["rms_model_difference_deg"] = number(rms_diff);
    j["period_ms"] = {{"count", o.period.count},          {"mean", number(o.period.mean_ms)},
                      {"sd", number(o.period.stddev_ms)}, {"p99", number(o.period.p99_ms)},
                      {"max", number(o.period.max_ms)},   {"min", number(o.period.min_ms)}};
    if (csv.path != "-") j["csv"] = csv.path;
    std::fputs((j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n").c_str(),
               summary_out);
  } else {
    std::fprintf(
        summary_out,
        "rig run: %s at t = %s s (%s)\n  samples %ld, garbled %ld, dropped %ld, S sent %s\n"
        "  RMS tracking error %s deg, RMS measured - model %s deg\n  %s\n",
        to_string(o.end.kind), num(o.end.t_s).c_str(), o.end.message.c_str(), o.samples, o.garbled,
        o.dropped, o.stop_sent ? "yes" : "no", num(rms_track).c_str(), num(rms_diff).c_str(),
        describe(o.period).c_str());
  }
  switch (o.end.kind) {
    case RigEventKind::finished:
      return 0;
    case RigEventKind::stopped:
      return kExitInterrupted;
    default:
      return kExitRigStopped;
  }
}

}  // namespace smarm::cli
