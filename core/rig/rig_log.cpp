#include "core/rig/rig_log.hpp"

#include <cmath>

#include "core/base/text.hpp"
#include "core/control/controller_registry.hpp"
#include "core/io/csv.hpp"

namespace smarm {

const std::vector<std::string_view>& rig_log_columns() {
  static const std::vector<std::string_view> columns{"t_s",
                                                     "theta_deg",
                                                     "temperature_C",
                                                     "voltage_V",
                                                     "theta_ref_deg",
                                                     "error_deg",
                                                     "omega_est_deg_s",
                                                     "command_V",
                                                     "sent_V",
                                                     "model_theta_deg",
                                                     "model_temperature_C",
                                                     "model_martensite",
                                                     "model_stress_MPa",
                                                     "theta_diff_deg",
                                                     "temperature_diff_C",
                                                     "period_ms",
                                                     "garbled",
                                                     "dropped"};
  return columns;
}

RigLogWriter::RigLogWriter(std::ostream& out, const std::string& port, const Scenario& scenario)
    : out_(out) {
  out_ << "# smarm rig log: " << printable(port) << "; scenario " << printable(scenario.name)
       << ", " << summary(scenario.controller) << "\n";
  out_ << "# measured: theta_deg, temperature_C (nan: not measured), voltage_V (applied); "
          "model_*: the model twin on the same voltage; *_diff: measured - model\n";
  bool first = true;
  for (const auto c : rig_log_columns()) {
    out_ << (first ? "" : ",") << c;
    first = false;
  }
  out_ << '\n';
}

void RigLogWriter::hello(const RigHello& h) {
  out_ << "# rig: smarm-rig " << printable(h.version) << ", v_max " << num(h.v_max_V) << " V\n";
}

void RigLogWriter::write(const RigRecord& r) {
  write_csv_time(out_, r.t_s);
  write_csv_cell(out_, r.theta_deg);
  write_csv_cell(out_, r.temperature_C);
  write_csv_cell(out_, r.voltage_V);
  write_csv_cell(out_, r.theta_ref_deg);
  write_csv_cell(out_, r.theta_ref_deg - r.theta_deg);
  write_csv_cell(out_, r.omega_deg_s);
  write_csv_cell(out_, r.command_V);
  write_csv_cell(out_, r.sent_V);
  write_csv_cell(out_, r.model.theta_deg);
  write_csv_cell(out_, r.model.temperature_C);
  write_csv_cell(out_, r.model.martensite);
  write_csv_cell(out_, r.model.stress_MPa);
  write_csv_cell(out_, r.theta_deg - r.model.theta_deg);
  write_csv_cell(out_, r.temperature_C - r.model.temperature_C);
  write_csv_cell(out_, r.period_ms);
  write_csv_cell(out_, static_cast<double>(r.garbled));
  write_csv_cell(out_, static_cast<double>(r.dropped));
  out_ << '\n';
}

void RigLogWriter::finish(const RigOutcome& o) {
  out_ << "# end: " << to_string(o.end.kind) << " at t = " << num(o.end.t_s)
       << " s: " << printable(o.end.message) << "\n";
  out_ << "# samples " << o.samples << ", garbled " << o.garbled << ", dropped " << o.dropped
       << ", stop sent " << (o.stop_sent ? "yes" : "no") << "\n";
  out_ << "# " << describe(o.period) << "\n";
}

}  // namespace smarm
