// Time signals for the joint-angle reference and the open-loop voltage program.
//
// A SignalSpec holds numbers in the unit of its owner (degrees for a reference, volts for a
// voltage program); Signal evaluates it, scaled into the core's unit (radians, volts).
// Conventions, all in docs/model.md "Signals": sine, square and triangle swing by ±amplitude
// around offset; the triangle starts at its minimum and the square at its maximum; a step
// goes from offset to offset + amplitude at start_s; before start_s every other signal holds
// the value it starts with.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace smarm {

enum class SignalType { constant, step, sine, square, triangle, ramp, chirp, table };

/// All signal types, in menu order.
inline constexpr SignalType kSignalTypes[] = {
    SignalType::constant, SignalType::step, SignalType::sine,  SignalType::square,
    SignalType::triangle, SignalType::ramp, SignalType::chirp, SignalType::table};

std::string_view to_string(SignalType t);
std::optional<SignalType> signal_type_from_string(std::string_view s);

struct SignalSpec {
  SignalType type = SignalType::constant;
  double offset = 0.0;               ///< Owner's unit (deg or V).
  double amplitude = 0.0;            ///< Owner's unit.
  double period_s = 60.0;            ///< sine, square, triangle.
  double start_s = 0.0;              ///< Step time; start of every other signal.
  double rise_time_s = 10.0;         ///< ramp: offset → offset + amplitude in this time.
  double start_frequency_Hz = 0.01;  ///< chirp, at start_s.
  double end_frequency_Hz = 0.1;     ///< chirp, from start_s + sweep_time_s on.
  double sweep_time_s = 120.0;       ///< chirp.
  std::vector<std::pair<double, double>> points;  ///< table: (time s, value), times increasing.
  std::string file;  ///< table: the CSV the points came from, as written in the scenario.

  bool operator==(const SignalSpec&) const = default;
};

/// The shortest period, rise time, sweep time or table step a signal may have, s. The
/// fastest motion the model represents is the end stop's (about 1 ms); a signal faster than
/// that is nothing the arm could follow, and would only make the solver restart at every
/// corner (docs/model.md §5).
inline constexpr double kMinSignalTime_s = 1e-3;
/// The highest chirp frequency, Hz (one period per kMinSignalTime_s).
inline constexpr double kMaxSignalFrequency_Hz = 1.0 / kMinSignalTime_s;

/// The largest offset, amplitude or table value a signal may have, in its owner's unit
/// (degrees, volts): a million degrees is 2800 turns of the arm and a million volts no
/// wire's supply, and far beyond it (1e308) the controller's arithmetic overflows inside
/// the solver.
inline constexpr double kMaxSignalValue = 1e6;

/// Returns what is wrong with the spec ("period_s: must be positive"), or nothing.
std::optional<std::string> check(const SignalSpec& spec);

/// Reads (time, value) rows from CSV text: two numeric columns, '#' comments, an optional
/// header line. Throws std::runtime_error naming the line on bad input.
std::vector<std::pair<double, double>> parse_table_csv(std::string_view text);

class Signal {
 public:
  /// `scale` converts the spec's unit into the caller's (π/180 for degrees to radians).
  explicit Signal(SignalSpec spec, double scale = 1.0);

  double value(double t_s) const;
  double rate(double t_s) const;  ///< d value / dt, per second (0 across jumps).
  struct ValueAndRate {
    double value, rate;
  };
  /// value(t_s) and rate(t_s), the same numbers, a sine's sine and cosine computed together
  /// (the simulator asks for both at every right-hand side).
  ValueAndRate value_and_rate(double t_s) const;
  /// First time strictly after t_s at which the value or its rate is discontinuous.
  std::optional<double> next_breakpoint(double t_s) const;
  const SignalSpec& spec() const { return spec_; }

 private:
  double chirp_phase(double tau) const;
  double chirp_frequency(double tau) const;

  SignalSpec spec_;
  double scale_;
};

}  // namespace smarm
