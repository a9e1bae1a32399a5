// RigSession against a rig played by the test over a pseudo-terminal: the handshake, the
// commands it sends, and each rule that ends a run with S (docs/rig.md, "Safety").
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include "core/control/controller_registry.hpp"
#include "core/rig/rig_protocol.hpp"
#include "core/rig/rig_session.hpp"
#include "core/rig/rig_simulator.hpp"
#include "core/scenario/presets.hpp"

namespace smarm {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// The rig's end of a pty: what the session sends, line by line, and lines to send it.
class FakeRig {
 public:
  FakeRig() : port_(SerialPort::open_pty(slave_)) {}
  const std::string& device() const { return slave_; }
  void send(const std::string& line) { port_.write_line(line); }
  /// The next line from the PC within `timeout`, or "" (none).
  std::string next(std::chrono::milliseconds timeout = 2000ms) {
    const auto deadline = Clock::now() + timeout;
    while (queue_.empty() && Clock::now() < deadline) {
      port_.read_lines(
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()), queue_);
    }
    if (queue_.empty()) return "";
    std::string l = queue_.front();
    queue_.erase(queue_.begin());
    return l;
  }
  /// Lines up to and including the first that is `want` (within `timeout`), or none found.
  std::vector<std::string> until(const std::string& want, std::chrono::milliseconds timeout) {
    std::vector<std::string> seen;
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      const std::string l = next(std::chrono::duration_cast<std::chrono::milliseconds>(
          std::max(deadline - Clock::now(), Clock::duration(1ms))));
      if (l.empty()) continue;
      seen.push_back(l);
      if (l == want) return seen;
    }
    seen.push_back("(no " + want + ")");
    return seen;
  }
  void hang_up() { port_.close(); }

 private:
  std::string slave_;
  SerialPort port_;
  std::vector<std::string> queue_;
};

Scenario step_scenario(double duration_s = 60.0) {
  Scenario s = load_preset("step");
  s.duration_s = duration_s;
  return s;
}

struct Run {
  std::future<RigOutcome> outcome;
  std::vector<RigEvent> events;
  std::vector<RigRecord> records;
};

RigSessionSettings settings_of(Scenario s) {
  RigSessionSettings st;
  st.scenario = std::move(s);
  st.hello_timeout = 1000ms;
  return st;
}

std::string data_line(int k, double theta = 0.0, double volts = 0.0, double temp = 25.0) {
  return format_data({10.0 * k, theta, temp, volts});
}

TEST(RigSession, GarbledLinesAreCountedAndIgnoredAndAFaultSendsStop) {
  FakeRig rig;
  RigSession session(SerialPort::open(rig.device()), settings_of(step_scenario()));
  std::vector<RigRecord> records;
  std::vector<RigEvent> events;
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] {
    return session.run(stop, {[&](const RigRecord& r) { records.push_back(r); },
                              [&](const RigEvent& e) { events.push_back(e); }});
  });
  ASSERT_EQ(rig.next(), "H");
  rig.send("D 5 1 2 3\n");  // a line of a rig already streaming, before HELLO: passed over
  rig.send(format_hello({"t-1", 10.0}));
  rig.send(data_line(0));
  EXPECT_TRUE(rig.next().starts_with("V "));
  // Four lines that are no messages, between good ones: each counted, none fatal.
  rig.send("D 10 1.5\n");
  rig.send("hello world\n");
  rig.send(std::string(300, 'x') + "\n");  // too long: the port drops it
  rig.send("D 10 1#5 25 0\n");
  rig.send(data_line(1, 0.5));
  EXPECT_TRUE(rig.next().starts_with("V "));
  rig.send(data_line(2, 1.0));
  EXPECT_TRUE(rig.next().starts_with("V "));
  rig.send("E over current\n");
  EXPECT_EQ(rig.next(), "S");
  const RigOutcome o = done.get();
  EXPECT_EQ(o.end.kind, RigEventKind::fault);
  EXPECT_NE(o.end.message.find("over current"), std::string::npos);
  EXPECT_EQ(o.garbled, 4);
  EXPECT_EQ(o.samples, 3);
  EXPECT_TRUE(o.stop_sent);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_DOUBLE_EQ(records[2].t_s, 0.02);
  EXPECT_DOUBLE_EQ(records[2].theta_deg, 1.0);
  EXPECT_EQ(records[2].garbled, 4);
  EXPECT_EQ(o.hello.version, "t-1");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, RigEventKind::connected);
}

TEST(RigSession, MissingSamplesAreCountedEvenBeforeThePeriodIsSeen) {
  FakeRig rig;
  RigSession session(SerialPort::open(rig.device()), settings_of(step_scenario()));
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return session.run(stop, {}); });
  ASSERT_EQ(rig.next(), "H");
  rig.send(format_hello({"t-1", 10.0}));
  // t = 0, (10 lost), 20, 30, 40, (50, 60 lost), 70: three of eight samples lost.
  for (const int k : {0, 2, 3, 4, 7}) {
    rig.send(data_line(k));
    ASSERT_TRUE(rig.next().starts_with("V "));
  }
  session.stop();
  const RigOutcome o = done.get();
  EXPECT_EQ(o.samples, 5);
  EXPECT_EQ(o.dropped, 3);
}

