#include "core/rig/rig_simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/base/text.hpp"
#include "core/rig/rig_protocol.hpp"
#include "core/rig/voltage_driven_plant.hpp"

namespace smarm {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

bool probability(double p) { return p >= 0.0 && p <= 1.0; }

}  // namespace

void check(const RigSimSettings& s) {
  require(s.rate_hz >= 1.0 && s.rate_hz <= 1000.0, "--rate-hz: must be in [1, 1000] Hz");
  require(s.v_max_V >= 0.0 && std::isfinite(s.v_max_V), "--v-max: must be a voltage >= 0");
  require(s.noise_deg >= 0.0 && std::isfinite(s.noise_deg), "--noise-deg: must be >= 0");
  require(s.noise_C >= 0.0 && std::isfinite(s.noise_C), "--noise-C: must be >= 0");
  require(s.delay_ms >= 0.0 && s.delay_ms <= 10000.0, "--delay-ms: must be in [0, 10000] ms");
  require(probability(s.drop), "--drop: must be a probability in [0, 1]");
  require(probability(s.garble), "--garble: must be a probability in [0, 1]");
  require(!s.stall_at_s || (*s.stall_at_s >= 0.0 && std::isfinite(*s.stall_at_s)),
          "--stall-at: must be a time >= 0 s");
  require(!s.duration_s || (*s.duration_s > 0.0 && std::isfinite(*s.duration_s)),
          "--duration: must be a time > 0 s");
  require(s.pc_watchdog_s > 0.0, "the rig's watchdog must be > 0 s");
  require(!s.version.empty() && s.version.find_first_of(" \t\r\n") == std::string::npos,
          "the version must be one word");
}

class RigSimulator::Impl {
 public:
  Impl(SerialPort port, RigSimSettings s, std::ostream* events)
      : port_(std::move(port)), s_(std::move(s)), events_(events), rng_(s_.seed) {
    check(s_);
    validate(s_.scenario, s_.scenario.name);
    v_max_ = s_.v_max_V > 0.0 ? s_.v_max_V : s_.scenario.actuator.v_max_V;
  }

  RigSimOutcome run(const std::atomic<bool>& stop) {
    start_ = Clock::now();
    std::vector<std::string> lines;
    while (!stop.load()) {
      const auto now = Clock::now();
      if (plant_ && s_.duration_s && rig_time(now) >= *s_.duration_s) break;
      // Sleep until the next tick or queued line, reading commands meanwhile.
      Clock::time_point wake = now + std::chrono::milliseconds(20);
      if (plant_) wake = std::min(wake, tick_due());
      if (!queue_.empty()) wake = std::min(wake, queue_.front().due);
      const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(wake - now);
      lines.clear();
      const auto status = port_.read_lines(std::max(std::chrono::milliseconds(0), wait), lines);
      (void)status;  // a pty's held slave never hangs up; a device that does fails a write
      for (const std::string& line : lines) command(line);
      send_due_lines();
      while (plant_ && Clock::now() >= tick_due()) tick();
    }
    out_.end_s = plant_ ? rig_time(Clock::now()) : 0.0;
    log("end");
    return out_;
  }

 private:
  struct Queued {
    Clock::time_point due;
    std::string line;
    bool data;
  };

  double rig_time(Clock::time_point t) const { return seconds_between(t0_, t); }
  Clock::time_point tick_due() const {
    return t0_ + std::chrono::duration_cast<Clock::duration>(
                     std::chrono::duration<double>(static_cast<double>(k_) / s_.rate_hz));
  }

