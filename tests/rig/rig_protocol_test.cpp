// The protocol from hand-written lines (docs/rig.md, "Protocol"): what each line is, and the
// reason a malformed one is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/rig/period_stats.hpp"
#include "core/rig/rig_protocol.hpp"

namespace smarm {
namespace {

TEST(RigProtocol, ReadsTheRigsThreeMessages) {
  const RigLine hello = parse_rig_line("HELLO smarm-rig 1.0 12.000");
  ASSERT_TRUE(std::holds_alternative<RigHello>(hello));
  EXPECT_EQ(std::get<RigHello>(hello).version, "1.0");
  EXPECT_DOUBLE_EQ(std::get<RigHello>(hello).v_max_V, 12.0);

  const RigLine d = parse_rig_line("D 1230 -4.25 31.5 3.300\r");  // a CR before the LF is fine
  ASSERT_TRUE(std::holds_alternative<RigData>(d)) << std::get<RigLineError>(d).reason;
  EXPECT_DOUBLE_EQ(std::get<RigData>(d).t_ms, 1230.0);
  EXPECT_DOUBLE_EQ(std::get<RigData>(d).theta_deg, -4.25);
  EXPECT_DOUBLE_EQ(std::get<RigData>(d).temperature_C, 31.5);
  EXPECT_DOUBLE_EQ(std::get<RigData>(d).voltage_V, 3.3);

  const RigLine no_t = parse_rig_line("D 10 1.5 nan 0");
  ASSERT_TRUE(std::holds_alternative<RigData>(no_t));
  EXPECT_TRUE(std::isnan(std::get<RigData>(no_t).temperature_C));

  const RigLine e = parse_rig_line("E over current  on the wire");
  ASSERT_TRUE(std::holds_alternative<RigFault>(e));
  EXPECT_EQ(std::get<RigFault>(e).message, "over current  on the wire");
}

TEST(RigProtocol, RefusesMalformedLinesWithAReason) {
  const auto reason = [](const std::string& line) {
    const RigLine l = parse_rig_line(line);
    return std::holds_alternative<RigLineError>(l) ? std::get<RigLineError>(l).reason
                                                   : std::string("(accepted)");
  };
  EXPECT_NE(reason("D 10 1.5 20").find("4 numbers"), std::string::npos);
  EXPECT_NE(reason("D 10 1.5 20 1 2").find("4 numbers"), std::string::npos);
  EXPECT_NE(reason("D 10 1#5 20 1").find("theta_deg"), std::string::npos);
  EXPECT_NE(reason("D 10 nan 20 1").find("theta_deg"), std::string::npos);  // only T may be nan
  EXPECT_NE(reason("D 10 1.5 20 -1").find("voltage_V"), std::string::npos);
  EXPECT_NE(reason("D -5 1.5 20 1").find("t_ms"), std::string::npos);
  EXPECT_NE(reason("D 10 1.5 20 inf").find("voltage_V"), std::string::npos);
  EXPECT_NE(reason("D 10 1.5 2,0 1").find("temperature_C"), std::string::npos);
  EXPECT_NE(reason("HELLO other-rig 1.0 12").find("not a smarm-rig"), std::string::npos);
  EXPECT_NE(reason("HELLO smarm-rig 1.0 0").find("v_max"), std::string::npos);
  EXPECT_NE(reason("HELLO smarm-rig 1.0").find("HELLO"), std::string::npos);
  EXPECT_NE(reason("").find("empty"), std::string::npos);
  EXPECT_NE(reason("d 10 1.5 20 1").find("unknown"), std::string::npos);
  EXPECT_NE(reason("\x01\xff junk").find("unknown"), std::string::npos);
  EXPECT_NE(reason(std::string(200, 'D')).find("too long"), std::string::npos);
  // A reason quotes a few dozen bytes of the line at most, and is one line.
  const std::string r = reason("X" + std::string(80, 'y') + "\nz");
  EXPECT_LT(r.size(), 80u);
  EXPECT_EQ(r.find('\n'), std::string::npos);
}

TEST(RigProtocol, ReadsThePcsCommands) {
  const HostLine v = parse_host_line("V 3.25");
  ASSERT_TRUE(std::holds_alternative<HostCommand>(v));
  EXPECT_EQ(std::get<HostCommand>(v).kind, HostCommand::Kind::voltage);
  EXPECT_DOUBLE_EQ(std::get<HostCommand>(v).volts, 3.25);
  EXPECT_EQ(std::get<HostCommand>(parse_host_line("S")).kind, HostCommand::Kind::stop);
  EXPECT_EQ(std::get<HostCommand>(parse_host_line("H\r")).kind, HostCommand::Kind::hello);
  for (const char* bad : {"V", "V x", "V 1 2", "V nan", "S 1", "stop", "", "v 1"}) {
    EXPECT_TRUE(std::holds_alternative<RigLineError>(parse_host_line(bad))) << bad;
  }
}

TEST(RigProtocol, WritesLinesAsTheReferenceSays) {
  EXPECT_EQ(format_hello({"1.0", 12.0}), "HELLO smarm-rig 1.0 12.000\n");
  EXPECT_EQ(format_data({1230.0, -4.2504, 31.5, 3.3}), "D 1230 -4.250 31.500 3.300\n");
  EXPECT_EQ(format_data({10.0, 1.0, std::nan(""), 0.0}), "D 10 1.000 nan 0.000\n");
  EXPECT_EQ(format_voltage_command(2.5), "V 2.500\n");
  EXPECT_EQ(format_stop_command(), "S\n");
  EXPECT_EQ(format_hello_command(), "H\n");
  EXPECT_EQ(format_fault("hot\nwire"), "E hot?wire\n");
  EXPECT_THROW(format_voltage_command(std::nan("")), std::invalid_argument);
}

TEST(PeriodStats, GivesTheMeanP99AndMaxOfHandPickedPeriods) {
  PeriodStats s;
  // 99 periods of 10 ms and one of 30 ms: mean 10.2, p99 (nearest rank 99 of 100) 10, max 30.
  for (int i = 0; i < 99; ++i) s.add(10.0);
  s.add(30.0);
  const PeriodSummary p = s.summary();
  EXPECT_EQ(p.count, 100u);
  EXPECT_DOUBLE_EQ(p.mean_ms, 10.2);
  EXPECT_DOUBLE_EQ(p.p99_ms, 10.0);
  EXPECT_DOUBLE_EQ(p.max_ms, 30.0);
  EXPECT_DOUBLE_EQ(p.min_ms, 10.0);
  s.add(40.0);  // 101 periods: rank ceil(99.99) = 100, the 30 ms one
  EXPECT_DOUBLE_EQ(s.summary().p99_ms, 30.0);
  EXPECT_EQ(PeriodStats().summary().count, 0u);
}

}  // namespace
}  // namespace smarm
