// A rig run's CSV log (docs/rig.md, "The log"): per sample the measured columns under the
// names `smarm fit` reads (t_s, theta_deg, temperature_C, voltage_V: the voltage the rig
// applied), the command, the model twin's columns (model_*), their differences, the loop's
// period and the running counts of garbled and dropped lines; '#' lines before the header say
// where it came from and lines after the last row how the run ended and the loop's jitter.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/rig/rig_session.hpp"

namespace smarm {

/// The columns, in order.
const std::vector<std::string_view>& rig_log_columns();

class RigLogWriter {
 public:
  /// Writes the '#' lines naming the port and the scenario, and the header.
  RigLogWriter(std::ostream& out, const std::string& port, const Scenario& scenario);
  /// The rig's HELLO, as a '#' line (before the first row).
  void hello(const RigHello& h);
  void write(const RigRecord& r);
  /// The '#' lines of the end: why it ended, the counts, the period's mean, p99 and max.
  void finish(const RigOutcome& o);

 private:
  std::ostream& out_;
};

}  // namespace smarm
