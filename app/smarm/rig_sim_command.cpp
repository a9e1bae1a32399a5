#include "app/smarm/rig_sim_command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <CLI/CLI.hpp>

#include "app/smarm/exit_status.hpp"
#include "app/smarm/option_values.hpp"
#include "app/smarm/rig_number.hpp"
#include "app/smarm/signals.hpp"
#include "core/rig/rig_simulator.hpp"

namespace smarm::cli {

CLI::App* add_rig_sim_command(CLI::App& app, RigSimOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "rig-sim", "Simulate a rig in real time on a pty or a serial port (docs/rig.md)");
  add_scenario_source(*cmd, opt.scenario, "The rig's plant from a built-in preset");
  cmd->add_option("--set", opt.scenario.overrides, "Override a scenario key (as smarm run)")
      ->type_name("KEY=VALUE");
  cmd->add_flag("--pty", opt.pty, "Open a pseudo-terminal and print its device path");
  cmd->add_option("--port", opt.port, "Speak on this serial device instead")->type_name("DEV");
  cmd->add_option("--offset", opt.offsets,
                  "The rig's plant differs from the scenario so: plant.h0_W_per_m2K=90")
      ->type_name("KEY=VALUE");
  cmd->add_option("--noise-deg", opt.noise_deg, "Angle noise, standard deviation, deg")
      ->type_name("X");
  cmd->add_option("--noise-C", opt.noise_C, "Temperature noise, standard deviation, °C")
      ->type_name("X");
  cmd->add_flag("--no-temperature", opt.no_temperature, "Send the temperature as nan");
  cmd->add_option("--delay-ms", opt.delay_ms, "Each data line leaves this late, ms")
      ->type_name("MS");
  cmd->add_option("--drop", opt.drop, "Probability that a data line is lost")->type_name("P");
  cmd->add_option("--garble", opt.garble, "Probability that a data line is garbled")
      ->type_name("P");
  cmd->add_option("--stall-at", opt.stall_at, "Stop streaming at this rig time, s")->type_name("S");
  cmd->add_option("--rate-hz", opt.rate_hz, "Data lines a second (default 100)")->type_name("HZ");
  cmd->add_option("--v-max", opt.v_max, "The rig's voltage limit (default: the actuator's)")
      ->type_name("V");
  cmd->add_option("--seed", opt.seed, "Seed of the noise, drops and garbling")->type_name("N");
  cmd->add_option("--duration", opt.duration, "End after this rig time, s (default: never)")
      ->type_name("S");
  cmd->add_option("--events", opt.events, "Log each event (hello, S, stall, watchdog) here")
      ->type_name("FILE");
  return cmd;
}

int rig_sim_command(const RigSimOptions& opt) {
  if (opt.pty == !opt.port.empty()) throw BadInput("rig-sim: give either --pty or --port DEV");
  ScenarioOptions so = opt.scenario;
  for (const auto& o : opt.offsets) so.overrides.push_back(o);
  RigSimSettings s;
  if (so.file.empty() && so.preset.empty()) {
    ScenarioDocument d{scenario_to_json(Scenario{}), "the default scenario", {}};
    for (const auto& a : so.overrides) apply_override(d.doc, a);
    s.scenario = parse_scenario_document(d, so.overrides);
  } else {
    s.scenario = build_scenario(so);
  }
  s.noise_deg = rig_number("--noise-deg", opt.noise_deg);
  s.noise_C = rig_number("--noise-C", opt.noise_C);
  s.measures_temperature = !opt.no_temperature;
  s.delay_ms = rig_number("--delay-ms", opt.delay_ms);
  s.drop = rig_number("--drop", opt.drop);
  s.garble = rig_number("--garble", opt.garble);
  s.rate_hz = rig_number("--rate-hz", opt.rate_hz);
  if (!opt.v_max.empty()) s.v_max_V = rig_number("--v-max", opt.v_max);
  if (!opt.stall_at.empty()) s.stall_at_s = parse_seconds("--stall-at", opt.stall_at);
  if (!opt.duration.empty()) s.duration_s = parse_seconds("--duration", opt.duration);
  s.seed = parse_count("--seed", opt.seed, 0, 0xffffffffffffffffull, "a whole number >= 0");
  try {
    check(s);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }

  // A live record, line by line as things happen (a test reads when S arrived).
  std::ofstream events;
  if (!opt.events.empty()) {
    events.open(opt.events, std::ios::out | std::ios::trunc);
    if (!events) throw BadInput("--events " + opt.events + ": cannot be written");
  }
  std::string slave;
  SerialPort port = opt.pty ? SerialPort::open_pty(slave) : SerialPort::open(opt.port);
  RigSimulator sim(std::move(port), s, opt.events.empty() ? nullptr : &events);
  if (opt.pty) {
    std::printf("%s\n", slave.c_str());
    std::fflush(stdout);
  }
  stop_on_termination();
  const RigSimOutcome o = sim.run(stop_flag());
  std::fprintf(stderr,
               "rig-sim: %.2f s, %ld lines sent, %ld dropped, %ld garbled; %ld commands (%ld S), "
               "%ld bad\n",
               o.end_s, o.lines_sent, o.dropped, o.garbled, o.commands, o.stops, o.bad_commands);
  return 0;
}

}  // namespace smarm::cli
