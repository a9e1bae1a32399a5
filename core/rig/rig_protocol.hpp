// The rig's serial protocol (docs/rig.md, "Protocol"): lines of ASCII at 115200 baud, 8N1,
// each ended by '\n' (a '\r' before it is allowed). Pure functions: a line in, a message or a
// one-line reason out; a message in, its line out. Nothing here touches a port.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <variant>

namespace smarm {

/// The line speed of the rig, baud.
inline constexpr int kRigBaud = 115200;
/// The device name a rig's HELLO line carries.
inline constexpr std::string_view kRigDeviceName = "smarm-rig";
/// The longest line either side sends, bytes without its end of line: a longer one is
/// garbled (the reader drops it, counted, up to its next end of line).
inline constexpr std::size_t kMaxRigLineBytes = 96;
/// The rate at which a rig streams D lines unless told otherwise, Hz.
inline constexpr double kRigDefaultRateHz = 100.0;

/// `HELLO smarm-rig <version> <v_max_V>`: the rig after a reset or an `H`.
struct RigHello {
  std::string version;   ///< The firmware's version, one word ("1.0").
  double v_max_V = 0.0;  ///< The highest voltage the rig applies (it clamps V commands to it).
};

/// `D <t_ms> <theta_deg> <temperature_C|nan> <voltage_V>`: one sample of the rig.
struct RigData {
  double t_ms = 0.0;       ///< The rig's clock since its reset or `H`, ms.
  double theta_deg = 0.0;  ///< Measured joint angle, deg.
  double temperature_C = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not measured.
  double voltage_V = 0.0;  ///< The wire voltage applied from this sample on, V.
};

/// `E <message>`: a fault the rig detected (it has set 0 V).
struct RigFault {
  std::string message;
};

/// A line that is none of the above: why, in one line quoting at most a few dozen bytes.
struct RigLineError {
  std::string reason;
};

/// What a line from the rig is.
using RigLine = std::variant<RigLineError, RigHello, RigData, RigFault>;

/// Parses one line from the rig, without its '\n' (a trailing '\r' is ignored). Numbers are
/// C-locale decimals; only the temperature may be `nan`; the voltage must be ≥ 0, the
/// v_max positive. Never throws.
RigLine parse_rig_line(std::string_view line);

/// A command from the PC: `V <volts>` (set the wire voltage; the rig clamps it to
/// [0, v_max]), `S` (stop: 0 V) or `H` (hello: the rig answers HELLO, sets 0 V and restarts
/// its clock at t = 0).
struct HostCommand {
  enum class Kind { voltage, stop, hello };
  Kind kind = Kind::stop;
  double volts = 0.0;  ///< For `V`: as sent (finite; the rig clamps it).
};

/// What a line from the PC is.
using HostLine = std::variant<RigLineError, HostCommand>;

/// Parses one line from the PC (the rig simulator's side), as parse_rig_line(). Never throws.
HostLine parse_host_line(std::string_view line);

// Each line as sent, '\n' included; numbers in the C locale.
std::string format_hello(const RigHello& h);
/// t to the ms, θ and T to 0.001, V to 0.001 (T as `nan` when not measured).
std::string format_data(const RigData& d);
/// The message cut to fit kMaxRigLineBytes, control bytes replaced by '?'.
std::string format_fault(std::string_view message);
/// `V <volts>` to the mV. Throws std::invalid_argument on a voltage that is not finite.
std::string format_voltage_command(double volts);
std::string format_stop_command();
std::string format_hello_command();

}  // namespace smarm