TEST(RigSession, TheCommandIsClampedByTheRigsVmaxAndTheScenarios) {
  for (const double rig_v_max : {2.0, 20.0}) {
    FakeRig rig;
    Scenario s = step_scenario();
    s.reference->start_s = 0.0;  // the step at once: the law asks for more than either limit
    s.actuator.v_max_V = 6.0;
    RigSession session(SerialPort::open(rig.device()), settings_of(s));
    std::atomic<bool> stop{false};
    auto done = std::async(std::launch::async, [&] { return session.run(stop, {}); });
    ASSERT_EQ(rig.next(), "H");
    rig.send(format_hello({"t-1", rig_v_max}));
    double highest = 0.0;
    for (int k = 0; k < 20; ++k) {
      rig.send(data_line(k));
      const std::string v = rig.next();
      ASSERT_TRUE(v.starts_with("V ")) << v;
      highest = std::max(highest, std::stod(v.substr(2)));
    }
    session.stop();
    EXPECT_EQ(rig.until("S", 1000ms).back(), "S");
    EXPECT_EQ(done.get().end.kind, RigEventKind::stopped);
    EXPECT_DOUBLE_EQ(highest, std::min(rig_v_max, 6.0)) << rig_v_max;
  }
}

TEST(RigSession, NoDataForTheWatchdogSendsStopWithin200ms) {
  FakeRig rig;
  RigSession session(SerialPort::open(rig.device()), settings_of(step_scenario()));
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return session.run(stop, {}); });
  ASSERT_EQ(rig.next(), "H");
  rig.send(format_hello({"t-1", 10.0}));
  for (int k = 0; k < 10; ++k) {
    rig.send(data_line(k));
    ASSERT_TRUE(rig.next().starts_with("V "));
  }
  const auto last = Clock::now();
  const auto lines = rig.until("S", 2000ms);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - last).count();
  ASSERT_EQ(lines.back(), "S");
  EXPECT_GE(ms, 110.0);  // not before the watchdog's 120 ms (less the clock's grain)
  EXPECT_LE(ms, 200.0);
  const RigOutcome o = done.get();
  EXPECT_EQ(o.end.kind, RigEventKind::stale);
  EXPECT_NE(o.end.message.find("no data"), std::string::npos);
}

TEST(RigSession, ARigThatSendsOnlyJunkGoesStale) {
  FakeRig rig;
  RigSession session(SerialPort::open(rig.device()), settings_of(step_scenario()));
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return session.run(stop, {}); });
  ASSERT_EQ(rig.next(), "H");
  rig.send(format_hello({"t-1", 10.0}));
  rig.send(data_line(0));
  ASSERT_TRUE(rig.next().starts_with("V "));
  // Junk every 10 ms, no D: garbled lines keep the line busy but are no data.
  std::atomic<bool> sent_s{false};
  auto junk = std::async(std::launch::async, [&] {
    for (int i = 0; i < 100 && !sent_s; ++i) {
      rig.send("D x\n");
      std::this_thread::sleep_for(10ms);
    }
  });
  const auto lines = rig.until("S", 2000ms);
  sent_s = true;
  junk.get();
  EXPECT_EQ(lines.back(), "S");
  const RigOutcome o = done.get();
  EXPECT_EQ(o.end.kind, RigEventKind::stale);
  EXPECT_GE(o.garbled, 10);
}

TEST(RigSession, AHangUpEndsTheRunAndNoHelloIsReported) {
  {
    FakeRig rig;
    RigSession session(SerialPort::open(rig.device()), settings_of(step_scenario()));
    std::atomic<bool> stop{false};
    auto done = std::async(std::launch::async, [&] { return session.run(stop, {}); });
    ASSERT_EQ(rig.next(), "H");
    rig.send(format_hello({"t-1", 10.0}));
    rig.send(data_line(0));
    ASSERT_TRUE(rig.next().starts_with("V "));
    rig.hang_up();
    const RigOutcome o = done.get();
    EXPECT_EQ(o.end.kind, RigEventKind::disconnected);
  }
  {
    FakeRig rig;
    RigSessionSettings st = settings_of(step_scenario());
    st.hello_timeout = 300ms;
    RigSession session(SerialPort::open(rig.device()), st);
    std::atomic<bool> stop{false};
    const RigOutcome o = session.run(stop, {});
    EXPECT_EQ(o.end.kind, RigEventKind::error);
    EXPECT_NE(o.end.message.find("no HELLO"), std::string::npos);
    EXPECT_EQ(rig.until("S", 500ms).back(), "S");
  }
}

