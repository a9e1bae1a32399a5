// The rig simulator as a PC sees it over a pty (docs/rig.md §1, §5): silent until H, then
// HELLO and D lines at its rate; V clamped to v_max and applied from a later sample; S;
// lines that are no command ignored.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "core/rig/rig_protocol.hpp"
#include "core/rig/rig_simulator.hpp"
#include "core/scenario/presets.hpp"

namespace smarm {
namespace {

using namespace std::chrono_literals;

/// Reads lines until one is a D line, within `timeout`; nothing when none came.
std::optional<RigData> next_data(SerialPort& port, std::vector<std::string>& queue,
                                 std::chrono::milliseconds timeout = 1000ms) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (queue.empty()) port.read_lines(20ms, queue);
    while (!queue.empty()) {
      const RigLine l = parse_rig_line(queue.front());
      queue.erase(queue.begin());
      if (const auto* d = std::get_if<RigData>(&l)) return *d;
    }
  }
  return std::nullopt;
}

TEST(RigSimulator, SpeaksTheProtocolAndIgnoresWhatIsNoCommand) {
  std::string slave;
  SerialPort master = SerialPort::open_pty(slave);
  RigSimSettings s;
  s.scenario = load_preset("step");
  s.v_max_V = 6.0;
  s.duration_s = 3.0;
  RigSimulator sim(std::move(master), s);
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return sim.run(stop); });

  SerialPort pc = SerialPort::open(slave);
  std::vector<std::string> lines;
  EXPECT_EQ(pc.read_lines(200ms, lines), SerialPort::ReadStatus::timeout) << "silent until H";
  pc.write_line("junk\n");
  pc.write_line("V abc\n");
  pc.write_line(format_hello_command());
  ASSERT_EQ(pc.read_lines(1000ms, lines), SerialPort::ReadStatus::data);
  const RigLine hello = parse_rig_line(lines.front());
  lines.erase(lines.begin());
  ASSERT_TRUE(std::holds_alternative<RigHello>(hello));
  EXPECT_DOUBLE_EQ(std::get<RigHello>(hello).v_max_V, 6.0);

  const auto first = next_data(pc, lines);
  ASSERT_TRUE(first);
  EXPECT_DOUBLE_EQ(first->t_ms, 0.0);
  EXPECT_DOUBLE_EQ(first->voltage_V, 0.0);
  pc.write_line(format_voltage_command(50.0));  // beyond v_max: clamped
  double t_applied = -1.0;
  for (int i = 0; i < 20 && t_applied < 0.0; ++i) {
    const auto d = next_data(pc, lines);
    ASSERT_TRUE(d);
    if (d->voltage_V > 0.0) {
      EXPECT_DOUBLE_EQ(d->voltage_V, 6.0);
      t_applied = d->t_ms;
    }
  }
  EXPECT_GT(t_applied, 0.0) << "a V applies from a later sample";
  pc.write_line(format_stop_command());
  bool zero = false;
  for (int i = 0; i < 20 && !zero; ++i) {
    const auto d = next_data(pc, lines);
    ASSERT_TRUE(d);
    EXPECT_GT(d->t_ms, t_applied);
    zero = d->voltage_V == 0.0;
  }
  EXPECT_TRUE(zero);
  stop = true;
  const RigSimOutcome o = done.get();
  EXPECT_EQ(o.bad_commands, 2);
  EXPECT_EQ(o.stops, 1);
  EXPECT_EQ(o.commands, 3);
}

TEST(RigSimulator, WithoutCommandsForHalfASecondItSetsZeroVolts) {
  std::string slave;
  SerialPort master = SerialPort::open_pty(slave);
  RigSimSettings s;
  s.scenario = load_preset("step");
  s.duration_s = 3.0;
  RigSimulator sim(std::move(master), s);
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return sim.run(stop); });
  SerialPort pc = SerialPort::open(slave);
  std::vector<std::string> lines;
  pc.write_line(format_hello_command());
  pc.write_line(format_voltage_command(3.0));
  // 3 V until the rig's watchdog: 500 ms after the last command, then 0 V.
  double last_on_ms = -1.0, first_off_ms = -1.0;
  for (int i = 0; i < 100 && first_off_ms < 0.0; ++i) {
    const auto d = next_data(pc, lines);
    ASSERT_TRUE(d);
    if (d->voltage_V == 3.0) last_on_ms = d->t_ms;
    if (last_on_ms >= 0.0 && d->voltage_V == 0.0) first_off_ms = d->t_ms;
  }
  stop = true;
  done.get();
  ASSERT_GT(first_off_ms, 0.0);
  EXPECT_GE(first_off_ms, 490.0);
  EXPECT_LE(first_off_ms, 620.0);
}

}  // namespace
}  // namespace smarm
