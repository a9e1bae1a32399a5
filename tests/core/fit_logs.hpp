// Measured logs made by the project for the fit's tests and benchmark: a scenario run with
// known parameters, noise added to θ and T from a seeded stream, some samples dropped, and
// the log written and read back as a CSV, as a rig's log would be.
#pragma once

#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/csv.hpp"
#include "core/scenario/presets.hpp"
#include "core/sim/simulator.hpp"

namespace smarm::fit_testing {

struct LogRecipe {
  Scenario truth = load_preset("paper-hysteresis");
  double theta_noise_deg = 0.2;
  double temperature_noise_K = 1.0;
  std::uint64_t seed = 1;
  std::set<std::size_t> dropped;  ///< Sample numbers left out of the log.
};

/// The paper's hysteresis run with every parameter the issue names 20 % away from Table 1
/// (h0 +20 %, A_s −20 %... of the values in °C, ε_L +20 %), at `rate_hz`.
inline Scenario changed_truth(double rate_hz, double duration_s = 480.0) {
  Scenario s = load_preset("paper-hysteresis");
  s.output_rate_hz = rate_hz;
  s.duration_s = duration_s;
  s.plant.h0_W_per_m2K *= 1.2;  // 24
  s.plant.A_s_C *= 1.2;         // 105.6
  s.plant.A_f_C *= 1.2;         // 117.6
  s.plant.M_s_C *= 0.8;         // 57.6
  s.plant.M_f_C *= 0.8;         // 49.6
  s.plant.eps_L *= 1.2;         // 0.0276
  return s;
}

/// The CSV text of the recipe's log: t_s, voltage_V, theta_deg, temperature_C.
inline std::string make_log_text(const LogRecipe& r) {
  Simulator sim(r.truth);
  const auto samples = sim.run_to_end();
  std::mt19937_64 rng(r.seed);
  std::normal_distribution<double> theta(0.0, r.theta_noise_deg), temp(0.0, r.temperature_noise_K);
  std::ostringstream out;
  out << "# a log made by the fit's tests\nt_s,voltage_V,theta_deg,temperature_C\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    const double dt = theta(rng), dT = temp(rng);  // drawn for every sample, dropped or not
    if (r.dropped.count(i)) continue;
    write_csv_time(out, s.t_s);
    write_csv_cell(out, s.voltage_V);
    write_csv_cell(out, s.theta_deg + dt);
    write_csv_cell(out, s.temperature_C + dT);
    out << '\n';
  }
  return out.str();
}

inline CsvLog make_log(const LogRecipe& r) {
  std::istringstream in(make_log_text(r));
  return read_csv_log(in);
}

}  // namespace smarm::fit_testing
