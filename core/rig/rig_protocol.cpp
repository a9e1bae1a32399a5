#include "core/rig/rig_protocol.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/base/text.hpp"

namespace smarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The line's words, split at single spaces or tabs (runs of them count as one).
std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

/// A finite decimal number, the whole word (from_chars: the C locale whatever the process's).
std::optional<double> number(std::string_view word) {
  double v = 0.0;
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

RigLineError error(std::string what, std::string_view line) {
  return {what + ": '" + excerpt(line, 30) + "'"};
}

std::string_view trimmed(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

}  // namespace

RigLine parse_rig_line(std::string_view raw) {
  const std::string_view line = trimmed(raw);
  if (line.size() > kMaxRigLineBytes) return error("line too long", line);
  const auto w = words_of(line);
  if (w.empty()) return error("empty line", line);
  if (w[0] == "D") {
    if (w.size() != 5) return error("a D line has 4 numbers", line);
    const auto t = number(w[1]);
    const auto theta = number(w[2]);
    const auto volts = number(w[4]);
    std::optional<double> temp = w[3] == "nan" ? std::optional<double>(kNaN) : number(w[3]);
    if (!t || *t < 0.0) return error("D: t_ms is not a time", line);
    if (!theta) return error("D: theta_deg is not a number", line);
    if (!temp) return error("D: temperature_C is not a number or nan", line);
    if (!volts || *volts < 0.0) return error("D: voltage_V is not a voltage", line);
    return RigData{*t, *theta, *temp, *volts};
  }
  if (w[0] == "HELLO") {
    if (w.size() != 4) return error("a HELLO line has a name, a version and v_max", line);
    if (w[1] != kRigDeviceName) return error("HELLO: not a smarm-rig", line);
    const auto v_max = number(w[3]);
    if (!v_max || *v_max <= 0.0) return error("HELLO: v_max_V is not a positive number", line);
    return RigHello{std::string(w[2]), *v_max};
  }
  if (w[0] == "E") {
    // The message is the rest of the line as sent, after "E ".
    const std::size_t at = line.find_first_not_of(" \t", line.find('E') + 1);
    const std::string message =
        at == std::string_view::npos ? std::string("(no message)") : printable(line.substr(at));
    return RigFault{message};
  }
  return error("unknown line", line);
}

HostLine parse_host_line(std::string_view raw) {
  const std::string_view line = trimmed(raw);
  if (line.size() > kMaxRigLineBytes) return error("line too long", line);
  const auto w = words_of(line);
  if (w.empty()) return error("empty line", line);
  if (w[0] == "V") {
    if (w.size() != 2) return error("a V line has one number", line);
    const auto v = number(w[1]);
    if (!v) return error("V: not a number", line);
    return HostCommand{HostCommand::Kind::voltage, *v};
  }
  if (w.size() == 1 && w[0] == "S") return HostCommand{HostCommand::Kind::stop, 0.0};
  if (w.size() == 1 && w[0] == "H") return HostCommand{HostCommand::Kind::hello, 0.0};
  return error("unknown command", line);
}

std::string format_hello(const RigHello& h) {
  return "HELLO " + std::string(kRigDeviceName) + " " + h.version + " " + fixed(h.v_max_V, 3) +
         "\n";
}

std::string format_data(const RigData& d) {
  const std::string temp = std::isnan(d.temperature_C) ? "nan" : fixed(d.temperature_C, 3);
  return "D " + fixed(d.t_ms, 0) + " " + fixed(d.theta_deg, 3) + " " + temp + " " +
         fixed(d.voltage_V, 3) + "\n";
}

std::string format_fault(std::string_view message) {
  std::string line = "E ";
  for (const char c : message) {
    if (line.size() >= kMaxRigLineBytes) break;
    const auto u = static_cast<unsigned char>(c);
    line += (u < 0x20 || u >= 0x7f) ? '?' : c;
  }
  return line + "\n";
}

std::string format_voltage_command(double volts) {
  if (!std::isfinite(volts)) throw std::invalid_argument("V: the voltage is not a number");
  return "V " + fixed(volts, 3) + "\n";
}

std::string format_stop_command() { return "S\n"; }
std::string format_hello_command() { return "H\n"; }

}  // namespace smarm