TEST(RigSession, ASinkThatThrowsStillStopsTheRig) {
  FakeRig rig;
  RigSession session(SerialPort::open(rig.device()), settings_of(step_scenario()));
  std::atomic<bool> stop{false};
  int seen = 0;
  auto done = std::async(std::launch::async, [&] {
    return session.run(stop, {[&](const RigRecord&) {
                                if (++seen == 3) throw std::runtime_error("the worker died");
                              },
                              {}});
  });
  ASSERT_EQ(rig.next(), "H");
  rig.send(format_hello({"t-1", 10.0}));
  for (int k = 0; k < 3; ++k) rig.send(data_line(k));
  EXPECT_EQ(rig.until("S", 1000ms).back(), "S");
  EXPECT_THROW(done.get(), std::runtime_error);
}

TEST(RigSession, AMeasuredTemperatureOverTheSafetyLimitSendsStop) {
  FakeRig rig;
  RigSessionSettings st = settings_of(step_scenario());
  st.safety.max_temperature_C = 80.0;
  RigSession session(SerialPort::open(rig.device()), st);
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return session.run(stop, {}); });
  ASSERT_EQ(rig.next(), "H");
  rig.send(format_hello({"t-1", 10.0}));
  rig.send(data_line(0, 0.0, 0.0, 79.0));
  ASSERT_TRUE(rig.next().starts_with("V "));
  rig.send(data_line(1, 0.0, 0.0, 81.04));
  EXPECT_EQ(rig.next(), "S");
  const RigOutcome o = done.get();
  EXPECT_EQ(o.end.kind, RigEventKind::safety);
  // Said as a thermometer reads, not to num()'s six digits ("81.04 °C").
  EXPECT_NE(o.end.message.find("the wire is at 81.0 °C, over the safe 80 °C"), std::string::npos)
      << o.end.message;
}

TEST(RigSession, TheModelTwinFollowsTheRigSimulatorOnTheSameVoltage) {
  // The rig simulator with the scenario's own plant and no noise: measured and model agree to
  // the printed precision of a D line (0.001°) plus the solver's tolerance, with the lines on
  // time and 40 ms late (the twin runs on the voltage the rig reports, whenever it arrives).
  for (const double delay_ms : {0.0, 40.0}) {
    std::string slave;
    SerialPort master = SerialPort::open_pty(slave);
    RigSimSettings sim;
    sim.scenario = step_scenario();
    sim.delay_ms = delay_ms;
    sim.duration_s = 2.5;  // ends by itself half a second after the session's 2 s
    RigSimulator rig(std::move(master), sim);
    std::atomic<bool> stop_rig{false};
    auto rig_done = std::async(std::launch::async, [&] { return rig.run(stop_rig); });
    RigSessionSettings st = settings_of(step_scenario(2.0));
    st.safety.max_temperature_C = 400.0;  // the step preset's gains heat the wire past 150 °C
    RigSession session(SerialPort::open(slave), st);
    std::atomic<bool> stop{false};
    double worst = 0.0, highest = 0.0;
    long n = 0;
    const RigOutcome o =
        session.run(stop, {[&](const RigRecord& r) {
                             worst = std::max(worst, std::abs(r.theta_deg - r.model.theta_deg));
                             highest = std::max(highest, r.theta_deg);
                             ++n;
                           },
                           {}});
    const RigSimOutcome so = rig_done.get();
    EXPECT_EQ(o.end.kind, RigEventKind::finished) << o.end.message;
    EXPECT_GE(n, 199);
    EXPECT_GT(highest, 1.0) << "the step moved the arm";
    EXPECT_LT(worst, 0.002) << delay_ms;
    EXPECT_EQ(so.stops, 1);
    EXPECT_EQ(o.garbled, 0);
  }
}

TEST(RigSession, NewControllerSettingsApplyFromTheNextSample) {
  FakeRig rig;
  Scenario s = step_scenario();
  s.controller = default_controller_settings("pid");
  s.controller.set("Kp", 1.0);
  s.controller.set("Ki", 0.0);
  s.controller.set("Kd", 0.0);
  s.reference->start_s = 0.0;  // 30° from the start: e = 30° = 0.5236 rad
  RigSession session(SerialPort::open(rig.device()), settings_of(s));
  std::atomic<bool> stop{false};
  auto done = std::async(std::launch::async, [&] { return session.run(stop, {}); });
  ASSERT_EQ(rig.next(), "H");
  rig.send(format_hello({"t-1", 10.0}));
  rig.send(data_line(0));
  EXPECT_EQ(rig.next(), "V 0.524");  // K_p e
  ControllerSettings doubled = s.controller;
  doubled.set("Kp", 2.0);
  session.set_controller(doubled);  // from this thread, while run() runs on the other
  ControllerSettings bad = s.controller;
  bad.set("Kp", -1.0);
  EXPECT_THROW(session.set_controller(bad), std::invalid_argument);
  rig.send(data_line(1));
  EXPECT_EQ(rig.next(), "V 1.047");
  EXPECT_EQ(session.counts().samples, 2);
  session.stop();
  EXPECT_EQ(rig.until("S", 1000ms).back(), "S");
  EXPECT_EQ(done.get().end.kind, RigEventKind::stopped);
}

}  // namespace
}  // namespace smarm
