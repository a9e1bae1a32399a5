// A measured log made ready for a fit (docs/identification.md): its times, the voltage that
// drives the plant in open loop, and the outputs the fit compares, each checked row by row.
#pragma once

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/control/signal.hpp"
#include "core/io/csv.hpp"

namespace smarm {

/// A log or a fit request that cannot be used: the message is one line naming the line of
/// the log, the column or the option that is wrong.
class FitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The fewest samples a fit accepts in its window: below that no noise can be estimated.
inline constexpr std::size_t kMinFitSamples = 10;

/// One measured output the fit compares: a column of the log, and its noise (the standard
/// deviation of a measurement, in the column's unit: 0.2 for θ in degrees), or NaN to
/// estimate it from the residual.
struct FitOutput {
  std::string column;
  double sigma = std::numeric_limits<double>::quiet_NaN();
};

/// The columns a fit may compare: the plant's outputs a rig can measure.
const std::vector<std::string>& fittable_columns();

/// The part of a log a fit uses. Times are the simulation's: the log's first sample is t = 0
/// (the plant starts there at rest, at ambient temperature).
struct FitData {
  double t0_s = 0.0;               ///< The log's time of its first sample, s.
  std::vector<double> t_s;         ///< Every sample up to the window's end, from 0, s.
  std::vector<double> voltage_V;   ///< The voltage of each, V.
  std::size_t first = 0;           ///< The window: the samples first … t_s.size() − 1.
  std::vector<FitOutput> outputs;  ///< What is compared.
  /// measured[k][i]: output k at sample i (NaN before the window).
  std::vector<std::vector<double>> measured;
  std::size_t window_size() const { return t_s.size() - first; }
};

/// The fit's data from a log read by read_csv_log(): the voltage_V column and each output's
/// column must be there, each a number on every row of the window (the voltage on every row
/// from the first), with at least kMinFitSamples rows in the window [from_s, to_s] (log
/// times; ±infinity: all) and rows at least kMinSignalTime_s apart. Without outputs, every
/// fittable column the log has. Throws FitError naming `source`, the line and the column.
FitData fit_data(const CsvLog& log, std::vector<FitOutput> outputs, const std::string& source,
                 double from_s = -std::numeric_limits<double>::infinity(),
                 double to_s = std::numeric_limits<double>::infinity());

/// The voltage program that replays the log (docs/identification.md): a table, linear
/// between the samples, with a breakpoint wherever the slope changes by more than
/// `tolerance_V` (a point within that of the straight line through its neighbours is no
/// corner: a triangle logged at 100 Hz is its few corners, not 48 000 solver restarts).
SignalSpec voltage_program(const FitData& data, double tolerance_V = 1e-8);

}  // namespace smarm