  void log(const std::string& what) {
    if (!events_) return;
    const auto now = Clock::now();
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4f %.4f ", plant_ ? rig_time(now) : 0.0,
                  seconds_between(start_, now));
    *events_ << buf << what << '\n' << std::flush;
  }

  void command(const std::string& line) {
    const HostLine h = parse_host_line(line);
    const auto* c = std::get_if<HostCommand>(&h);
    if (!c) {
      ++out_.bad_commands;
      return;
    }
    ++out_.commands;
    last_command_ = Clock::now();
    watchdog_tripped_ = false;
    switch (c->kind) {
      case HostCommand::Kind::hello:
        // A connect: the plant back at rest at t = 0, 0 V, and HELLO.
        plant_.emplace(s_.scenario);
        t0_ = Clock::now();
        k_ = 0;
        pending_V_ = 0.0;
        stalled_ = false;
        queue_.clear();
        last_data_s_.reset();
        port_.write_line(format_hello({s_.version, v_max_}));
        log("hello");
        break;
      case HostCommand::Kind::voltage:
        pending_V_ = std::clamp(c->volts, 0.0, v_max_);
        break;
      case HostCommand::Kind::stop: {
        ++out_.stops;
        pending_V_ = 0.0;
        log("S last_D=" + (last_data_s_ ? fixed4(*last_data_s_) : std::string("none")));
        break;
      }
    }
  }

  static std::string fixed4(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
  }

  void tick() {
    const double t = static_cast<double>(k_) / s_.rate_hz;
    ++k_;
    // The firmware's own watchdog: a PC that says nothing for pc_watchdog_s gets 0 V.
    if (!watchdog_tripped_ && seconds_between(last_command_, Clock::now()) > s_.pc_watchdog_s) {
      watchdog_tripped_ = true;
      pending_V_ = 0.0;
      log("watchdog");
    }
    const Sample x = plant_->advance_to(t);
    plant_->set_voltage(pending_V_);  // applied from this sample on, as the D line says
    if (s_.stall_at_s && t >= *s_.stall_at_s) {
      if (!stalled_) log("stall");
      stalled_ = true;
      return;
    }
    RigData d;
    d.t_ms = std::round(t * 1000.0);
    const std::string at = " t_ms=" + std::to_string(std::lround(d.t_ms));
    if (s_.drop > 0.0 && uniform_(rng_) < s_.drop) {
      ++out_.dropped;
      log("drop" + at);
      return;
    }
    d.theta_deg = x.theta_deg + (s_.noise_deg > 0.0 ? s_.noise_deg * normal_(rng_) : 0.0);
    d.temperature_C = s_.measures_temperature
                          ? x.temperature_C + (s_.noise_C > 0.0 ? s_.noise_C * normal_(rng_) : 0.0)
                          : std::numeric_limits<double>::quiet_NaN();
    d.voltage_V = plant_->voltage_V();
    std::string line = format_data(d);
    if (s_.garble > 0.0 && uniform_(rng_) < s_.garble) {
      line = garbled(line);
      ++out_.garbled;
      log("garble" + at);
    }
    const auto due = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double, std::milli>(s_.delay_ms));
    queue_.push_back({due, std::move(line), true});
    send_due_lines();
  }

  /// A line as a noisy line makes it: a byte of it replaced by '#' (which no message has), or
  /// a run of junk longer than any line.
  std::string garbled(std::string line) {
    if (uniform_(rng_) < 0.8) {
      std::uniform_int_distribution<std::size_t> at(0, line.size() - 2);  // not the '\n'
      line[at(rng_)] = '#';
      return line;
    }
    std::string junk;
    std::uniform_int_distribution<int> byte(1, 255);
    while (junk.size() < 2 * kMaxRigLineBytes) {
      const char c = static_cast<char>(byte(rng_));
      if (c != '\n') junk += c;
    }
    return junk + "\n";
  }

  void send_due_lines() {
    const auto now = Clock::now();
    while (!queue_.empty() && queue_.front().due <= now) {
      Queued q = std::move(queue_.front());
      queue_.pop_front();
      // Nobody reading (the PC gone): the line is lost, as on a serial line.
      if (port_.try_write_line(q.line)) {
        ++out_.lines_sent;
        if (q.data) last_data_s_ = rig_time(Clock::now());
      } else {
        ++out_.dropped;
        log("full");  // nobody reads: the line is lost
      }
    }
  }

  SerialPort port_;
  RigSimSettings s_;
  std::ostream* events_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  double v_max_ = 0.0;
  std::optional<VoltageDrivenPlant> plant_;  ///< None until the first H.
  Clock::time_point start_, t0_, last_command_;
  long k_ = 0;
  double pending_V_ = 0.0;
  bool stalled_ = false;
  bool watchdog_tripped_ = false;
  std::optional<double> last_data_s_;  ///< When the last D line went out, rig time.
  std::deque<Queued> queue_;
  RigSimOutcome out_;
};

RigSimulator::RigSimulator(SerialPort port, RigSimSettings settings, std::ostream* events)
    : impl_(std::make_unique<Impl>(std::move(port), std::move(settings), events)) {}
RigSimulator::~RigSimulator() = default;

RigSimOutcome RigSimulator::run(const std::atomic<bool>& stop) { return impl_->run(stop); }

}  // namespace smarm
